#pragma once
// The learned sampling distributions of the paper's §3: the collected samples S (Algorithm 1's
// output, the x_rand that generated the vertices of successful paths) and what is derived from
// them -- C-PDF's per-dimension histograms and C*-PDF's joint histogram.
//
// Normalisation (eq. 10): r_i = (s_i - L_i) / (U_i - L_i) per coordinate i < dim, with L, U the
// state bounds. A sample outside [L, U] (r outside [0, 1], or NaN) is an error.
//
// Bin rule: value r in [0, 1] falls in bin floor(r * bins), except r == 1 (a sample exactly
// on the upper bound), which falls in the last bin, bins - 1. Bin b is [b / bins, (b+1) / bins).
//
// Joint cell (C*-PDF): per-coordinate bins b_0..b_{dim-1} of joint_bins bins each, flattened with
// the FIRST coordinate most significant:
//     cell = ((b_0 * B + b_1) * B + b_2) * B + ...,   B = joint_bins,  0 <= cell < B^dim.
// Only non-empty cells are stored, as (cell, count) sorted by cell. B^dim is limited to 2^53
// so every cell index is exact in any JSON reader.
//
// File format ("rrtbench-distribution/2"), one JSON object, keys in this order:
//   "format":        "rrtbench-distribution/2"
//   "scenario":      scenario name;  "scenario_hash": its content hash, 16 lower-case hex digits
//   "state_names":   [dim names];  "lower", "upper": [dim numbers], the state bounds used
//   "bins":          bins per dimension of the marginals (the paper: 10)
//   "joint_bins":    bins per dimension of the joint histogram
//   "m":             |S|
//   "collection":    an object describing how S was collected (written by `rrtbench collect`;
//                    opaque here, returned as Distribution::collection)
//   "samples":       [[dim numbers] x m], S as collected, in state units
//   "normalised":    [[dim numbers] x m], eq. 10 of each sample
//   "histograms":    [[bins counts] x dim], the marginal histograms
//   "joint":         [[cell, count], ...], the non-empty joint cells, increasing cell
//   "kde":           {"space": "normalised", "rule": "scott", "bandwidth": [dim numbers]}, the
//                    kernel density's bandwidth on the normalised samples (core/kernel_density.h)
//   "gmm":           (optional) {"space": "normalised", "components": [{"weight", "mean": [dim],
//                    "covariance": [[dim] x dim]}, ...], "fit": {how it was fitted}}, the Gaussian
//                    mixture fitted to the normalised samples (core/gaussian_mixture.h)
// Everything from "normalised" to "kde" is redundant: reading rebuilds it from the samples and
// rejects a file whose stored copy disagrees (counts exactly; normalised values and bandwidths
// within 1e-12), and rejects a file written for another scenario name or content hash, or other
// state names or bounds. The mixture is not refitted on reading (EM takes up to seconds): it must
// be a proper mixture (make_gaussian_mixture's checks) with every mean inside the unit box, every
// variance at most 1, and at least 0.001 of its mass inside the bounds (estimated from 16,384
// draws), so that the gmm sampler's redraws of out-of-bounds points end.
// "/1" files (written before the fitted densities: no "kde", no "gmm") still read, with the
// bandwidth derived from their samples and no mixture; everything is written as "/2".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/gaussian_mixture.h"
#include "core/json_reader.h"
#include "core/state.h"

namespace rrtbench {

inline constexpr const char* kDistributionFormat = "rrtbench-distribution/2";
inline constexpr const char* kDistributionFormatV1 = "rrtbench-distribution/1";  // read, never written

struct JointCell {
  std::uint64_t cell = 0;  // flat index, first coordinate most significant
  std::uint64_t count = 0;
  bool operator==(const JointCell&) const = default;
};

/// Invariants (make_distribution establishes them): 1 <= dim <= kMaxStateDim; names, lower,
/// upper describe the bounds S was normalised with; samples non-empty and inside the bounds;
/// normalised[j] is eq. 10 of samples[j]; histograms[i] has `bins` counts summing to m();
/// joint is sorted by cell, counts > 0, summing to m(). Coordinates past dim are 0.
struct Distribution {
  std::string scenario;
  std::uint64_t scenario_hash = 0;
  int dim = 0;
  std::vector<std::string> names;
  State lower{};
  State upper{};
  int bins = 0;
  int joint_bins = 0;
  std::vector<State> samples;     // S
  std::vector<State> normalised;  // eq. 10, in [0, 1]
  std::vector<std::vector<std::uint64_t>> histograms;  // [dim][bins], C-PDF
  std::vector<JointCell> joint;                         // C*-PDF, sparse
  State kde_bandwidth{};                   // Scott's rule on `normalised`
  std::optional<GaussianMixture> gmm;      // fitted on `normalised`; nothing when not fitted
  OrderedJson gmm_fit = OrderedJson::object();  // how it was fitted ("fit" in the file)
  OrderedJson collection = OrderedJson::object();       // "collection" of the file it came from

  std::size_t m() const { return samples.size(); }
  /// joint_bins^dim, the number of joint cells (empty ones included).
  std::uint64_t joint_cell_count() const;
  /// Histogram i as probabilities (count / m); they sum to 1.
  std::vector<double> marginal_probabilities(int i) const;
  /// The joint cells' probabilities (count / m), aligned with `joint`; they sum to 1.
  std::vector<double> joint_probabilities() const;
};

/// Bin of a normalised value r in [0, 1] (the bin rule above). Throws std::invalid_argument
/// for r outside [0, 1] or NaN, or bins < 1.
int bin_of(double r, int bins);
/// The joint cell of a normalised state's first dim coordinates.
std::uint64_t joint_cell_of(const State& r, int dim, int joint_bins);
/// The inverse of joint_cell_of on the bins: bins_out[i] = b_i for i < dim.
void decode_joint_cell(std::uint64_t cell, int dim, int joint_bins, int* bins_out);

/// Builds S's normalisation, histograms and kernel bandwidth (not the mixture: see
/// fit_distribution_mixture). Throws std::invalid_argument when S is empty
/// ("S is empty: no successful construction run"), a sample is outside the bounds (naming the
/// sample and coordinate), a coordinate past space.dim is non-zero, bins or joint_bins < 1, or
/// joint_bins^dim > 2^53.
Distribution make_distribution(std::string scenario, std::uint64_t hash, const StateSpace& space,
                               std::vector<State> samples, int bins, int joint_bins);

/// Fits d.gmm to d.normalised (fit_gaussian_mixture) and records how in d.gmm_fit.
void fit_distribution_mixture(Distribution& d, const GmmFitOptions& options = {});


}  // namespace rrtbench
