#include "core/kernel_density.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace rrtbench {

State scott_bandwidth(const std::vector<State>& points, int dim, const std::array<bool, kMaxStateDim>& circular) {
  if (points.empty()) throw std::invalid_argument("scott_bandwidth: no points");
  const double n = static_cast<double>(points.size());
  const double factor = std::pow(n, -1.0 / (dim + 4));
  State h{};
  for (int i = 0; i < dim; ++i) {
    double mean = 0.0;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (!std::isfinite(points[j][i]))
        throw std::invalid_argument("scott_bandwidth: point " + std::to_string(j) + " is not finite");
      mean += points[j][i];
    }
    mean /= n;
    if (circular[static_cast<std::size_t>(i)]) {
      double c = 0.0, s = 0.0;
      for (const State& p : points) {
        c += std::cos(2.0 * std::numbers::pi * p[i]);
        s += std::sin(2.0 * std::numbers::pi * p[i]);
      }
      const double r = std::min(std::hypot(c, s) / n, 1.0);
      const double sigma = r > 0.0 ? std::sqrt(-2.0 * std::log(r)) / (2.0 * std::numbers::pi) : INFINITY;
      h[i] = std::clamp(sigma * factor, kMinBandwidth, 1.0);
      continue;
    }
    double ss = 0.0;
    for (const State& p : points) ss += (p[i] - mean) * (p[i] - mean);
    const double sigma = points.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0;
    h[i] = std::max(sigma * factor, kMinBandwidth);
  }
  return h;
}

double kernel_log_density(const std::vector<State>& points, int dim, const State& bandwidth, const State& x) {
  double norm = 0.0;  // log of the kernel's normalising constant
  for (int i = 0; i < dim; ++i) norm -= std::log(bandwidth[i]) + 0.5 * std::log(2.0 * std::numbers::pi);
  // log-sum-exp over the kernels, shifted by the largest exponent.
  double top = -INFINITY;
  std::vector<double> e(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) {
    double q = 0.0;
    for (int i = 0; i < dim; ++i) {
      const double z = (x[i] - points[j][i]) / bandwidth[i];
      q += z * z;
    }
    e[j] = -0.5 * q;
    top = std::max(top, e[j]);
  }
  if (top == -INFINITY) return top;
  double s = 0.0;
  for (double v : e) s += std::exp(v - top);
  return norm + top + std::log(s) - std::log(static_cast<double>(points.size()));
}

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
