#include "core/samplers/discrete_draw.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

namespace rrtbench {

const char* draw_method_name(DrawMethod m) {
  return m == DrawMethod::kAlias ? "alias" : "rejection";
}

std::optional<DrawMethod> parse_draw_method(std::string_view name) {
  if (name == "alias") return DrawMethod::kAlias;
  if (name == "rejection") return DrawMethod::kRejection;
  return std::nullopt;
}

AliasTable::AliasTable(std::span<const std::uint64_t> weights) {
  const std::size_t n = weights.size();
  if (n == 0) throw std::invalid_argument("alias table: no weights");
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("alias table: more than 2^32 - 1 weights");
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t total = 0;
  for (std::uint64_t w : weights) {
    if (w > kMax - total) throw std::invalid_argument("alias table: weights overflow");
    total += w;
  }
  if (total == 0) throw std::invalid_argument("alias table: all weights are zero");
  if (total > kMax / n) throw std::invalid_argument("alias table: weights too large");

  // Vose's method in integers: column k has capacity `total`; weight w_k scaled by n fills
  // scaled_k of it. A column below capacity ("small") is topped up from one above ("large").
  // The scaled weights sum to n * total exactly, so no column is left over with a remainder.
  total_ = total;
  threshold_.assign(n, total);
  alias_.resize(n);
  std::vector<std::uint64_t> scaled(n);
  std::vector<std::uint32_t> small, large;
  for (std::size_t k = 0; k < n; ++k) {
    scaled[k] = weights[k] * n;
    alias_[k] = static_cast<std::uint32_t>(k);
    (scaled[k] < total ? small : large).push_back(static_cast<std::uint32_t>(k));
  }
  while (!small.empty() && !large.empty()) {
    const std::uint32_t s = small.back();
    small.pop_back();
    const std::uint32_t l = large.back();
    threshold_[s] = scaled[s];
    alias_[s] = l;
    scaled[l] -= total - scaled[s];
    if (scaled[l] < total) {
      large.pop_back();
      small.push_back(l);
    }
  }
  // Whatever remains is exactly full (threshold = total, already set).
}

DiscreteDraw DiscreteDraw::from_dense(std::span<const std::uint64_t> weights, DrawMethod method) {
  if (weights.empty()) throw std::invalid_argument("discrete draw: no weights");
  DiscreteDraw d;
  d.dense_ = true;
  d.domain_ = weights.size();
  d.dense_weight_.assign(weights.begin(), weights.end());
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] == 0) continue;
    d.index_.push_back(i);
    d.weight_.push_back(weights[i]);
  }
  d.finish(method);
  return d;
}

DiscreteDraw DiscreteDraw::from_sparse(std::uint64_t domain, std::span<const Entry> entries,
                                       DrawMethod method) {
  if (domain == 0) throw std::invalid_argument("discrete draw: empty domain");
  DiscreteDraw d;
  d.dense_ = false;
  d.domain_ = domain;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const Entry& e = entries[k];
    if (e.index >= domain)
      throw std::invalid_argument("discrete draw: entry " + std::to_string(k) + " index " +
                                  std::to_string(e.index) + " is not below the domain " +
                                  std::to_string(domain));
    if (k > 0 && e.index <= entries[k - 1].index)
      throw std::invalid_argument("discrete draw: entries not strictly increasing at entry " +
                                  std::to_string(k));
    if (e.weight == 0) continue;
    d.index_.push_back(e.index);
    d.weight_.push_back(e.weight);
  }
  d.finish(method);
  return d;
}

void DiscreteDraw::finish(DrawMethod method) {
  method_ = method;
  if (index_.empty()) throw std::invalid_argument("discrete draw: all weights are zero");
  total_ = 0;
  max_weight_ = 0;
  for (std::uint64_t w : weight_) {
    if (w > std::numeric_limits<std::uint64_t>::max() - total_)
      throw std::invalid_argument("discrete draw: weights overflow");
    total_ += w;
    max_weight_ = std::max(max_weight_, w);
  }
  if (method_ == DrawMethod::kAlias) alias_ = AliasTable(weight_);
  if (method_ == DrawMethod::kRejection && 1.0 / acceptance_probability() > kMaxExpectedProposals) {
    char expected[32];
    std::snprintf(expected, sizeof expected, "%.3g", 1.0 / acceptance_probability());
    throw std::invalid_argument(std::string("rejection drawing would take ") + expected +
                                " proposals per sample on average (" + std::to_string(index_.size()) +
                                " non-empty of " + std::to_string(domain_) + " cells; the limit is " +
                                std::to_string(kMaxExpectedProposals) +
                                "); draw with alias (the same distribution, O(1)) or use fewer joint bins");
  }
}

double DiscreteDraw::acceptance_probability() const {
  if (domain_ == 0) return 0.0;
  return static_cast<double>(total_) /
         (static_cast<double>(domain_) * static_cast<double>(max_weight_));
}

}  // namespace rrtbench
