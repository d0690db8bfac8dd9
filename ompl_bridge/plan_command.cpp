#include <iostream>

#include "core/record.h"
#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/ompl_planner.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/plan_request.h"
#include "runner/tree_csv.h"

namespace rrtbench::omplbridge {

int plan_command(const std::vector<std::string>& argv) {
  using cli::UsageError;
  std::vector<std::string> flags = cli::plan_request_flags();
  flags.insert(flags.end(), {"tree-out", "sampling", "success-rule"});
  const cli::Args args(argv, flags);
  cli::no_positional(args);
  // Checked before the request loads anything, so the reason given is the first one.
  const std::string sampling = args.get("sampling").value_or("ompl");
  if (sampling != "ompl" && sampling != "rrtbench")
    throw UsageError("--sampling: \"" + sampling + "\" is not ompl or rrtbench");
  const std::string sampler = args.required("sampler");
  if (sampling == "ompl" && sampler != "uniform" && sampler != "goal-bias")
    throw UsageError("sampler " + sampler +
                     " needs --sampling rrtbench: OMPL's control::RRT draws uniformly or the goal");
  const cli::PlanRequest request(args);
  if (request.planner().name != "rrt")
    throw UsageError("planner " + request.planner().name + " has no OMPL counterpart here (known: rrt)");
  const Scenario& scenario = request.scenario();
  OmplOptions options{.step_s = scenario.model.step.step_s, .rule = SuccessRule::kMslNearestVertex};
  if (auto rule = args.get("success-rule")) {
    try {
      options.rule = parse_success_rule(*rule);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--success-rule: ") + e.what());
    }
  }

  OmplPlanner planner(request.problem(), options);
  PlanOutcome result;
  if (sampling == "ompl") {
    result = planner.plan(request.seed(), sampler == "goal-bias" ? scenario.planner.goal_bias : 0.0);
  } else {
    auto s = request.sampler().build();
    Rng rng(request.seed());
    result = planner.plan(*s, rng);
  }
  RunRecord record = request.record(result, planner.tree());
  record.implementation = planner_name();
  record.sampling = sampling;
  record.success_rule = success_rule_name(options.rule);
  if (auto tree_out = args.get("tree-out"))
    cli::write_file_atomically(*tree_out, cli::tree_csv(planner.tree(), scenario.space, result.path));
  std::cout << record_to_json(record, scenario.space).dump() << "\n";
  return 0;
}

}  // namespace rrtbench::omplbridge
