#include "core/learning/gmm_learner.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rrtbench {
namespace {

constexpr double kMinMassInside = 1e-3;  // of a stored mixture: see the header

OrderedJson fit_info(const GmmFit& fit, const GmmFitOptions& options) {
  OrderedJson info;
  info["method"] = "EM, full covariances";
  info["init"] = "k-means++ seeding, then k-means";
  info["components_range"] = {options.min_components, options.max_components};
  info["chosen_by"] = "BIC";
  OrderedJson bic = OrderedJson::array();
  for (double b : fit.bic) bic.push_back(std::isfinite(b) ? OrderedJson(b) : OrderedJson(nullptr));
  info["bic"] = std::move(bic);
  info["components"] = fit.mixture.components.size();
  // BIC's choice at the top of the range may mean the range, not the data, set the size.
  info["chosen_at_range_top"] = static_cast<int>(fit.mixture.components.size()) == options.max_components;
  info["inits"] = options.inits;
  info["max_iterations"] = options.max_iterations;
  info["tolerance"] = options.tolerance;
  info["reg_covar"] = options.reg_covar;
  info["seed"] = options.seed;
  info["iterations"] = fit.iterations;
  info["converged"] = fit.converged;
  info["mean_log_likelihood"] = fit.mean_log_likelihood;
  return info;
}

// One component: weight, a mean in the unit box, a dim x dim covariance with variances <= 1.
GaussianComponent read_component(const Json& j, const std::string& p, SectionInput& in) {
  const int dim = in.d.dim;
  ObjectReader cr(in.ctx, j, p);
  GaussianComponent g;
  if (auto w = cr.number("weight")) g.weight = *w;
  if (const Json* m = cr.get("mean"))
    if (auto v = read_numbers(in.ctx, *m, p + "/mean", dim)) std::copy(v->begin(), v->end(), g.mean.begin());
  if (const Json* cov = cr.get("covariance")) {
    if (!cov->is_array() || static_cast<int>(cov->size()) != dim) {
      in.ctx.error(p + "/covariance", "expected " + std::to_string(dim) + " rows of " + std::to_string(dim) + " numbers");
    } else {
      for (int row = 0; row < dim; ++row)
        if (auto v = read_numbers(in.ctx, (*cov)[static_cast<std::size_t>(row)],
                                  json_pointer_child(p + "/covariance", static_cast<std::size_t>(row)), dim))
          for (int col = 0; col < dim; ++col)
            g.covariance[static_cast<std::size_t>(row * kMaxStateDim + col)] = (*v)[static_cast<std::size_t>(col)];
    }
  }
  cr.finish();
  in.throw_if_any();
  for (int i = 0; i < dim; ++i) {
    if (!(g.mean[i] >= 0.0 && g.mean[i] <= 1.0))
      in.errors.fail(json_pointer_child(p + "/mean", static_cast<std::size_t>(i)),
                     "is " + number_text(g.mean[i]) + ", outside the normalised bounds [0, 1]");
    const double var = g.covariance[static_cast<std::size_t>(i * kMaxStateDim + i)];
    if (!(var <= 1.0))
      in.errors.fail(p + "/covariance", "variance " + number_text(var) + " of coordinate " + std::to_string(i) +
                                            " exceeds 1 (the normalised bounds' width)");
  }
  return g;
}

}  // namespace

std::shared_ptr<const LearnedSection> GmmLearner::fit(const Distribution& d, const StateSpace&) const {
  const GmmFitOptions options;
  const GmmFit fit = fit_gaussian_mixture(d.normalised, d.dim, options);
  auto s = std::make_shared<GmmSection>();
  s->mixture = fit.mixture;
  s->fit = fit_info(fit, options);
  return s;
}

OrderedJson GmmLearner::write(const LearnedSection& fitted, const Distribution& d) const {
  const auto& s = static_cast<const GmmSection&>(fitted);
  OrderedJson gmm, components = OrderedJson::array();
  gmm["space"] = "normalised";
  for (const GaussianComponent& g : s.mixture.components) {
    OrderedJson c, cov = OrderedJson::array();
    c["weight"] = g.weight;
    c["mean"] = coords_json(g.mean, d.dim);
    for (int r = 0; r < d.dim; ++r) {
      OrderedJson row = OrderedJson::array();
      for (int col = 0; col < d.dim; ++col) row.push_back(g.covariance[static_cast<std::size_t>(r * kMaxStateDim + col)]);
      cov.push_back(std::move(row));
    }
    c["covariance"] = std::move(cov);
    components.push_back(std::move(c));
  }
  gmm["components"] = std::move(components);
  gmm["fit"] = s.fit;
  return gmm;
}

std::shared_ptr<const LearnedSection> GmmLearner::read(const Json& j, SectionInput& in) const {
  const std::string& at = in.pointer;
  ObjectReader r(in.ctx, j, at);
  const auto space_name = r.string("space");
  const Json* comps = r.get("components");
  const Json* fit = r.get("fit");
  r.finish();
  if (space_name && *space_name != "normalised")
    in.ctx.error(at + "/space", "expected \"normalised\", found \"" + *space_name + "\"");
  if (fit && !fit->is_object()) in.ctx.error(at + "/fit", std::string("expected an object, found ") + json_type_name(*fit));
  if (comps && (!comps->is_array() || comps->empty()))
    in.ctx.error(at + "/components", "expected a non-empty array of components");
  in.throw_if_any();
  std::vector<GaussianComponent> out;
  for (std::size_t c = 0; c < comps->size(); ++c)
    out.push_back(read_component((*comps)[c], json_pointer_child(at + "/components", c), in));
  auto s = std::make_shared<GmmSection>();
  s->fit = OrderedJson::parse(fit->dump());
  try {
    s->mixture = make_gaussian_mixture(in.d.dim, std::move(out));
  } catch (const std::invalid_argument& e) {
    in.errors.fail(at + "/components", e.what());
  }
  // The gmm sampler redraws a point outside the bounds: a mixture with almost no mass inside
  // (a fit always has plenty, its data are inside) would make it redraw for ever.
  const double inside = mass_inside_unit_box(s->mixture, circular_coordinates(in.space));
  if (inside < kMinMassInside)
    in.errors.fail(at + "/components", "only " + number_text(inside) +
                                           " of the mixture's mass lies inside the state bounds (at least " +
                                           number_text(kMinMassInside) + " is needed for drawing from it to end)");
  return s;
}

std::string GmmLearner::label(const LearnedSection& fitted) const {
  const std::size_t k = static_cast<const GmmSection&>(fitted).mixture.components.size();
  return "Gaussian mixture (gmm, " + std::to_string(k) + " component" + (k == 1 ? "" : "s") + " by BIC)";
}

std::vector<double> GmmLearner::marginal(const LearnedSection& fitted, const Distribution&, const StateSpace& space,
                                         int i, const std::vector<double>& r) const {
  const bool wraps = space.spans_circle(i);
  std::vector<double> y(r.size(), 0.0);
  for (const GaussianComponent& g : static_cast<const GmmSection&>(fitted).mixture.components) {
    const double mu = g.mean[i], sd = std::sqrt(g.covariance[static_cast<std::size_t>(i * kMaxStateDim + i)]);
    for (std::size_t k = 0; k < r.size(); ++k) {
      if (wraps)
        for (int shift = -2; shift <= 2; ++shift) y[k] += g.weight * normal_pdf((r[k] + shift - mu) / sd) / sd;
      else
        y[k] += g.weight * normal_pdf((r[k] - mu) / sd) / sd;
    }
  }
  if (!wraps) {
    double mass = 0.0;
    for (std::size_t k = 1; k < r.size(); ++k) mass += (y[k] + y[k - 1]) / 2.0 * (r[k] - r[k - 1]);
    for (double& v : y) v /= std::max(mass, 1e-300);
  }
  return y;
}

}  // namespace rrtbench
