#include "core/distribution.h"

#include "core/kernel_density.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace rrtbench {
namespace {

constexpr int kMaxBins = 1'000'000;
constexpr std::uint64_t kMaxJointCells = std::uint64_t{1} << 53;

std::string num(double v) { return Json(v).dump(); }

// B^dim, or 0 when it exceeds kMaxJointCells.
std::uint64_t cells_or_zero(int joint_bins, int dim) {
  std::uint64_t n = 1;
  for (int i = 0; i < dim; ++i) {
    if (n > kMaxJointCells / static_cast<std::uint64_t>(joint_bins)) return 0;
    n *= static_cast<std::uint64_t>(joint_bins);
  }
  return n;
}

}  // namespace

int bin_of(double r, int bins) {
  if (bins < 1) throw std::invalid_argument("bins must be >= 1, found " + std::to_string(bins));
  if (!(r >= 0.0 && r <= 1.0))
    throw std::invalid_argument("normalised value " + num(r) + " is outside [0, 1]");
  if (r == 1.0) return bins - 1;
  // r < 1, but r * bins can round up to bins for r within an ulp of 1.
  return std::min(static_cast<int>(r * bins), bins - 1);
}

std::uint64_t joint_cell_of(const State& r, int dim, int joint_bins) {
  std::uint64_t cell = 0;
  for (int i = 0; i < dim; ++i)
    cell = cell * static_cast<std::uint64_t>(joint_bins) +
           static_cast<std::uint64_t>(bin_of(r[i], joint_bins));
  return cell;
}

void decode_joint_cell(std::uint64_t cell, int dim, int joint_bins, int* bins_out) {
  const auto b = static_cast<std::uint64_t>(joint_bins);
  for (int i = dim - 1; i >= 0; --i) {
    bins_out[i] = static_cast<int>(cell % b);
    cell /= b;
  }
}

std::uint64_t Distribution::joint_cell_count() const { return cells_or_zero(joint_bins, dim); }

std::vector<double> Distribution::marginal_probabilities(int i) const {
  std::vector<double> p;
  p.reserve(histograms.at(static_cast<std::size_t>(i)).size());
  for (std::uint64_t c : histograms[static_cast<std::size_t>(i)])
    p.push_back(static_cast<double>(c) / static_cast<double>(m()));
  return p;
}

std::vector<double> Distribution::joint_probabilities() const {
  std::vector<double> p;
  p.reserve(joint.size());
  for (const JointCell& c : joint) p.push_back(static_cast<double>(c.count) / static_cast<double>(m()));
  return p;
}

Distribution make_distribution(std::string scenario, std::uint64_t hash, const StateSpace& space,
                               std::vector<State> samples, int bins, int joint_bins) {
  const int dim = space.dim;
  if (dim < 1 || dim > kMaxStateDim)
    throw std::invalid_argument("state dimension " + std::to_string(dim) + " is not in [1, " +
                                std::to_string(kMaxStateDim) + "]");
  if (static_cast<int>(space.names.size()) != dim)
    throw std::invalid_argument("the state space has " + std::to_string(space.names.size()) +
                                " names for " + std::to_string(dim) + " coordinates");
  for (int i = 0; i < dim; ++i)
    if (!(space.lower[i] < space.upper[i]) || !std::isfinite(space.lower[i]) ||
        !std::isfinite(space.upper[i]))
      throw std::invalid_argument("bounds of " + space.names[i] + " are not finite with lower < upper: [" +
                                  num(space.lower[i]) + ", " + num(space.upper[i]) + "]");
  if (bins < 1 || bins > kMaxBins)
    throw std::invalid_argument("bins must be in [1, " + std::to_string(kMaxBins) + "], found " +
                                std::to_string(bins));
  if (joint_bins < 1)
    throw std::invalid_argument("joint_bins must be >= 1, found " + std::to_string(joint_bins));
  if (cells_or_zero(joint_bins, dim) == 0)
    throw std::invalid_argument("joint_bins^dim = " + std::to_string(joint_bins) + "^" +
                                std::to_string(dim) + " exceeds 2^53 cells");
  if (samples.empty()) throw std::invalid_argument("S is empty: no successful construction run");

  Distribution d;
  d.scenario = std::move(scenario);
  d.scenario_hash = hash;
  d.dim = dim;
  d.names = space.names;
  for (int i = 0; i < dim; ++i) {
    d.lower[i] = space.lower[i];
    d.upper[i] = space.upper[i];
  }
  d.bins = bins;
  d.joint_bins = joint_bins;
  d.samples = std::move(samples);

  // Eq. 10, then the marginal histograms and each sample's joint cell.
  d.normalised.resize(d.samples.size());
  d.histograms.assign(static_cast<std::size_t>(dim), std::vector<std::uint64_t>(static_cast<std::size_t>(bins), 0));
  std::vector<std::uint64_t> cells(d.samples.size());
  for (std::size_t j = 0; j < d.samples.size(); ++j) {
    const State& s = d.samples[j];
    State r{};
    for (int i = 0; i < kMaxStateDim; ++i) {
      if (i >= dim) {
        if (s[i] != 0.0)
          throw std::invalid_argument("sample " + std::to_string(j) + ": coordinate " +
                                      std::to_string(i) + " past the state dimension " +
                                      std::to_string(dim) + " is " + num(s[i]) + ", not 0");
        continue;
      }
      r[i] = (s[i] - d.lower[i]) / (d.upper[i] - d.lower[i]);
      if (!(r[i] >= 0.0 && r[i] <= 1.0))
        throw std::invalid_argument("sample " + std::to_string(j) + ": coordinate " + d.names[i] +
                                    " = " + num(s[i]) + " is outside its bounds [" +
                                    num(d.lower[i]) + ", " + num(d.upper[i]) + "]");
      ++d.histograms[static_cast<std::size_t>(i)][static_cast<std::size_t>(bin_of(r[i], bins))];
    }
    d.normalised[j] = r;
    cells[j] = joint_cell_of(r, dim, joint_bins);
  }
  std::sort(cells.begin(), cells.end());
  for (std::uint64_t c : cells) {
    if (!d.joint.empty() && d.joint.back().cell == c)
      ++d.joint.back().count;
    else
      d.joint.push_back({c, 1});
  }
  std::array<bool, kMaxStateDim> circular{};
  for (int i = 0; i < dim; ++i) circular[static_cast<std::size_t>(i)] = space.spans_circle(i);
  d.kde_bandwidth = scott_bandwidth(d.normalised, dim, circular);
  return d;
}

void fit_distribution_mixture(Distribution& d, const GmmFitOptions& options) {
  const GmmFit fit = fit_gaussian_mixture(d.normalised, d.dim, options);
  d.gmm = fit.mixture;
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
  d.gmm_fit = std::move(info);
}

}  // namespace rrtbench
