#include "core/learning/kde_learner.h"

#include <algorithm>
#include <cmath>

namespace rrtbench {

std::shared_ptr<const LearnedSection> KdeLearner::fit(const Distribution& d, const StateSpace& space) const {
  auto f = std::make_shared<KernelDensityFit>();
  f->bandwidth = scott_bandwidth(d.normalised, d.dim, circular_coordinates(space));
  return f;
}

OrderedJson KdeLearner::write(const LearnedSection& fitted, const Distribution& d) const {
  OrderedJson kde;
  kde["space"] = "normalised";
  kde["rule"] = "scott";
  kde["bandwidth"] = coords_json(static_cast<const KernelDensityFit&>(fitted).bandwidth, d.dim);
  return kde;
}

std::shared_ptr<const LearnedSection> KdeLearner::read(const Json& j, SectionInput& in) const {
  const State& want = in.d.section<KernelDensityFit>(kKdeSection)->bandwidth;
  ObjectReader kde(in.ctx, j, in.pointer);
  const auto space_name = kde.string("space");
  const auto rule = kde.string("rule");
  std::optional<std::vector<double>> h;
  if (const Json* b = kde.get("bandwidth")) h = read_numbers(in.ctx, *b, in.pointer + "/bandwidth", in.d.dim);
  kde.finish();
  if (space_name && *space_name != "normalised")
    in.ctx.error(in.pointer + "/space", "expected \"normalised\", found \"" + *space_name + "\"");
  if (rule && *rule != "scott") in.ctx.error(in.pointer + "/rule", "expected \"scott\", found \"" + *rule + "\"");
  in.throw_if_any();
  for (int i = 0; i < in.d.dim; ++i)
    if (!(std::fabs((*h)[static_cast<std::size_t>(i)] - want[i]) <= 1e-12 * want[i]))
      in.errors.fail(json_pointer_child(in.pointer + "/bandwidth", static_cast<std::size_t>(i)),
                     "is " + number_text((*h)[static_cast<std::size_t>(i)]) + " but Scott's rule on the samples gives " +
                         number_text(want[i]));
  return in.d.sections.at(kKdeSection);
}

std::vector<double> KdeLearner::marginal(const LearnedSection& fitted, const Distribution& d, const StateSpace& space,
                                         int i, const std::vector<double>& r) const {
  const bool wraps = space.spans_circle(i);
  const double h = static_cast<const KernelDensityFit&>(fitted).bandwidth[i];
  const double w = 1.0 / static_cast<double>(d.normalised.size());
  std::vector<double> y(r.size(), 0.0);
  for (const State& c : d.normalised) {
    const double mu = c[i];
    const double inside = normal_cdf((1.0 - mu) / h) - normal_cdf((0.0 - mu) / h);
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (wraps)
        for (int shift = -2; shift <= 2; ++shift) y[k] += w * normal_pdf((r[k] + shift - mu) / h) / h;
      else
        y[k] += w * normal_pdf((r[k] - mu) / h) / h / std::max(inside, 1e-300);
    }
  }
  return y;
}

}  // namespace rrtbench
