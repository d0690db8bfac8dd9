#include "runner/plan_request.h"

#include <limits>

#include "runner/scenario_arg.h"

namespace rrtbench::cli {

std::vector<std::string> plan_request_flags() {
  std::vector<std::string> flags = {"scenario", "planner", "start", "seed", "max-iterations", "time-limit"};
  const std::vector<std::string> sampler = sampler_flags();
  flags.insert(flags.end(), sampler.begin(), sampler.end());
  return flags;
}

const PlannerSpec& planner_for(const std::string& name, const Scenario& scenario) {
  const PlannerSpec* spec = nullptr;
  try {
    spec = &planner_spec(name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (spec->needs_section && !scenario.planner.sections.count(name))
    throw UsageError("planner " + name + " needs its parameters in " + scenario.file + " at /planner/" + name);
  return *spec;
}

PlanRequest::PlanRequest(const Args& args) : scenario_(load_scenario_or_throw(args.required("scenario"))) {
  planner_ = &planner_for(args.get("planner").value_or(std::string(kDefaultPlanner)), scenario_);
  sampler_ = std::make_unique<SamplerChoice>(args, scenario_);
  seed_ = static_cast<std::uint64_t>(parse_integer(args.get("seed").value_or("1"), "--seed", 0,
                                                   std::numeric_limits<long long>::max()));
  if (auto m = args.get("max-iterations"))
    scenario_.planner.max_iterations =
        static_cast<int>(parse_integer(*m, "--max-iterations", 0, 100'000'000));
  if (auto t = args.get("time-limit")) scenario_.planner.time_limit_s = parse_time_limit(*t);
  setup_ = build_setup(scenario_);
  problem_ = setup_.problem(scenario_);
  if (auto s = args.get("start")) {
    const std::vector<double> v = parse_double_list(*s, "--start");
    const StateSpace& space = scenario_.space;
    if (static_cast<int>(v.size()) != space.dim)
      throw UsageError("--start: expected " + std::to_string(space.dim) +
                       " comma-separated numbers, got " + std::to_string(v.size()));
    State start{};
    for (int i = 0; i < space.dim; ++i) start[i] = space.is_angle[i] ? wrap_angle(v[i]) : v[i];
    if (!state_valid(problem_, start))
      throw UsageError("--start: the state is outside the bounds or in collision");
    problem_.start = start;
  }
}

std::unique_ptr<Planner> PlanRequest::build_planner() const {
  const auto it = scenario_.planner.sections.find(planner_->name);
  return planner_->build(problem_, it == scenario_.planner.sections.end() ? nullptr : &it->second);
}

RunRecord make_record(const PlannerSpec& planner, const Scenario& scenario, const SamplerChoice& sampler,
                      const Problem& problem, std::uint64_t seed, const State& start, const PlanOutcome& outcome,
                      const Tree& tree) {
  RunRecord record;
  record.planner = planner.name;
  record.success_rule = planner.success_rule;
  record.scenario = scenario.name;
  record.scenario_hash = scenario.content_hash;
  record.seed = seed;
  record.start = start;
  record.goal = problem.goal;
  record.time_limit_s = problem.time_limit_s;
  record.outcome = outcome;
  record.metrics = compute_run_metrics(problem, tree, outcome);
  sampler.annotate(record);
  return record;
}

RunRecord PlanRequest::record(const PlanOutcome& outcome, const Tree& tree) const {
  return make_record(*planner_, scenario_, *sampler_, problem_, seed_, problem_.start, outcome, tree);
}

}  // namespace rrtbench::cli
