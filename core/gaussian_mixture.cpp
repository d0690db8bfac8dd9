#include "core/gaussian_mixture.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/normal_draw.h"
#include "core/random.h"
#include "core/samplers/discrete_draw.h"

namespace rrtbench {
namespace {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;

const double kLog2Pi = std::log(2.0 * std::numbers::pi);
constexpr int kMaxComponents = 64;

// The Cholesky factor and log-determinant of c's dim x dim block, or false when it is not
// positive definite.
bool factor(int dim, const StateMatrix& c, StateMatrix& l, double& log_det) {
  Matrix m(dim, dim);
  for (int r = 0; r < dim; ++r)
    for (int col = 0; col < dim; ++col) m(r, col) = c[static_cast<std::size_t>(r * kMaxStateDim + col)];
  const Eigen::LLT<Matrix> llt(m);
  if (llt.info() != Eigen::Success) return false;
  const Matrix lower = llt.matrixL();
  l = {};
  log_det = 0.0;
  for (int r = 0; r < dim; ++r) {
    if (!(lower(r, r) > 0.0) || !std::isfinite(lower(r, r))) return false;
    log_det += 2.0 * std::log(lower(r, r));
    for (int col = 0; col <= r; ++col) l[static_cast<std::size_t>(r * kMaxStateDim + col)] = lower(r, col);
  }
  return true;
}

double log_sum_exp(const double* v, int n) {
  double top = -INFINITY;
  for (int k = 0; k < n; ++k) top = std::max(top, v[k]);
  if (top == -INFINITY) return top;
  double s = 0.0;
  for (int k = 0; k < n; ++k) {
    // exp(+-0) is 1 exactly (C Annex F); a finite top's own term gives 0, so a call is saved.
    const double d = v[k] - top;
    s += d == 0.0 ? 1.0 : std::exp(d);
  }
  return top + std::log(s);
}

// The points as a dim x n matrix.
Matrix as_matrix(const std::vector<State>& points, int dim) {
  Matrix x(dim, static_cast<Eigen::Index>(points.size()));
  for (std::size_t j = 0; j < points.size(); ++j)
    for (int i = 0; i < dim; ++i) {
      if (!std::isfinite(points[j][i]))
        throw std::invalid_argument("fit_gaussian_mixture: point " + std::to_string(j) + " is not finite");
      x(i, static_cast<Eigen::Index>(j)) = points[j][i];
    }
  return x;
}

// k-means++ seeding (Arthur & Vassilvitskii), then Lloyd's iterations until no point moves:
// each point's cluster.
std::vector<int> k_means(const Matrix& x, int k, Rng& rng) {
  const Eigen::Index n = x.cols();
  Matrix centres(x.rows(), k);
  centres.col(0) = x.col(static_cast<Eigen::Index>(uniform_below(rng, static_cast<std::uint64_t>(n))));
  Vector nearest = (x.colwise() - centres.col(0)).colwise().squaredNorm().transpose();
  for (int c = 1; c < k; ++c) {
    const double total = nearest.sum();
    Eigen::Index pick = 0;
    if (total > 0.0) {
      // The first point whose running sum of squared distances exceeds u * total.
      const double u = rng.uniform01() * total;
      double run = 0.0;
      pick = n - 1;
      for (Eigen::Index j = 0; j < n; ++j) {
        run += nearest(j);
        if (run > u) {
          pick = j;
          break;
        }
      }
    } else {
      pick = static_cast<Eigen::Index>(uniform_below(rng, static_cast<std::uint64_t>(n)));
    }
    centres.col(c) = x.col(pick);
    nearest = nearest.cwiseMin((x.colwise() - centres.col(c)).colwise().squaredNorm().transpose());
  }
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  for (int iteration = 0; iteration < 300; ++iteration) {
    bool moved = false;
    for (Eigen::Index j = 0; j < n; ++j) {
      Eigen::Index best = 0;
      (centres.colwise() - x.col(j)).colwise().squaredNorm().minCoeff(&best);
      if (label[static_cast<std::size_t>(j)] != static_cast<int>(best)) {
        label[static_cast<std::size_t>(j)] = static_cast<int>(best);
        moved = true;
      }
    }
    if (!moved) break;
    Matrix sum = Matrix::Zero(x.rows(), k);
    Vector count = Vector::Zero(k);
    for (Eigen::Index j = 0; j < n; ++j) {
      sum.col(label[static_cast<std::size_t>(j)]) += x.col(j);
      count(label[static_cast<std::size_t>(j)]) += 1.0;
    }
    for (int c = 0; c < k; ++c)
      if (count(c) > 0.0) centres.col(c) = sum.col(c) / count(c);  // an empty cluster keeps its centre
  }
  return label;
}

struct Em {
  const Matrix& x;
  int dim, k;
  double reg;
  Vector weight;
  Matrix mean;                 // dim x k
  std::vector<Matrix> cov;     // k of dim x dim
  std::vector<Matrix> lower;   // their Cholesky factors
  Vector log_det;

  // Weights, means and covariances from responsibilities r (n x k), as scikit-learn's M-step
  // (10 * machine epsilon added to every component's mass keeps an empty one defined).
  // False when the responsibilities or a covariance are not usable (NaN, not positive definite).
  bool m_step(const Matrix& r) {
    const double n = static_cast<double>(x.cols());
    if (!r.allFinite()) return false;
    const Vector mass = r.colwise().sum().transpose().array() + 10.0 * std::numeric_limits<double>::epsilon();
    weight = mass / n;
    mean = (x * r).array().rowwise() / mass.transpose().array();
    for (int c = 0; c < k; ++c) {
      const Matrix centred = x.colwise() - mean.col(c);
      cov[static_cast<std::size_t>(c)] = (centred * r.col(c).asDiagonal() * centred.transpose()) / mass(c);
      cov[static_cast<std::size_t>(c)].diagonal().array() += reg;
      const Eigen::LLT<Matrix> llt(cov[static_cast<std::size_t>(c)]);
      if (llt.info() != Eigen::Success) return false;
      lower[static_cast<std::size_t>(c)] = llt.matrixL();
      log_det(c) = 2.0 * lower[static_cast<std::size_t>(c)].diagonal().array().log().sum();
    }
    return true;
  }

  // log(weight_c N(x_j; mean_c, cov_c)) for every point j and component c (n x k).
  Matrix log_joint() const {
    Matrix out(x.cols(), k);
    for (int c = 0; c < k; ++c) {
      Matrix z = x.colwise() - mean.col(c);
      lower[static_cast<std::size_t>(c)].triangularView<Eigen::Lower>().solveInPlace(z);
      out.col(c) = (std::log(weight(c)) - 0.5 * (dim * kLog2Pi + log_det(c))) -
                   0.5 * z.colwise().squaredNorm().transpose().array();
    }
    return out;
  }

  // log_joint()'s row j in three dimensions, the same doubles without its matrices, from
  // Eigen 3.4's operations for them (without FMA): its triangular solve of at most four rows
  // is one small panel, z_i *= 1 / L_ii and then z_s -= z_i L_si for the rows below, in turn;
  // its squared norm of a column of three sums the first two as one packet, then the third:
  // (z0^2 + z1^2) + z2^2. The bit-for-bit test is GaussianMixtureFit.SameDoublesAsTheEigenFit.
  struct Component3 {
    double constant, m0, m1, m2, inv0, inv1, inv2, l10, l20, l21;
  };
  void components3(Component3* out) const {
    for (int c = 0; c < k; ++c) {
      const Matrix& l = lower[static_cast<std::size_t>(c)];
      out[c] = {std::log(weight(c)) - 0.5 * (dim * kLog2Pi + log_det(c)),
                mean(0, c), mean(1, c), mean(2, c), 1.0 / l(0, 0), 1.0 / l(1, 1), 1.0 / l(2, 2),
                l(1, 0), l(2, 0), l(2, 1)};
    }
  }
  void log_joint3(const Component3* comps, Eigen::Index j, double* row) const {
    const double x0 = x(0, j), x1 = x(1, j), x2 = x(2, j);
    for (int c = 0; c < k; ++c) {
      const Component3& g = comps[c];
      double z0 = x0 - g.m0, z1 = x1 - g.m1, z2 = x2 - g.m2;
      z0 *= g.inv0;
      z1 -= z0 * g.l10;
      z2 -= z0 * g.l20;
      z1 *= g.inv1;
      z2 -= z1 * g.l21;
      z2 *= g.inv2;
      const double sq = (z0 * z0 + z1 * z1) + z2 * z2;
      row[c] = g.constant - 0.5 * sq;
    }
  }

  // The mean log-likelihood per point; the responsibilities into *r unless r is null.
  double e_step(Matrix* r) const {
    Component3 comps[kMaxComponents];
    const bool three = dim == 3;
    if (three) components3(comps);
    const Matrix lj = three ? Matrix() : log_joint();
    double total = 0.0;
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
      double row[kMaxComponents];
      if (three)
        log_joint3(comps, j, row);
      else
        for (int c = 0; c < k; ++c) row[c] = lj(j, c);
      const double l = log_sum_exp(row, k);
      total += l;
      if (r != nullptr)
        for (int c = 0; c < k; ++c) (*r)(j, c) = std::exp(row[c] - l);
    }
    return total / static_cast<double>(x.cols());
  }
};

}  // namespace

double GaussianMixture::log_density(const State& x) const {
  double terms[kMaxComponents];
  const int k = static_cast<int>(components.size());
  for (int c = 0; c < k; ++c) {
    const GaussianComponent& g = components[static_cast<std::size_t>(c)];
    // z = L^-1 (x - mean) by forward substitution.
    double z[kMaxStateDim];
    double q = 0.0;
    for (int r = 0; r < dim; ++r) {
      double v = x[r] - g.mean[r];
      for (int col = 0; col < r; ++col) v -= g.cholesky[static_cast<std::size_t>(r * kMaxStateDim + col)] * z[col];
      z[r] = v / g.cholesky[static_cast<std::size_t>(r * kMaxStateDim + r)];
      q += z[r] * z[r];
    }
    terms[c] = std::log(g.weight) - 0.5 * (dim * kLog2Pi + g.log_det + q);
  }
  return log_sum_exp(terms, k);
}

double mass_inside_unit_box(const GaussianMixture& m, const std::array<bool, kMaxStateDim>& circular, int draws,
                            std::uint64_t seed) {
  Rng rng(seed);
  NormalDraw normal;
  int inside = 0;
  for (int j = 0; j < draws; ++j) {
    const State v = m.draw(rng, normal);
    bool in = true;
    for (int i = 0; i < m.dim; ++i) in = in && (circular[static_cast<std::size_t>(i)] || (v[i] >= 0.0 && v[i] <= 1.0));
    inside += in;
  }
  return static_cast<double>(inside) / draws;
}

GaussianMixture make_gaussian_mixture(int dim, std::vector<GaussianComponent> components) {
  if (dim < 1 || dim > kMaxStateDim)
    throw std::invalid_argument("Gaussian mixture: dimension " + std::to_string(dim) + " is not in [1, " +
                                std::to_string(kMaxStateDim) + "]");
  if (components.empty() || components.size() > kMaxComponents)
    throw std::invalid_argument("Gaussian mixture: needs 1 to " + std::to_string(kMaxComponents) + " components, found " +
                                std::to_string(components.size()));
  double total = 0.0;
  for (std::size_t c = 0; c < components.size(); ++c) {
    GaussianComponent& g = components[c];
    const std::string who = "Gaussian mixture component " + std::to_string(c) + ": ";
    if (!(g.weight > 0.0) || !std::isfinite(g.weight))
      throw std::invalid_argument(who + "weight " + std::to_string(g.weight) + " is not positive and finite");
    total += g.weight;
    for (int i = 0; i < dim; ++i) {
      if (!std::isfinite(g.mean[i])) throw std::invalid_argument(who + "mean is not finite");
      for (int j = 0; j < dim; ++j) {
        const double a = g.covariance[static_cast<std::size_t>(i * kMaxStateDim + j)];
        const double b = g.covariance[static_cast<std::size_t>(j * kMaxStateDim + i)];
        if (!std::isfinite(a)) throw std::invalid_argument(who + "covariance is not finite");
        if (std::fabs(a - b) > 1e-12 * std::max({std::fabs(a), std::fabs(b), 1e-300}))
          throw std::invalid_argument(who + "covariance is not symmetric at (" + std::to_string(i) + ", " +
                                      std::to_string(j) + ")");
      }
    }
    if (!factor(dim, g.covariance, g.cholesky, g.log_det))
      throw std::invalid_argument(who + "covariance is not positive definite");
  }
  if (!(std::fabs(total - 1.0) <= 1e-9))
    throw std::invalid_argument("Gaussian mixture: weights sum to " + std::to_string(total) + ", not 1");
  return GaussianMixture{dim, std::move(components)};
}

GmmFit fit_gaussian_mixture_k(const std::vector<State>& points, int dim, int k, const GmmFitOptions& options) {
  if (dim < 1 || dim > kMaxStateDim) throw std::invalid_argument("fit_gaussian_mixture: bad dimension " + std::to_string(dim));
  if (k < 1 || k > kMaxComponents)
    throw std::invalid_argument("fit_gaussian_mixture: components must be in [1, " + std::to_string(kMaxComponents) + "]");
  if (points.size() < static_cast<std::size_t>(k))
    throw std::invalid_argument("fit_gaussian_mixture: " + std::to_string(points.size()) + " points for " +
                                std::to_string(k) + " components");
  const Matrix x = as_matrix(points, dim);
  const Eigen::Index n = x.cols();
  // Every component count has its own generator (its seedings draw from it in turn), so a count's
  // fit does not depend on which other counts were fitted.
  std::uint64_t stream = options.seed ^ (static_cast<std::uint64_t>(k) * 0x9e3779b97f4a7c15ULL);
  Rng rng(splitmix64(stream));
  GmmFit best;
  best.mean_log_likelihood = -INFINITY;
  std::vector<std::vector<int>> earlier_labels;
  for (int init = 0; init < std::max(options.inits, 1); ++init) {
    std::vector<int> label = k_means(x, k, rng);
    // The same clusters as an earlier seeding (always so for one component) give the same EM
    // run to the bit, whose likelihood cannot beat the one kept: skipped.
    if (std::find(earlier_labels.begin(), earlier_labels.end(), label) != earlier_labels.end()) continue;
    Em em{x, dim, k, options.reg_covar, Vector(k), Matrix(dim, k), std::vector<Matrix>(static_cast<std::size_t>(k)),
          std::vector<Matrix>(static_cast<std::size_t>(k)), Vector(k)};
    Matrix r = Matrix::Zero(n, k);
    for (Eigen::Index j = 0; j < n; ++j) r(j, label[static_cast<std::size_t>(j)]) = 1.0;
    earlier_labels.push_back(std::move(label));
    if (!em.m_step(r)) continue;
    double ll = -INFINITY;
    int iterations = 0;
    bool converged = false;
    bool failed = false;
    while (iterations < options.max_iterations) {
      const double next = em.e_step(&r);
      ++iterations;
      if (!em.m_step(r)) {
        failed = true;
        break;
      }
      if (std::fabs(next - ll) < options.tolerance) {
        converged = true;
        break;
      }
      ll = next;
    }
    if (failed) continue;
    const double final_ll = em.e_step(nullptr);  // of the parameters kept
    if (!(final_ll > best.mean_log_likelihood)) continue;
    std::vector<GaussianComponent> comps(static_cast<std::size_t>(k));
    for (int c = 0; c < k; ++c) {
      GaussianComponent& g = comps[static_cast<std::size_t>(c)];
      g.weight = em.weight(c);
      for (int i = 0; i < dim; ++i) {
        g.mean[i] = em.mean(i, c);
        for (int j = 0; j < dim; ++j)
          // Symmetric exactly: the product above can differ in the last bit across the diagonal.
          g.covariance[static_cast<std::size_t>(i * kMaxStateDim + j)] =
              0.5 * (em.cov[static_cast<std::size_t>(c)](i, j) + em.cov[static_cast<std::size_t>(c)](j, i));
      }
    }
    // The weights as make_gaussian_mixture checks them: renormalised, since the mass epsilon
    // makes them sum to 1 only within rounding.
    double total = 0.0;
    for (const auto& g : comps) total += g.weight;
    for (auto& g : comps) g.weight /= total;
    best.mixture = make_gaussian_mixture(dim, std::move(comps));
    best.mean_log_likelihood = final_ll;
    best.iterations = iterations;
    best.converged = converged;
  }
  if (best.mixture.components.empty())
    throw std::invalid_argument("fit_gaussian_mixture: no seeding of " + std::to_string(k) +
                                " components gave positive-definite covariances");
  best.options = options;
  return best;
}

namespace {
int mixture_parameters(int k, int dim) { return (k - 1) + k * dim + k * dim * (dim + 1) / 2; }
}  // namespace

GmmFit fit_gaussian_mixture(const std::vector<State>& points, int dim, const GmmFitOptions& options) {
  if (options.min_components < 1 || options.max_components < options.min_components)
    throw std::invalid_argument("fit_gaussian_mixture: component range [" + std::to_string(options.min_components) +
                                ", " + std::to_string(options.max_components) + "] is empty");
  const double n = static_cast<double>(points.size());
  GmmFit chosen;
  double chosen_bic = INFINITY;
  std::vector<double> bic;
  for (int k = options.min_components; k <= options.max_components; ++k) {
    // Beyond the first count, one with as many parameters as points is not fitted: its
    // likelihood is unbounded but for the regulariser, and BIC would choose it on a small S.
    if (points.size() < static_cast<std::size_t>(k) ||
        (k > options.min_components && mixture_parameters(k, dim) >= static_cast<int>(points.size()))) {
      bic.push_back(INFINITY);
      continue;
    }
    GmmFit fit;
    try {
      fit = fit_gaussian_mixture_k(points, dim, k, options);
    } catch (const std::invalid_argument&) {  // no seeding of this count converged to a usable fit
      bic.push_back(INFINITY);
      continue;
    }
    const double b = -2.0 * fit.mean_log_likelihood * n + mixture_parameters(k, dim) * std::log(n);
    bic.push_back(b);
    if (b < chosen_bic) {
      chosen_bic = b;
      chosen = std::move(fit);
    }
  }
  if (chosen.mixture.components.empty())
    throw std::invalid_argument("fit_gaussian_mixture: no component count gave a usable fit of " +
                                std::to_string(points.size()) + " points");
  chosen.bic = std::move(bic);
  return chosen;
}

}  // namespace rrtbench
