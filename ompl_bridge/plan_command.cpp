// rrtbench-ompl plan: `rrtbench plan`'s flags on OMPL's planners (ompl_planner_specs.cpp):
// --planner rrt with --sampling ompl (the default) is ompl-rrt, with --sampling rrtbench
// ompl-rrt-same-draws; --planner sst is ompl-sst. The same record, through the same engine.
#include <iostream>

#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/tolerance_goal.h"
#include "runner/args.h"
#include "runner/engine/planners.h"
#include "runner/engine/sinks.h"
#include "runner/plan_request.h"

namespace rrtbench::omplbridge {
namespace {

/// The OMPL planner for the flags, checked before the request loads anything, so the reason
/// given is the first one. Throws UsageError.
std::string ompl_planner_for(const cli::Args& args) {
  using cli::UsageError;
  const std::string sampling = args.get("sampling").value_or("ompl");
  if (sampling != "ompl" && sampling != "rrtbench")
    throw UsageError("--sampling: \"" + sampling + "\" is not ompl or rrtbench");
  const std::string sampler = args.required("sampler");
  const std::string planner = args.get("planner").value_or("rrt");
  if (planner == "sst") {
    if (sampling != "ompl") throw UsageError("planner sst runs OMPL's SST on its own draws: --sampling rrtbench is for rrt");
    if (sampler != "uniform")
      throw UsageError("planner sst runs OMPL's SST with goal bias 0, the native sst's --sampler uniform");
    if (args.get("success-rule"))
      throw UsageError("--success-rule is rrt's: sst keeps the cheapest vertex within tolerance (" +
                       std::string(kAnyVertexRule) + ")");
    return "ompl-sst";
  }
  if (planner != "rrt") throw UsageError("planner " + planner + " has no OMPL counterpart here (known: rrt, sst)");
  if (sampling == "ompl" && sampler != "uniform")
    throw UsageError("sampler " + sampler +
                     " needs --sampling rrtbench: OMPL's control::RRT draws uniformly (its own goal biasing is "
                     "planner ompl-rrt's parameter goal_bias, set in an experiment plan)");
  if (auto rule = args.get("success-rule")) {
    try {
      (void)parse_success_rule(*rule);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--success-rule: ") + e.what());
    }
  }
  return sampling == "ompl" ? "ompl-rrt" : "ompl-rrt-same-draws";
}

}  // namespace

int plan_command(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = cli::plan_request_flags();
  flags.insert(flags.end(), {"tree-out", "sampling", "success-rule"});
  const cli::Args args(argv, flags);
  cli::no_positional(args);
  const std::string name = ompl_planner_for(args);
  const cli::PlanRequest request(args);  // the native counterpart's, so its section is checked the same way
  cli::RunUnit unit = request.unit();
  std::optional<Json> section = unit.planners.front().section;
  if (auto rule = args.get("success-rule")) section = Json{{"success_rule", *rule}};
  unit.planners.front() = cli::PlannerSetup{name, &cli::registered_planner(name), section};
  cli::EngineRun run = request.run();
  run.key.planner = name;
  cli::RunEngine engine({unit}, 1);
  cli::TreeFilesSink tree(args.get("tree-out"), std::nullopt);
  const std::vector<cli::RunResult> results = engine.run({run}, {&tree});
  std::cout << cli::result_to_json(results.front(), request.scenario().space).dump() << "\n";
  return 0;
}

}  // namespace rrtbench::omplbridge
