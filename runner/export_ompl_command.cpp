// rrtbench export-ompl DIR [--out OUT]: a finished results directory's runs.csv as OMPL benchmark
// logs (runner/ompl_log.h), one per task and variant, into OUT (default DIR/ompl/).
// `ompl_benchmark_statistics OUT/*.log -d DB.sqlite` builds the database Planner Arena reads.
#include <filesystem>
#include <iostream>
#include <optional>

#include "runner/args.h"
#include "runner/commands.h"
#include "runner/dir_lock.h"
#include "runner/ompl_log.h"
#include "runner/runs_csv.h"

namespace rrtbench::cli {

int export_ompl_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"out"});
  if (args.positional().size() != 1) throw UsageError("expected one results directory");
  const std::filesystem::path dir = args.positional()[0];
  if (!std::filesystem::is_regular_file(dir / "runs.csv"))
    throw UsageError((dir / "runs.csv").string() + ": no such file (not a finished rrtbench reproduce directory)");
  // --out may be a folder collecting several experiments' logs: only the directory's own ompl/
  // loses the logs this set does not have.
  const bool owned = !args.get("out");
  const std::filesystem::path out = owned ? dir / "ompl" : std::filesystem::path(*args.get("out"));
  const std::vector<RunResult> rows = read_runs_csv((dir / "runs.csv").string());
  if (rows.empty()) throw UsageError((dir / "runs.csv").string() + " has no runs");
  // The directory's own ompl/ is written by one process at a time, as the rest of it is.
  std::optional<DirLock> lock;
  if (owned) lock.emplace(dir.string());
  write_ompl_logs(rows, ompl_log_header(dir), out, owned);
  std::cout << out.string() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
