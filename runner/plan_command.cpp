#include <iostream>

#include "core/record.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/plan_request.h"
#include "runner/tree_csv.h"

namespace rrtbench::cli {

int plan_command(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = plan_request_flags();
  flags.push_back("tree-out");
  flags.push_back("edges-out");
  const Args args(argv, flags);
  no_positional(args);
  const PlanRequest request(args);
  auto sampler = request.sampler().build();
  auto planner = request.build_planner();
  Rng rng(request.seed());
  const PlanOutcome outcome = planner->plan(request.problem().start, *sampler, rng);
  RunRecord record = request.record(outcome, planner->tree());
  record.sampler_counters = sampler->counters();
  if (auto tree_out = args.get("tree-out"))
    write_file_atomically(*tree_out, tree_csv(planner->tree(), request.scenario().space, outcome.path));
  if (auto edges_out = args.get("edges-out"))
    write_file_atomically(*edges_out, edges_csv(planner->tree(), request.scenario().space, *request.problem().model,
                                                request.scenario().model.step));
  std::cout << record_to_json(record, request.scenario().space).dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
