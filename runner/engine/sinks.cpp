#include "runner/engine/sinks.h"

#include "runner/atomic_file.h"
#include "runner/tree_csv.h"

namespace rrtbench::cli {

void RunsCsvSink::finish(const std::vector<RunResult>& results) {
  std::string csv = runs_csv_header();
  for (const RunResult& r : results) csv += to_csv_line(r);
  write_file_atomically(file_.string(), csv);
}

void JsonLinesSink::finish(const std::vector<RunResult>& results) {
  std::string lines;
  for (const RunResult& r : results) lines += result_to_json(r, space_).dump() + "\n";
  write_file_atomically(file_, lines);
}

void TreeFilesSink::on_run(const RunResult& result, const RunView& run) {
  const StateSpace& space = run.scenario.space;
  if (tree_file_) write_file_atomically(*tree_file_, tree_csv(run.tree, space, result.detail->outcome.path));
  if (edges_file_)
    write_file_atomically(*edges_file_, edges_csv(run.tree, space, *run.problem.model, run.scenario.model.step));
}

void OmplLogSink::finish(const std::vector<RunResult>& results) { write_ompl_logs(results, header_, dir_, true); }

}  // namespace rrtbench::cli
