#pragma once
// A Gaussian mixture over the first `dim` coordinates of a State, and its fit by EM: k-means++
// seeding, then Lloyd's k-means, then EM with full covariances, each covariance plus
// reg_covar on its diagonal (as scikit-learn's GaussianMixture does, so the fit can be checked
// against it), the number of components chosen by BIC over [min_components, max_components].
//
// The fit is a function of the points and the options only: its random choices (the k-means++
// seeds) come from options.seed, so the same S always gives the same mixture.
#include <array>
#include <cstdint>
#include <vector>

#include "core/normal_draw.h"
#include "core/random.h"
#include "core/state.h"

namespace rrtbench {

using StateMatrix = std::array<double, kMaxStateDim * kMaxStateDim>;  // row-major, dim x dim used

struct GaussianComponent {
  double weight = 0.0;
  State mean{};
  StateMatrix covariance{};
  StateMatrix cholesky{};  // lower-triangular L with L L^T = covariance (derived)
  double log_det = 0.0;    // log |covariance| (derived)
};

struct GaussianMixture {
  int dim = 0;
  std::vector<GaussianComponent> components;
  /// log of the mixture's density at x (the unbounded mixture: no truncation, no wrapping).
  double log_density(const State& x) const;
  /// One draw of the unbounded mixture: a component by its cumulative weight (one uniform01;
  /// the last takes whatever rounding leaves above the sum), then mean + L z with z's `dim`
  /// standard normals from `normal`. The gmm sampler, the reader's mass check and the tests all
  /// draw through this, so they agree draw for draw. Allocates nothing.
  State draw(Rng& rng, NormalDraw& normal) const {
    const double u = rng.uniform01();
    std::size_t c = 0;
    double run = components[0].weight;
    while (c + 1 < components.size() && u >= run) run += components[++c].weight;
    const GaussianComponent& g = components[c];
    double z[kMaxStateDim];
    for (int i = 0; i < dim; ++i) z[i] = normal.draw(rng);
    State r{};
    for (int i = 0; i < dim; ++i) {
      double v = g.mean[i];
      for (int j = 0; j <= i; ++j) v += g.cholesky[static_cast<std::size_t>(i * kMaxStateDim + j)] * z[j];
      r[i] = v;
    }
    return r;
  }
};

/// The mixture of these weights, means and covariances with each covariance's Cholesky factor
/// and log-determinant filled in. Throws std::invalid_argument naming the component and what is
/// wrong unless 1 <= dim <= kMaxStateDim, there is at least one component, every weight is
/// positive and finite, the weights sum to 1 within 1e-9, and every mean and covariance is
/// finite, symmetric (within 1e-12 relative) and positive definite.
GaussianMixture make_gaussian_mixture(int dim, std::vector<GaussianComponent> components);

/// The share of the mixture's mass inside [0, 1] on every coordinate that is not `circular`
/// (period 1, never out of bounds), estimated from `draws` draws of a generator of its own.
double mass_inside_unit_box(const GaussianMixture& m, const std::array<bool, kMaxStateDim>& circular, int draws = 16384,
                            std::uint64_t seed = 1);

struct GmmFitOptions {
  int min_components = 1;
  int max_components = 8;
  int inits = 3;             // k-means++ seedings per component count; the most likely fit is kept
  int max_iterations = 500;  // EM iterations per seeding
  double tolerance = 1e-6;   // stop when the mean log-likelihood per point changes by less
  double reg_covar = 1e-6;   // added to every covariance's diagonal (scikit-learn's default)
  std::uint64_t seed = 1;    // the k-means++ seeds' generator
};

struct GmmFit {
  GaussianMixture mixture;
  GmmFitOptions options;
  std::vector<double> bic;       // per component count from options.min_components; inf when skipped
  double mean_log_likelihood = 0.0;  // of the points under `mixture`
  int iterations = 0;            // EM iterations of the kept seeding
  bool converged = false;
};

/// EM with exactly k components (the best of options.inits seedings). Throws
/// std::invalid_argument when k < 1, there are fewer than k points, or a point is not finite.
GmmFit fit_gaussian_mixture_k(const std::vector<State>& points, int dim, int k, const GmmFitOptions& options);

/// The fit of least BIC = -2 log L + p log n (p = k - 1 + k dim + k dim (dim + 1) / 2) over the
/// options' component counts. Skipped (BIC inf): counts above the first with p >= n (more
/// parameters than points), and counts none of whose seedings gave a usable fit. Throws
/// std::invalid_argument when no count is left.
GmmFit fit_gaussian_mixture(const std::vector<State>& points, int dim, const GmmFitOptions& options = {});

}  // namespace rrtbench
