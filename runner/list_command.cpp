// rrtbench list: the registered components as JSON, so scripts read what the registries declare
// (which samplers need a distribution, the metrics' labels, the learners' sections and how their
// curves are drawn) instead of guessing from names.
#include <iostream>

#include "core/learning/learner_registry.h"
#include "core/planning/planner_registry.h"
#include "core/samplers/sampler_registry.h"
#include "runner/args.h"
#include "runner/engine/planners.h"
#include "runner/commands.h"
#include "runner/manifest.h"

namespace rrtbench::cli {

int list_command(const std::vector<std::string>& argv) {
  const Args args(argv, {});
  no_positional(args);
  OrderedJson out;
  out["planners"] = OrderedJson::array();
  for (const auto& [name, p] : registered_planners()) {
    OrderedJson planner = {{"name", name},
                           {"description", p.description},
                           {"success_rule", p.success_rule},
                           {"needs_section", p.needs_section}};
    if (!p.section.empty()) planner["section"] = p.section;
    if (!p.implementation.empty()) planner["implementation"] = p.implementation;
    if (!p.sampling.empty()) planner["sampling"] = p.sampling;
    out["planners"].push_back(planner);
  }
  out["samplers"] = OrderedJson::array();
  for (const auto& [name, s] : builtin_samplers()) {
    OrderedJson params = OrderedJson::array();
    for (const SamplerParam& p : s.params)
      params.push_back({{"name", p.name},
                        {"type", p.type == SamplerParam::Type::kNumber ? "number" : "text"},
                        {"default", p.default_value},
                        {"description", p.description}});
    out["samplers"].push_back({{"name", name},
                               {"description", s.description},
                               {"needs_distribution", s.needs_distribution},
                               {"params", params}});
  }
  out["metrics"] = run_metrics_json();
  out["learners"] = OrderedJson::array();
  for (const auto& l : builtin_learners().all()) {
    OrderedJson learner = {{"name", l->name()},
                           {"section", l->section()},
                           {"description", l->description()},
                           {"derived", l->derived()}};
    // How plot_distribution.py draws its marginals (rrtbench marginals); null: it draws none.
    learner["curve"] = nullptr;
    if (const MarginalCurve* c = l->curve()) {
      const MarginalCurve::Style s = c->style();
      learner["curve"] = {{"order", s.order}, {"color", s.color}, {"linewidth", s.linewidth}, {"dashes", s.dashes}};
    }
    out["learners"].push_back(std::move(learner));
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace rrtbench::cli
