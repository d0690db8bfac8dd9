// rrtbench marginals: each learner's per-coordinate marginal density of a distribution on a grid
// over [0, 1], as JSON, so that scripts/plot_distribution.py draws what the learners fitted
// without knowing any learner's formulas (core/learning/learner.h, MarginalCurve).
#include <algorithm>
#include <iostream>

#include "core/distribution_file.h"
#include "runner/args.h"
#include "runner/commands.h"
#include "runner/scenario_arg.h"

namespace rrtbench::cli {

int marginals_command(const std::vector<std::string>& argv) {
  const Args args(argv, {"scenario", "points"});
  if (args.positional().size() != 1) throw UsageError("marginals needs exactly one distribution file");
  const Scenario scenario = load_scenario_or_throw(args.required("scenario"));
  const auto points = static_cast<std::size_t>(parse_integer(args.get("points").value_or("401"), "--points", 2, 100'000));
  const std::string& file = args.positional()[0];
  const Distribution d = load_distribution_file(file, scenario);

  std::vector<double> grid(points);
  for (std::size_t k = 0; k < points; ++k) grid[k] = static_cast<double>(k) / static_cast<double>(points - 1);
  std::vector<const Learner*> drawn;
  for (const auto& l : builtin_learners().all())
    if (l->curve() && d.sections.contains(l->section())) drawn.push_back(l.get());
  std::stable_sort(drawn.begin(), drawn.end(),
                   [](const Learner* a, const Learner* b) { return a->curve()->style().order < b->curve()->style().order; });
  OrderedJson out;
  out["distribution"] = file;
  out["grid"] = grid;
  out["curves"] = OrderedJson::array();
  for (const Learner* l : drawn) {
    const LearnedSection& fitted = *d.sections.find(l->section())->second;
    OrderedJson marginals = OrderedJson::array();
    for (int i = 0; i < d.dim; ++i) marginals.push_back(l->curve()->marginal(fitted, d, scenario.space, i, grid));
    out["curves"].push_back({{"learner", l->name()},
                             {"section", l->section()},
                             {"label", l->curve()->label(fitted)},
                             {"marginals", std::move(marginals)}});
  }
  std::cout << out.dump() << "\n";
  return 0;
}

}  // namespace rrtbench::cli
