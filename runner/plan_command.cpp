#include <iostream>
#include <sstream>

#include "core/record.h"
#include "core/scenario.h"
#include "runner/args.h"
#include "runner/atomic_file.h"
#include "runner/commands.h"
#include "runner/sampler_choice.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {
namespace {

std::string tree_csv(const Tree& tree, const StateSpace& space, const std::vector<int>& path) {
  std::vector<bool> on_path(static_cast<std::size_t>(tree.size()), false);
  for (int v : path) on_path[v] = true;
  std::ostringstream out;
  out.precision(17);
  out << "id,parent,input,on_path";
  for (const auto& n : space.names) out << "," << n;
  for (const auto& n : space.names) out << ",sample_" << n;
  out << "\n";
  for (int v = 0; v < tree.size(); ++v) {
    out << v << "," << tree.parent[v] << "," << tree.input[v] << "," << (on_path[v] ? 1 : 0);
    for (int i = 0; i < space.dim; ++i) out << "," << tree.state[v][i];
    for (int i = 0; i < space.dim; ++i) out << "," << tree.sample[v][i];
    out << "\n";
  }
  return out.str();
}

}  // namespace

int plan_command(const std::vector<std::string>& argv) {
  std::vector<std::string> flags = {"scenario", "start", "seed", "max-iterations", "tree-out"};
  flags.insert(flags.end(), kSamplerFlags.begin(), kSamplerFlags.end());
  const Args args(argv, flags);
  no_positional(args);
  Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const SamplerChoice sampler_choice(args, scenario);
  const std::uint64_t seed = static_cast<std::uint64_t>(
      parse_integer(args.get("seed").value_or("1"), "--seed", 0, std::numeric_limits<long long>::max()));
  if (auto m = args.get("max-iterations"))
    scenario.planner.max_iterations =
        static_cast<int>(parse_integer(*m, "--max-iterations", 0, 100'000'000));
  const ScenarioSetup setup = build_setup(scenario);
  Problem problem = setup.problem(scenario);
  if (auto s = args.get("start")) {
    const std::vector<double> v = parse_double_list(*s, "--start");
    if (static_cast<int>(v.size()) != scenario.space.dim)
      throw UsageError("--start: expected " + std::to_string(scenario.space.dim) +
                       " comma-separated numbers, got " + std::to_string(v.size()));
    State start{};
    for (int i = 0; i < scenario.space.dim; ++i)
      start[i] = scenario.space.is_angle[i] ? wrap_angle(v[i]) : v[i];
    if (!state_valid(problem, start))
      throw UsageError("--start: the state is outside the bounds or in collision");
    problem.start = start;
  }

  auto sampler = sampler_choice.build();
  Rng rng(seed);
  Rrt rrt(problem);
  RunRecord record{.scenario = scenario.name,
                   .scenario_hash = scenario.content_hash,
                   .sampler = {},  // set by annotate() below, with the distribution options
                   .distribution = {},
                   .draw = {},
                   .uniform_mix = 0.0,
                   .seed = seed,
                   .query = -1,
                   .trial = -1,
                   .start = problem.start,
                   .goal = problem.goal,
                   .result = rrt.plan(*sampler, rng)};
  sampler_choice.annotate(record);
  if (auto tree_out = args.get("tree-out"))
    write_file_atomically(*tree_out, tree_csv(rrt.tree(), scenario.space, record.result.path));
  std::cout << record_to_json(record, scenario.space).dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
