#include "runner/plan_request.h"

#include <limits>

#include "runner/engine/planners.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {

std::vector<std::string> plan_request_flags() {
  std::vector<std::string> flags = {"scenario", "planner", "start", "seed", "max-iterations", "time-limit"};
  const std::vector<std::string> sampler = sampler_flags();
  flags.insert(flags.end(), sampler.begin(), sampler.end());
  return flags;
}

PlannerSetup planner_for(const std::string& name, const Scenario& scenario) {
  const PlannerSpec* spec = nullptr;
  try {
    spec = &registered_planner(name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const auto section = scenario.planner.sections.find(spec->section_name());
  if (spec->needs_section && section == scenario.planner.sections.end())
    throw UsageError("planner " + name + " needs its parameters in " + scenario.file + " at /planner/" +
                     spec->section_name());
  return PlannerSetup{name, spec, section == scenario.planner.sections.end() ? std::nullopt : std::optional(section->second)};
}

void check_planner_takes_sampler(const PlannerSetup& planner, const SamplerSetup& sampler) {
  if (!planner_runs_sampler(*planner.spec, *sampler.spec))
    throw UsageError("planner " + planner.name + " draws x_rand with " + planner.spec->implementation +
                     "'s own uniform sampler; run it with sampler uniform, or use a planner that draws from the "
                     "run's sampler");
}

PlanRequest::PlanRequest(const Args& args) : scenario_(load_scenario_or_throw(args.required("scenario"))) {
  planner_ = planner_for(args.get("planner").value_or(std::string(kDefaultPlanner)), scenario_);
  sampler_ = std::make_unique<SamplerChoice>(args, scenario_);
  check_planner_takes_sampler(planner_, sampler_->setup());
  seed_ = static_cast<std::uint64_t>(parse_integer(args.get("seed").value_or("1"), "--seed", 0,
                                                   std::numeric_limits<long long>::max()));
  if (auto m = args.get("max-iterations"))
    scenario_.planner.max_iterations =
        static_cast<int>(parse_integer(*m, "--max-iterations", 0, 100'000'000));
  if (auto t = args.get("time-limit")) scenario_.planner.time_limit_s = parse_time_limit(*t);
  if (auto s = args.get("start")) {
    const std::vector<double> v = parse_double_list(*s, "--start");
    const StateSpace& space = scenario_.space;
    if (static_cast<int>(v.size()) != space.dim)
      throw UsageError("--start: expected " + std::to_string(space.dim) +
                       " comma-separated numbers, got " + std::to_string(v.size()));
    State start{};
    for (int i = 0; i < space.dim; ++i) start[i] = space.is_angle[i] ? wrap_angle(v[i]) : v[i];
    const ScenarioSetup setup = build_setup(scenario_);
    if (!state_valid(setup.problem(scenario_), start))
      throw UsageError("--start: the state is outside the bounds or in collision");
    start_ = start;
  }
}

RunUnit PlanRequest::unit() const {
  RunUnit u;
  u.scenario = &scenario_;
  u.own_start = start_;
  u.planners = {planner_};
  u.samplers = {sampler_->setup()};
  u.distribution = sampler_->distribution();
  u.distribution_file = sampler_->distribution_file();
  return u;
}

EngineRun PlanRequest::run() const {
  return EngineRun{0, 0, 0, RunKey{scenario_.name, std::string(kBaseVariant), planner_.name, sampler_->name(), -1, -1},
                   seed_};
}

}  // namespace rrtbench::cli
