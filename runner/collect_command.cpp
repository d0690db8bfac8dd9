// rrtbench collect: Algorithm 1. Runs the scenario's construction queries x tests with U-PDF
// (in parallel; results keyed by (query, test), so the file does not depend on --jobs), keeps
// X_path of every successful run, and writes S with its histograms as a distribution file.
#include <filesystem>
#include <iostream>

#include "core/stats.h"
#include "runner/args.h"
#include "runner/commands.h"
#include "runner/dir_lock.h"
#include "runner/engine/engine.h"
#include "runner/parallel.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {

int collect_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"scenario", "seed", "jobs", "out"});
  no_positional(args);
  const Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const std::string out = args.required("out");
  const std::uint64_t base = static_cast<std::uint64_t>(
      parse_integer(args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  const int jobs = static_cast<int>(
      parse_integer(args.get("jobs").value_or(std::to_string(default_jobs())), "--jobs", 1, 1024));

  // The directory the file goes to, locked before the collection's minutes of work, not after;
  // but DIR for DIR/distributions/, where `reproduce --out DIR` keeps its distributions under
  // DIR's lock, so that the two exclude each other.
  const std::filesystem::path parent = std::filesystem::path(out).parent_path();
  const DirLock lock((parent.filename() == "distributions" ? parent.parent_path() : parent).string());
  RunUnit unit;
  unit.scenario = &scenario;
  unit.distribution_file = out;
  unit.collect = true;
  unit.collection_seed = base;
  RunEngine engine({unit}, jobs);
  (void)engine.run({}, {});  // the collection only: it writes `out`
  const CollectionSummary& c = *engine.collected(0);
  const Interval rate = wilson_interval(c.successes, c.runs);
  OrderedJson summary;
  summary["scenario"] = scenario.name;
  summary["out"] = out;
  summary["runs"] = c.runs;
  summary["shape"] = c.shape;
  summary["successes"] = c.successes;
  summary["success_rate"] = {{"estimate", rate.estimate}, {"wilson95", {rate.lower, rate.upper}}};
  summary["m"] = engine.unit(0).distribution->samples.size();
  std::cout << summary.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
