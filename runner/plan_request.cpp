#include "runner/plan_request.h"

#include <limits>

#include "runner/scenario_arg.h"

namespace rrtbench::cli {

std::vector<std::string> plan_request_flags() {
  std::vector<std::string> flags = {"scenario", "start", "seed", "max-iterations"};
  flags.insert(flags.end(), kSamplerFlags.begin(), kSamplerFlags.end());
  return flags;
}

PlanRequest::PlanRequest(const Args& args) : scenario_(load_scenario_or_throw(args.required("scenario"))) {
  sampler_ = std::make_unique<SamplerChoice>(args, scenario_);
  seed_ = static_cast<std::uint64_t>(parse_integer(args.get("seed").value_or("1"), "--seed", 0,
                                                   std::numeric_limits<long long>::max()));
  if (auto m = args.get("max-iterations"))
    scenario_.planner.max_iterations =
        static_cast<int>(parse_integer(*m, "--max-iterations", 0, 100'000'000));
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

RunRecord PlanRequest::record(const PlanResult& result) const {
  RunRecord record{.planner = {},
                   .sampling = {},
                   .success_rule = kSuccessRule,
                   .scenario = scenario_.name,
                   .scenario_hash = scenario_.content_hash,
                   .sampler = {},  // set by annotate() below, with the distribution options
                   .distribution = {},
                   .draw = {},
                   .uniform_mix = 0.0,
                   .seed = seed_,
                   .query = -1,
                   .trial = -1,
                   .start = problem_.start,
                   .goal = problem_.goal,
                   .result = result};
  sampler_->annotate(record);
  return record;
}

}  // namespace rrtbench::cli
