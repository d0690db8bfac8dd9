#pragma once
// The learned sampling distributions of the paper's §3: the collected samples S (Algorithm 1's
// output, the x_rand that generated the vertices of successful paths), their normalisation, and
// what the learners (core/learning/) fitted from them.
//
// Normalisation (eq. 10): r_i = (s_i - L_i) / (U_i - L_i) per coordinate i < dim, with L, U the
// state bounds. A sample outside [L, U] (r outside [0, 1], or NaN) is an error.
//
// Bin rule: value r in [0, 1] falls in bin floor(r * bins), except r == 1 (a sample exactly
// on the upper bound), which falls in the last bin, bins - 1. Bin b is [b / bins, (b+1) / bins).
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
// then one section per learner, in the order of core/learning/learner_registry.cpp (each
// learner's header documents its section). "normalised" is redundant: reading rebuilds it from
// the samples and rejects a file whose copy disagrees (within 1e-12), and rejects a file written
// for another scenario name or content hash, or other state names or bounds.
// "/1" files (written before the fitted densities) still read; they hold only the sections of
// learners with in_format_v1(); everything is written as "/2".
#include <cstdint>
#include <string>
#include <vector>

#include <map>
#include <memory>
#include <string_view>

#include "core/json_reader.h"
#include "core/state.h"

namespace rrtbench {

inline constexpr const char* kDistributionFormat = "rrtbench-distribution/2";
inline constexpr const char* kDistributionFormatV1 = "rrtbench-distribution/1";  // read, never written

/// What a learner (core/learning/learner.h) fitted, held by the distribution under its section key.
struct LearnedSection {
  virtual ~LearnedSection() = default;
};

class LearnerTable;

/// Invariants (make_distribution establishes them): 1 <= dim <= kMaxStateDim; names, lower,
/// upper describe the bounds S was normalised with; samples non-empty and inside the bounds;
/// normalised[j] is eq. 10 of samples[j]; coordinates past dim are 0. sections holds what the
/// learners fitted, by section key: every derived learner's, and the fitted ones' when fitted.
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
  OrderedJson collection = OrderedJson::object();  // "collection" of the file it came from
  std::map<std::string, std::shared_ptr<const LearnedSection>, std::less<>> sections;

  std::size_t m() const { return samples.size(); }
  /// joint_bins^dim, the number of joint cells (empty ones included).
  std::uint64_t joint_cell_count() const;
  /// The learned section `key` as its learner's type T, or nullptr when it was not fitted.
  template <class T>
  const T* section(std::string_view key) const {
    const auto it = sections.find(key);
    return it == sections.end() ? nullptr : dynamic_cast<const T*>(it->second.get());
  }
};

/// Bin of a normalised value r in [0, 1] (the bin rule above). Throws std::invalid_argument
/// for r outside [0, 1] or NaN, or bins < 1.
int bin_of(double r, int bins);
/// The joint cell of a normalised state's first dim coordinates.
std::uint64_t joint_cell_of(const State& r, int dim, int joint_bins);
/// The inverse of joint_cell_of on the bins: bins_out[i] = b_i for i < dim.
void decode_joint_cell(std::uint64_t cell, int dim, int joint_bins, int* bins_out);

/// Builds S's normalisation and fits the derived learners of `learners` (builtin_learners() in
/// the first form; the fitted ones: fit_learners, core/learning/learner.h). Throws std::invalid_argument when S is empty
/// ("S is empty: no successful construction run"), a sample is outside the bounds (naming the
/// sample and coordinate), a coordinate past space.dim is non-zero, bins or joint_bins < 1, or
/// joint_bins^dim > 2^53.
Distribution make_distribution(std::string scenario, std::uint64_t hash, const StateSpace& space,
                               std::vector<State> samples, int bins, int joint_bins);
Distribution make_distribution(std::string scenario, std::uint64_t hash, const StateSpace& space,
                               std::vector<State> samples, int bins, int joint_bins,
                               const LearnerTable& learners);

}  // namespace rrtbench
