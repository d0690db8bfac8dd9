#pragma once
// Where finished runs go: the journal, the progress line, a tree file (on_run, as each run
// finishes), runs.csv, JSON lines, OMPL logs, tables (finish, with every result).
#include <vector>

#include "core/planning/problem.h"
#include "core/planning/tree.h"
#include "core/scenario.h"
#include "core/samplers/sampler.h"
#include "runner/engine/run_result.h"

namespace rrtbench::cli {

/// A finished run as its worker still holds it: what its tree is of, and the tree.
struct RunView {
  const Scenario& scenario;
  const ScenarioSetup& setup;
  const Problem& problem;
  const Tree& tree;
};

class RunSink {
 public:
  virtual ~RunSink() = default;
  /// Once per finished run, from the worker thread that ran it (so it must be safe to call from
  /// several threads at once); the view is valid only during the call.
  virtual void on_run(const RunResult& result, const RunView& run) {
    (void)result;
    (void)run;
  }
  /// Once, after every run, with all the results (of earlier invocations too, on a resume) in run order.
  virtual void finish(const std::vector<RunResult>& results) { (void)results; }
};

}  // namespace rrtbench::cli
