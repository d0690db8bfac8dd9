#include <iostream>

#include "core/record.h"
#include "ompl_bridge/ompl_commands.h"
#include "ompl_bridge/ompl_planner.h"
#include "ompl_bridge/ompl_sst_planner.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/plan_request.h"
#include "runner/tree_csv.h"

namespace rrtbench::omplbridge {
namespace {

/// The record and, with --tree-out, the tree file of one OMPL run.
int print_run(const cli::Args& args, const cli::PlanRequest& request, const PlanOutcome& result,
              const Tree& tree, const std::string& implementation, const std::string& sampling,
              const std::string& success_rule) {
  RunRecord record = request.record(result, tree);
  record.implementation = implementation;
  record.sampling = sampling;
  record.success_rule = success_rule;
  if (auto tree_out = args.get("tree-out"))
    cli::write_file_atomically(*tree_out, cli::tree_csv(tree, request.scenario().space, result.path));
  std::cout << record_to_json(record, request.scenario().space).dump() << "\n";
  return 0;
}

/// --planner sst: OMPL's control::SST with its own draws, the parameters from /planner/sst.
/// Needs the native planner "sst" in the registry (PlanRequest looks the name up there and makes
/// it require its section).
int plan_sst(const cli::Args& args, const std::string& sampling, const std::string& sampler) {
  using cli::UsageError;
  if (sampling != "ompl")
    throw UsageError("planner sst runs OMPL's SST on its own draws: --sampling rrtbench is for rrt");
  if (sampler != "uniform")
    throw UsageError("planner sst runs OMPL's SST with goal bias 0, the native sst's --sampler uniform");
  if (args.get("success-rule"))
    throw UsageError("--success-rule is rrt's: sst keeps the cheapest vertex within tolerance (" +
                     std::string(kAnyVertexRule) + ")");
  const cli::PlanRequest request(args);
  const Scenario& scenario = request.scenario();
  const auto section = scenario.planner.sections.find("sst");
  if (section == scenario.planner.sections.end())
    throw UsageError("planner sst needs its parameters in " + scenario.file + " at /planner/sst");
  SstSection sst;
  try {
    sst = read_sst_section(section->second, scenario.model.step.step_s);
  } catch (const std::invalid_argument& e) {
    throw UsageError(scenario.file + ": " + e.what());
  }
  OmplSstPlanner planner(request.problem(), sst.options);
  const PlanOutcome result = planner.plan(request.seed());
  return print_run(args, request, result, planner.tree(), sst_planner_name(), sampling, kAnyVertexRule);
}

}  // namespace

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
  if (args.get("planner") == "sst") return plan_sst(args, sampling, sampler);
  if (sampling == "ompl" && sampler != "uniform" && sampler != "goal-bias")
    throw UsageError("sampler " + sampler +
                     " needs --sampling rrtbench: OMPL's control::RRT draws uniformly or the goal");
  const cli::PlanRequest request(args);
  if (request.planner().name != "rrt")
    throw UsageError("planner " + request.planner().name + " has no OMPL counterpart here (known: rrt, sst)");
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
  return print_run(args, request, result, planner.tree(), planner_name(), sampling,
                   success_rule_name(options.rule));
}

}  // namespace rrtbench::omplbridge
