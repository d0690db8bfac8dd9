#include "core/distribution.h"

#include "core/learning/learner_registry.h"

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

Distribution make_distribution(std::string scenario, std::uint64_t hash, const StateSpace& space,
                               std::vector<State> samples, int bins, int joint_bins) {
  return make_distribution(std::move(scenario), hash, space, std::move(samples), bins, joint_bins, builtin_learners());
}

Distribution make_distribution(std::string scenario, std::uint64_t hash, const StateSpace& space,
                               std::vector<State> samples, int bins, int joint_bins,
                               const LearnerTable& learners) {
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

  // Eq. 10.
  d.normalised.resize(d.samples.size());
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
    }
    d.normalised[j] = r;
  }
  for (const auto& l : learners.all())
    if (l->derived()) d.sections[std::string(l->section())] = l->fit(d, space);
  return d;
}

}  // namespace rrtbench
