#include "core/collect.h"

namespace rrtbench {

std::vector<State> construction_starts(const Scenario& s, const ScenarioSetup& setup) {
  std::vector<State> starts{s.start};
  const std::vector<State> more =
      draw_starts(s, setup, s.collection.construction_queries - 1, s.collection.seed);
  starts.insert(starts.end(), more.begin(), more.end());
  return starts;
}

std::vector<State> path_samples(const Tree& tree, const PlanOutcome& outcome) {
  std::vector<State> out;
  if (!outcome.success) return out;
  for (std::size_t i = 1; i < outcome.path.size(); ++i) out.push_back(tree.sample[outcome.path[i]]);
  return out;
}

}  // namespace rrtbench
