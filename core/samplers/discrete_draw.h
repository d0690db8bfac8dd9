#pragma once
// Drawing an index from a histogram: the alias table (Vose's method, O(1) per draw) and the
// paper's discrete rejection sampling with a uniform proposal (§3, "Sampling data from the
// custom distribution").
//
// Weights are non-negative integers (histogram counts), so both methods are exact: index i is
// drawn with probability w_i / sum(w), up to the generator's own uniformity. Every random
// number comes from the Rng passed to draw(); nothing allocates after construction.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/random.h"

namespace rrtbench {

/// How a custom sampler draws its bins. kRejection is the paper's method; kAlias draws from
/// exactly the same distribution with a different random stream, in O(1).
enum class DrawMethod { kAlias, kRejection };

/// "alias" / "rejection".
const char* draw_method_name(DrawMethod m);
/// The inverse of draw_method_name; nothing for any other text.
std::optional<DrawMethod> parse_draw_method(std::string_view name);

/// Uniform integer in [0, n), n >= 1: Lemire's multiply-and-shift with rejection of the biased
/// low range, so it is exactly uniform. Uses one rng.next() except with probability < n / 2^64.
inline std::uint64_t uniform_below(Rng& rng, std::uint64_t n) {
  __extension__ using U128 = unsigned __int128;
  U128 m = static_cast<U128>(rng.next()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    while (low < threshold) {
      m = static_cast<U128>(rng.next()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

/// Vose's alias table over weights w_0..w_{n-1} (integers, sum > 0, n * sum < 2^64).
/// draw(): column k uniform in [0, n), then k itself when uniform_below(sum) < threshold_k,
/// else alias_k. Thresholds are integers in [0, sum], so the table is exact. Two Rng draws per
/// call. Zero weights are allowed (such a column always goes to its alias).
class AliasTable {
 public:
  AliasTable() = default;
  /// Throws std::invalid_argument when weights is empty, sums to 0, or is too large.
  explicit AliasTable(std::span<const std::uint64_t> weights);

  std::size_t draw(Rng& rng) const {
    const std::uint64_t k = uniform_below(rng, threshold_.size());
    return uniform_below(rng, total_) < threshold_[k] ? k : alias_[k];
  }
  std::size_t size() const { return threshold_.size(); }
  std::uint64_t total() const { return total_; }

 private:
  std::vector<std::uint64_t> threshold_;
  std::vector<std::uint32_t> alias_;
  std::uint64_t total_ = 0;
};

/// A distribution over the indices [0, domain) given by its non-empty entries, drawn with
/// either method. Two layouts:
///  - dense (from_dense): one weight per index, looked up directly (C-PDF's 10-bin marginals);
///  - sparse (from_sparse): entries sorted by index, looked up by binary search (C*-PDF's joint
///    histogram, whose domain bins^dim can be 10^6 or more with a few hundred non-empty cells).
///
/// kRejection (the paper): propose an index uniformly among ALL `domain` indices, empty ones
/// too; accept with probability w / w_max (accept iff uniform_below(w_max) < w; a proposal with
/// w = 0 is rejected without that second draw, which changes nothing in distribution); repeat.
/// Each draw costs on average domain * w_max / sum(w) proposals (acceptance sum / (domain w_max)),
/// and kRejection is refused (std::invalid_argument) when that exceeds kMaxExpectedProposals.
/// kAlias: an AliasTable over the non-empty entries only, O(1) whatever the domain.
class DiscreteDraw {
 public:
  /// kRejection refuses a histogram whose expected proposals per draw (1 / acceptance) exceed
  /// this (about 3 ms per draw): the paper's histograms need 10-80, a 6-D joint histogram of 10
  /// bins per coordinate about 5 * 10^4, while 1000 joint bins per coordinate in 3-D need ~10^6
  /// and would hang a run for many minutes.
  static constexpr long long kMaxExpectedProposals = 100'000;

  struct Entry {
    std::uint64_t index = 0;
    std::uint64_t weight = 0;
  };

  DiscreteDraw() = default;
  /// weights[i] for index i; domain = weights.size(). Throws std::invalid_argument when the
  /// weights are empty or all zero.
  static DiscreteDraw from_dense(std::span<const std::uint64_t> weights, DrawMethod method);
  /// Entries with strictly increasing index < domain; zero weights are dropped. Throws
  /// std::invalid_argument when the entries are unsorted, out of range or all zero.
  static DiscreteDraw from_sparse(std::uint64_t domain, std::span<const Entry> entries,
                                  DrawMethod method);

  /// One index; adds the proposals it took to proposals() (1 for kAlias).
  std::uint64_t draw(Rng& rng) {
    ++draws_;
    if (method_ == DrawMethod::kAlias) {
      ++proposals_;
      return index_[alias_.draw(rng)];
    }
    for (;;) {
      ++proposals_;
      const std::uint64_t i = uniform_below(rng, domain_);
      const std::uint64_t w = weight_of(i);
      if (w != 0 && uniform_below(rng, max_weight_) < w) return i;
    }
  }

  /// The weight of index i < domain (0 for an empty index), by direct lookup or binary search.
  std::uint64_t weight_of(std::uint64_t i) const {
    if (dense_) return dense_weight_[i];
    const auto it = std::lower_bound(index_.begin(), index_.end(), i);
    return it != index_.end() && *it == i ? weight_[static_cast<std::size_t>(it - index_.begin())]
                                          : 0;
  }

  DrawMethod method() const { return method_; }
  std::uint64_t domain() const { return domain_; }
  std::uint64_t total_weight() const { return total_; }
  std::uint64_t max_weight() const { return max_weight_; }
  std::size_t nonempty() const { return index_.size(); }
  /// The rejection method's acceptance probability per proposal: sum / (domain * w_max).
  double acceptance_probability() const;

  std::uint64_t draws() const { return draws_; }
  std::uint64_t proposals() const { return proposals_; }
  void reset_counters() { draws_ = proposals_ = 0; }

 private:
  DrawMethod method_ = DrawMethod::kAlias;
  std::uint64_t domain_ = 0;
  std::uint64_t total_ = 0;
  std::uint64_t max_weight_ = 0;
  bool dense_ = false;
  std::vector<std::uint64_t> dense_weight_;  // dense layout: weight per index
  std::vector<std::uint64_t> index_;         // non-empty indices, increasing
  std::vector<std::uint64_t> weight_;        // their weights
  AliasTable alias_;                         // over weight_ (kAlias only)
  std::uint64_t draws_ = 0;
  std::uint64_t proposals_ = 0;

  void finish(DrawMethod method);
};

}  // namespace rrtbench
