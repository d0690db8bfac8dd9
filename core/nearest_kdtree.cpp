#include "core/nearest_kdtree.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#if defined(__x86_64__)
#include <immintrin.h>
#endif
#include <numbers>
#include <stdexcept>

namespace rrtbench {

NearestKdTree::NearestKdTree(const Metric& metric, int capacity, LeafScan scan)
    : metric_(metric), bucket_(bucket_for(metric.dim)) {
  if (capacity < 1) throw std::invalid_argument("NearestKdTree: capacity must be >= 1");
  for (int k = 0; k < metric_.position_count; ++k) position_mask_[metric_.position_dims[k]] = 1.0;
  squared_factor_ = metric_.position_factor() * metric_.position_factor();
  for (int i = 0; i < kMaxStateDim; ++i)
    circumference_[i] = i < metric_.dim && metric_.is_angle[i] ? 2.0 * std::numbers::pi : INFINITY;
  for (int i = 0; i < metric_.dim; ++i)
    axis_weight_[i] = metric_.term_weight[i] + position_mask_[i] * metric_.position_factor();
  // A split leaves bucket_ / 2 states in each half, so there are at most
  // capacity / (bucket_ / 2) + 1 leaves and twice as many nodes.
  const int max_leaves = capacity / (bucket_ / 2) + 2;
  nodes_.reserve(static_cast<std::size_t>(2 * max_leaves));
  ids_.resize(static_cast<std::size_t>(max_leaves) * bucket_);
  columns_.assign(static_cast<std::size_t>(max_leaves) * bucket_ * std::max(metric_.dim, 1), 0.0);
  stack_.resize(static_cast<std::size_t>(2 * max_leaves) + 1);
  block_kernel_ = block_kernel_for(metric_, scan);
  static_assert(kMaxStateDim == 6, "one query per dimension");
  constexpr Query queries[] = {&NearestKdTree::nearest_in<1>, &NearestKdTree::nearest_in<2>,
                               &NearestKdTree::nearest_in<3>, &NearestKdTree::nearest_in<4>,
                               &NearestKdTree::nearest_in<5>, &NearestKdTree::nearest_in<6>};
  query_ = queries[std::clamp(metric_.dim, 1, kMaxStateDim) - 1];
  clear();
}

void NearestKdTree::clear() {
  nodes_.clear();
  nodes_.push_back(Node{});
  blocks_ = 1;
  size_ = 0;
  stored_angles_within_pi_ = true;
}

bool NearestKdTree::angles_within_pi(const State& s) const {
  for (int i = 0; i < metric_.dim; ++i)
    if (metric_.is_angle[i] && !(std::fabs(s[i]) <= std::numbers::pi)) return false;
  return true;
}

State NearestKdTree::stored(int block, int slot) const {
  const double* rows = &columns_[static_cast<std::size_t>(block) * metric_.dim * bucket_];
  State s{};
  for (int i = 0; i < metric_.dim; ++i) s[i] = rows[i * bucket_ + slot];
  return s;
}

void NearestKdTree::write_columns(int block, int slot, const State& s) {
  double* rows = &columns_[static_cast<std::size_t>(block) * metric_.dim * bucket_];
  for (int i = 0; i < metric_.dim; ++i) rows[i * bucket_ + slot] = s[i];
}

namespace {
constexpr int kMaxBucket = NearestKdTree::kMaxBucket;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The weighted absolute term of coordinate i (angle_distance without its fmod: |d| <= 2 pi).
inline double term(bool is_angle, double w, double c, double q) {
  const double d = std::fabs(c - q);
  if (!is_angle) return w * d;
  const double other = kTwoPi - d;
  return w * (other < d ? other : d);
}

// acc[j] += each weighted absolute term between slot j and q, in coordinate order (rows of
// `bucket` slots).
inline void add_terms(const Metric& metric, const double* rows, int bucket, const State& q, double* acc) {
  for (int i = 0; i < metric.dim; ++i) {
    const double w = metric.term_weight[i];
    if (w == 0.0) continue;
    const double* c = rows + i * bucket;
    const double qi = q[i];
    const bool angle = metric.is_angle[i];
    for (int j = 0; j < bucket; ++j) acc[j] += term(angle, w, c[j], qi);
  }
}

// The least of values[0, count) and the first slot holding it, or {inf, -1}: the least over
// interleaved lanes (one running min is a chain of dependent compares; min is exact, so the
// order does not matter), then its first slot. Inlined into each compiled scan, for its target.
[[gnu::always_inline]] inline NearestKdTree::BlockBest first_least_of(const double* values, int count) {
  constexpr int kLanes = 8;
  double lane[kLanes];
  for (int l = 0; l < kLanes; ++l) lane[l] = INFINITY;
  for (int j = 0; j < count; j += kLanes)
    for (int l = 0; l < kLanes; ++l) {
      const double v = j + l < count ? values[j + l] : INFINITY;
      lane[l] = v < lane[l] ? v : lane[l];
    }
  NearestKdTree::BlockBest out;
  for (int l = 0; l < kLanes; ++l) out.distance = lane[l] < out.distance ? lane[l] : out.distance;
  if (out.distance < INFINITY)
    for (out.slot = 0; values[out.slot] != out.distance;) ++out.slot;
  return out;
}

// Once a best is known: which of the first `count` slots may be at most `best` away (may_hold's
// sqrt-free test on each slot's squared Euclidean block and weighted terms), then the exact value
// of those only; the first (in slot order) at the least value, or {inf, -1}.
template <class ExactValue>
[[gnu::always_inline]] inline NearestKdTree::BlockBest nearest_kept(const double* sq, const double* linear,
                                                                    int count, double best, double squared_factor,
                                                                    ExactValue exact_value) {
  const double limit = best * NearestKdTree::kBoundMargin;
  std::uint8_t keep[kMaxBucket];
  const int groups_of_eight = (count + 7) / 8 * 8;  // the reads below take eight at a time
  for (int j = 0; j < groups_of_eight; ++j) {
    const double rest = limit - linear[j];
    keep[j] = (j < count) & (linear[j] <= limit) &
              (squared_factor * sq[j] <= rest * rest * NearestKdTree::kBoundMargin);
  }
  static_assert(std::endian::native == std::endian::little, "keep[j] is the low byte of `eight`");
  NearestKdTree::BlockBest out;
  for (int j = 0; j < count; j += 8) {
    std::uint64_t eight;  // most slots are not kept: skip them eight at a time
    std::memcpy(&eight, keep + j, sizeof eight);
    for (int k = j; eight != 0; ++k, eight >>= 8) {
      if (!(eight & 0xff)) continue;
      const double rho = exact_value(k);
      if (rho < out.distance) {
        out.distance = rho;
        out.slot = k;
      }
    }
  }
  return out;
}

// The nearest of a block's first `count` slots to q that may be at most `best` away: the first
// (in slot order) at the least metric value, or {inf, -1}.
//
// Every distance is computed with the operations of Metric::between in its order, so it is the
// same double: factor * sqrt(squared Euclidean block), then each weighted term added in
// coordinate order. While no best is known, that is done for all slots at once. Otherwise the
// squares and the terms (summed apart) are computed for all slots at once, and the square root
// and the exact value only for the slots that may beat `best` (the sqrt-free test of may_hold).
//
// Compiled for AVX-512, AVX2 and the baseline, chosen at load time: the same IEEE operations in
// the same order in every version (no FMA: -ffp-contract=off), so the same doubles everywhere.
__attribute__((target_clones("avx512f", "avx2", "default"))) NearestKdTree::BlockBest block_nearest(
    const Metric& metric, const double* rows, const State& q, int count, double best, double factor,
    double squared_factor) {
  const int bucket = NearestKdTree::bucket_for(metric.dim);
  // 0 + d * d is d * d exactly, so the first coordinate may initialise the sum.
  double sq[kMaxBucket];
  for (int k = 0; k < metric.position_count; ++k) {
    const int i = metric.position_dims[k];
    const double* c = rows + i * bucket;
    const double qi = q[i];
    if (k == 0) {
      for (int j = 0; j < bucket; ++j) sq[j] = (c[j] - qi) * (c[j] - qi);
    } else {
      for (int j = 0; j < bucket; ++j) sq[j] += (c[j] - qi) * (c[j] - qi);
    }
  }
  if (metric.position_count == 0)
    for (int j = 0; j < bucket; ++j) sq[j] = 0.0;
  if (best == INFINITY) {
    double rho[kMaxBucket];
    for (int j = 0; j < bucket; ++j) rho[j] = factor * std::sqrt(sq[j]);
    add_terms(metric, rows, bucket, q, rho);
    return first_least_of(rho, count);
  }
  double linear[kMaxBucket];
  for (int j = 0; j < bucket; ++j) linear[j] = 0.0;
  add_terms(metric, rows, bucket, q, linear);
  return nearest_kept(sq, linear, count, best, squared_factor, [&](int k) {
    double rho = factor * std::sqrt(sq[k]);
    for (int i = 0; i < metric.dim; ++i) {
      const double w = metric.term_weight[i];
      if (w != 0.0) rho += term(metric.is_angle[i], w, rows[i * bucket + k], q[i]);
    }
    return rho;
  });
}

// acc[j] += the weighted terms of coordinates P to P + T - 1 between slot j and q, in that order;
// `initialise`: the first term is acc[j] (0 + t is t).
template <int P, int T>
[[gnu::always_inline]] inline void add_fixed_terms(const Metric& metric, const double* rows, const State& q,
                                                   double* acc, bool initialise) {
  constexpr int kB = NearestKdTree::bucket_for(P + T);
  for (int t = 0; t < T; ++t) {
    const int i = P + t;
    const double w = metric.term_weight[i];
    const double* c = rows + i * kB;
    const double qi = q[i];
    const bool angle = metric.is_angle[i];
    if (t == 0 && initialise) {
      for (int j = 0; j < kB; ++j) acc[j] = term(angle, w, c[j], qi);
    } else {
      for (int j = 0; j < kB; ++j) acc[j] += term(angle, w, c[j], qi);
    }
  }
}

// block_nearest for a metric whose first P coordinates are its Euclidean block and whose next
// T each have a weighted term (and no others do): the layouts of the builtin metrics, where the
// loops' bounds are known at compile time. The same operations in the same order as
// block_nearest, so the same doubles. With no Euclidean block the weighted sum is the metric
// itself (factor * sqrt(0) + t is t), so no slot needs a second look.
template <int P, int T>
[[gnu::always_inline]] inline NearestKdTree::BlockBest fixed_block_nearest(const Metric& metric, const double* rows,
                                                                          const State& q, int count, double best,
                                                                          double factor, double squared_factor) {
  constexpr int kB = NearestKdTree::bucket_for(P + T);
  double linear[kB];
  if constexpr (P == 0) {
    add_fixed_terms<P, T>(metric, rows, q, linear, true);
    return first_least_of(linear, count);
  } else {
    double sq[kB];
    for (int j = 0; j < kB; ++j) sq[j] = (rows[j] - q[0]) * (rows[j] - q[0]);
    for (int i = 1; i < P; ++i)
      for (int j = 0; j < kB; ++j) sq[j] += (rows[i * kB + j] - q[i]) * (rows[i * kB + j] - q[i]);
    if (best == INFINITY) {
      for (int j = 0; j < kB; ++j) linear[j] = factor * std::sqrt(sq[j]);
      add_fixed_terms<P, T>(metric, rows, q, linear, false);
      return first_least_of(linear, count);
    }
    add_fixed_terms<P, T>(metric, rows, q, linear, true);
    return nearest_kept(sq, linear, count, best, squared_factor, [&](int k) {
      double rho = factor * std::sqrt(sq[k]);
      for (int t = 0; t < T; ++t)
        rho += term(metric.is_angle[P + t], metric.term_weight[P + t], rows[(P + t) * kB + k], q[P + t]);
      return rho;
    });
  }
}

// One non-template function per layout: clang (the fuzz build) has no target_clones on templates.
#define RRTBENCH_FIXED_BLOCK(P, T)                                                                              \
  __attribute__((target_clones("avx512f", "avx2", "default"))) NearestKdTree::BlockBest block_nearest_##P##_##T( \
      const Metric& metric, const double* rows, const State& q, int count, double best, double factor,         \
      double squared_factor) {                                                                                  \
    return fixed_block_nearest<P, T>(metric, rows, q, count, best, factor, squared_factor);                     \
  }
RRTBENCH_FIXED_BLOCK(2, 1)  // the kinematic metric on (x, y, theta)
RRTBENCH_FIXED_BLOCK(0, 6)  // the dynamic bicycle's weighted sum on six coordinates
#undef RRTBENCH_FIXED_BLOCK

#if defined(__x86_64__)
// The AVX-512 scans below. Their values are the compiled scans' operations (IEEE, no FMA), so
// the same doubles; the kinematic scan's estimates only choose which slots get one. The maskz
// forms (all lanes) of sqrt and min are the plain instructions, which GCC 12 warns about
// (-Wmaybe-uninitialized on their unused pass-through operand).

constexpr int kBucket21 = NearestKdTree::bucket_for(3), kBucket06 = NearestKdTree::bucket_for(6);

// The least of eight lanes (a NaN never lowers it).
[[gnu::always_inline]] inline __attribute__((target("avx512f"))) double least_lane(__m512d v) {
  alignas(64) double lanes[8];
  _mm512_store_pd(lanes, v);
  double m = INFINITY;
  for (const double x : lanes) m = x < m ? x : m;
  return m;
}

// The least of the groups' values (a NaN in rho never lowers it), and the first slot holding
// it, or {inf, -1}.
__attribute__((target("avx512f"))) NearestKdTree::BlockBest first_least(const __m512d* rho, __m512d least) {
  const double m = least_lane(least);
  if (!(m < INFINITY)) return {};
  for (int g = 0;; ++g) {
    const __mmask8 at = _mm512_cmp_pd_mask(rho[g], _mm512_set1_pd(m), _CMP_EQ_OQ);
    if (at != 0) return {m, 8 * g + __builtin_ctz(at)};
  }
}

// The slots j < count among the eight from j0.
inline __mmask8 slots_from(int j0, int count) {
  return count - j0 >= 8 ? 0xff : static_cast<__mmask8>((1u << (count - j0)) - 1);
}

// The kinematic layout's two parts for the eight slots from j: the squared (x, y) distance, and
// the heading term (term(): w * (other < d ? other : d); min_pd(d, other) is that for every
// pair, other when either is NaN).
struct KinematicParts {
  __m512d squared, linear;
};
[[gnu::always_inline]] inline __attribute__((target("avx512f"))) KinematicParts kinematic_parts(const double* rows, int j,
                                                                                              const State& q,
                                                                                              double w) {
  const __m512d dx = _mm512_sub_pd(_mm512_loadu_pd(rows + j), _mm512_set1_pd(q[0]));
  const __m512d dy = _mm512_sub_pd(_mm512_loadu_pd(rows + kBucket21 + j), _mm512_set1_pd(q[1]));
  const __m512d d = _mm512_abs_pd(_mm512_sub_pd(_mm512_loadu_pd(rows + 2 * kBucket21 + j), _mm512_set1_pd(q[2])));
  return {_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
          _mm512_mul_pd(_mm512_set1_pd(w), _mm512_maskz_min_pd(0xff, d, _mm512_sub_pd(_mm512_set1_pd(kTwoPi), d)))};
}

// Slot k's exact value, as fixed_block_nearest<2, 1> computes it.
inline double kinematic_value(const double* rows, int k, const State& q, double factor, double w) {
  const double ex = rows[k] - q[0], ey = rows[kBucket21 + k] - q[1];
  return factor * std::sqrt(ex * ex + ey * ey) + term(true, w, rows[2 * kBucket21 + k], q[2]);
}

// Folds into `out` the first slot at the least exact value among slots base + i, i a set bit.
[[gnu::always_inline]] inline void keep_least_of(NearestKdTree::BlockBest& out, unsigned bits, int base,
                                                 const double* rows, const State& q, double factor, double w) {
  for (; bits != 0; bits &= bits - 1) {
    const int k = base + __builtin_ctz(bits);
    const double rho = kinematic_value(rows, k, q, factor, w);
    if (rho < out.distance) {
      out.distance = rho;
      out.slot = k;
    }
  }
}

// block_nearest_2_1 with AVX-512 written out. Once a best is known, the slots that may beat it
// come as a bit mask straight from the compares (the compiled loops pack them into bytes, half
// the scan's cost). The tests are fixed_block_nearest's and every exact value is computed as
// there, so the same slot and the same double.
__attribute__((target("avx512f"))) NearestKdTree::BlockBest block_nearest_2_1_avx512(
    const Metric& metric, const double* rows, const State& q, int count, double best, double factor,
    double squared_factor) {
  const double w = metric.term_weight[2];
  const int groups = (count + 7) / 8;
  const __m512d inf = _mm512_set1_pd(INFINITY);
  NearestKdTree::BlockBest out;
  if (best == INFINITY && count > 0 && factor >= 0.0 && w >= 0.0) {
    // With no best yet, an estimate of every slot's value first, without a square root (about a
    // sixth of its cost): a = factor * sq * rsqrt14(sq) + linear, within 2^-13 of the value v
    // (relative, both terms being >= 0 and normal; rsqrt14 errs by under 2^-14, the rest is a
    // few roundings). The least estimate m is then at least v* (1 - 2^-13), where v* is the
    // least value, so every slot at v* has a <= v* (1 + 2^-13) <= m (1 + 2^-10): only those
    // slots get their exact value, and the first at the least of those is the scan's answer.
    // Left to the exact scan below: a square under 2^-960 (or NaN), and a least estimate under
    // 2^-1000 (where a subnormal product's absolute error could outweigh the relative bound) or
    // not finite.
    const __m512d f = _mm512_set1_pd(factor), tiny = _mm512_set1_pd(0x1p-960);
    __m512d estimate[kBucket21 / 8];
    __m512d least = inf;
    bool estimable = true;
    for (int g = 0; g < groups; ++g) {
      const __mmask8 slots = slots_from(8 * g, count);
      const KinematicParts p = kinematic_parts(rows, 8 * g, q, w);
      const __mmask8 normal = _mm512_mask_cmp_pd_mask(slots, p.squared, tiny, _CMP_GE_OQ);
      estimable = estimable && normal == slots;
      const __m512d root = _mm512_maskz_mul_pd(normal, p.squared, _mm512_maskz_rsqrt14_pd(0xff, p.squared));
      estimate[g] = _mm512_mask_mov_pd(inf, slots, _mm512_add_pd(_mm512_mul_pd(f, root), p.linear));
      least = _mm512_maskz_min_pd(0xff, estimate[g], least);
    }
    const double m = least_lane(least);
    if (estimable && m >= 0x1p-1000 && m < INFINITY) {
      const __m512d threshold = _mm512_set1_pd(m * (1.0 + 0x1p-10));  // may round to inf: then all slots
      for (int g = 0; g < groups; ++g) {
        const unsigned near = _mm512_mask_cmp_pd_mask(slots_from(8 * g, count), estimate[g], threshold, _CMP_LE_OQ);
        keep_least_of(out, near, 8 * g, rows, q, factor, w);
      }
      return out;
    }
  }
  if (best == INFINITY) {
    // Every slot's exact value (Metric::between's operations in its order), the least, then
    // the first slot holding it.
    const __m512d f = _mm512_set1_pd(factor);
    __m512d rho[kBucket21 / 8];
    __m512d least = inf;
    for (int g = 0; g < groups; ++g) {
      const KinematicParts p = kinematic_parts(rows, 8 * g, q, w);
      const __m512d value = _mm512_add_pd(_mm512_mul_pd(f, _mm512_maskz_sqrt_pd(0xff, p.squared)), p.linear);
      rho[g] = _mm512_mask_mov_pd(inf, slots_from(8 * g, count), value);
      least = _mm512_maskz_min_pd(0xff, rho[g], least);
    }
    return first_least(rho, least);
  }
  const __m512d limit = _mm512_set1_pd(best * NearestKdTree::kBoundMargin);
  const __m512d sf = _mm512_set1_pd(squared_factor), margin = _mm512_set1_pd(NearestKdTree::kBoundMargin);
  for (int g = 0; g < groups; ++g) {
    const KinematicParts p = kinematic_parts(rows, 8 * g, q, w);
    // may_hold's test on each slot (a NaN fails it, as in the compiled scan).
    const __m512d rest = _mm512_sub_pd(limit, p.linear);
    __mmask8 keep = _mm512_mask_cmp_pd_mask(slots_from(8 * g, count), p.linear, limit, _CMP_LE_OQ);
    keep = _mm512_mask_cmp_pd_mask(keep, _mm512_mul_pd(sf, p.squared),
                                   _mm512_mul_pd(_mm512_mul_pd(rest, rest), margin), _CMP_LE_OQ);
    keep_least_of(out, keep, 8 * g, rows, q, factor, w);
  }
  return out;
}

// block_nearest_0_6 with AVX-512 written out: every slot's weighted sum (Metric::between's
// terms in its order: with no Euclidean block it starts from factor * sqrt(0) = 0, and 0 + t
// is t), the least, then the first slot holding it.
__attribute__((target("avx512f"))) NearestKdTree::BlockBest block_nearest_0_6_avx512(
    const Metric& metric, const double* rows, const State& q, int count, double, double, double) {
  const __m512d two_pi = _mm512_set1_pd(kTwoPi), inf = _mm512_set1_pd(INFINITY);
  __m512d rho[kBucket06 / 8];
  __m512d least = inf;
  const int groups = (count + 7) / 8;
  for (int g = 0; g < groups; ++g) {
    const int j = 8 * g;
    __m512d sum = _mm512_setzero_pd();
    for (int i = 0; i < 6; ++i) {
      const __m512d d = _mm512_abs_pd(_mm512_sub_pd(_mm512_loadu_pd(rows + i * kBucket06 + j), _mm512_set1_pd(q[i])));
      const __m512d e = metric.is_angle[i] ? _mm512_maskz_min_pd(0xff, d, _mm512_sub_pd(two_pi, d)) : d;
      const __m512d t = _mm512_mul_pd(_mm512_set1_pd(metric.term_weight[i]), e);
      sum = i == 0 ? t : _mm512_add_pd(sum, t);
    }
    rho[g] = _mm512_mask_mov_pd(inf, slots_from(j, count), sum);
    least = _mm512_maskz_min_pd(0xff, rho[g], least);
  }
  return first_least(rho, least);
}
#endif

// The P in "the first P coordinates are the Euclidean block and every later one has a weighted
// term", or -1 when the metric is not laid out so. The layout kernels also take the Euclidean
// factor for finite (with no block, factor * sqrt(0) is then 0); a weight / scale that
// overflows makes every value NaN, which the general scan reproduces.
int fixed_layout(const Metric& m) {
  if (!std::isfinite(m.position_factor())) return -1;
  for (int k = 0; k < m.position_count; ++k)
    if (m.position_dims[k] != k || m.term_weight[k] != 0.0) return -1;
  for (int i = m.position_count; i < m.dim; ++i)
    if (m.term_weight[i] == 0.0) return -1;
  return m.position_count;
}
}  // namespace

NearestKdTree::BlockKernel NearestKdTree::block_kernel_for(const Metric& m, LeafScan scan) {
  const int p = fixed_layout(m);
#if defined(__x86_64__)
  const bool avx512 = scan == LeafScan::kFastest && __builtin_cpu_supports("avx512f");
#else
  const bool avx512 = false;
  (void)scan;
#endif
  // The hand-written kinematic scan takes coordinate 2 for an angle, as the kinematic metric has it.
  if (p == 2 && m.dim == 3) return avx512 && m.is_angle[2] ? block_nearest_2_1_avx512 : block_nearest_2_1;
  if (p == 0 && m.dim == 6) return avx512 ? block_nearest_0_6_avx512 : block_nearest_0_6;
  return block_nearest;
}

NearestKdTree::BlockBest NearestKdTree::leaf_nearest(const Node& leaf, const State& q, double best,
                                                     bool columns) const {
  if (columns) {
    return block_kernel_(metric_, &columns_[static_cast<std::size_t>(leaf.block) * metric_.dim * bucket_], q,
                         leaf.count, best, metric_.position_factor(), squared_factor_);
  }
  BlockBest out;
  for (int k = 0; k < leaf.count; ++k) {
    const double d = metric_(stored(leaf.block, k), q);
    if (d < out.distance) {
      out.distance = d;
      out.slot = k;
    }
  }
  return out;
}

void NearestKdTree::grow_box(Node& node, const State& s) const {
  for (int i = 0; i < metric_.dim; ++i) {
    node.lo[i] = std::min(node.lo[i], s[i]);
    node.hi[i] = std::max(node.hi[i], s[i]);
  }
}

State NearestKdTree::box_point(const State& raw) const {
  State s{};  // the coordinates the metric ignores stay 0 in every box (box_gap relies on it)
  for (int i = 0; i < metric_.dim; ++i)
    if (axis_weight_[i] > 0.0) s[i] = metric_.is_angle[i] ? wrap_angle(raw[i]) : raw[i];
  return s;
}

void NearestKdTree::insert(const State& raw) {
  const State s = box_point(raw);
  // A vertex with a coordinate the metric weighs that is not finite is at a NaN or infinite
  // distance from every query, so it is never the nearest (the scan's strict '<' never takes
  // it): it keeps its id but is not stored, and no box or split ever sees it.
  for (int i = 0; i < metric_.dim; ++i)
    if (!std::isfinite(s[i])) {
      ++size_;
      return;
    }
  int n = 0;
  if (nodes_[0].left < 0 && nodes_[0].count == 0) {
    nodes_[0].lo = s;
    nodes_[0].hi = s;
  }
  while (true) {
    Node& node = nodes_[n];
    grow_box(node, s);
    if (node.left < 0) break;
    n = s[node.split_dim] < node.split_value ? node.left : node.right;
  }
  if (nodes_[n].count == bucket_) {
    split(n);
    Node& node = nodes_[n];
    n = s[node.split_dim] < node.split_value ? node.left : node.right;
    grow_box(nodes_[n], s);
  }
  Node& leaf = nodes_[n];
  write_columns(leaf.block, leaf.count, raw);
  ids_[static_cast<std::size_t>(leaf.block) * bucket_ + leaf.count++] = size_++;
  if (!angles_within_pi(raw)) stored_angles_within_pi_ = false;
}

// Splits a full leaf in two halves along the coordinate of widest weighted extent. Halving by
// rank (not by value) always makes progress, even when states coincide.
void NearestKdTree::split(int leaf) {
  const int block = nodes_[leaf].block;
  int dim = 0;
  double widest = -1.0;
  for (int i = 0; i < metric_.dim; ++i) {
    const double extent = (nodes_[leaf].hi[i] - nodes_[leaf].lo[i]) * axis_weight_[i];
    if (extent > widest) {
      widest = extent;
      dim = i;
    }
  }
  // Stored states are finite where the metric looks (insert), so the keys are ordered.
  // On the stack: inserting allocates nothing. `order` is zeroed only because GCC cannot see
  // that the first bucket_ entries, all nth_element reads, are written.
  double keys[kMaxBucket], order[kMaxBucket] = {};
  const double* column = &columns_[(static_cast<std::size_t>(block) * metric_.dim + dim) * bucket_];
  for (int k = 0; k < bucket_; ++k) {
    State one{};
    one[dim] = column[k];
    order[k] = keys[k] = box_point(one)[dim];
  }
  const int half = bucket_ / 2;
  std::nth_element(order, order + half, order + bucket_);
  const double split_value = order[half];
  // The left half is the `half` first by (key, insertion order); slots are in insertion order,
  // so each half stays in it: the first slot of a leaf at the least distance is the earliest
  // vertex there (the query's tie rule needs no id comparison within a leaf).
  int ties_left = half;
  for (int k = 0; k < bucket_; ++k) ties_left -= keys[k] < split_value;
  struct Slot {
    State state;  // as inserted
    int id;
  };
  Slot slots[kMaxBucket];
  int to_left = 0, to_right = half;
  for (int k = 0; k < bucket_; ++k) {
    const bool left_half = keys[k] < split_value || (keys[k] == split_value && ties_left-- > 0);
    slots[left_half ? to_left++ : to_right++] = {stored(block, k), ids_[static_cast<std::size_t>(block) * bucket_ + k]};
  }
  Node left, right;
  left.block = block;
  right.block = blocks_++;
  left.count = right.count = half;
  for (Node* child : {&left, &right}) {
    const Slot* cs = child == &left ? slots : slots + half;
    for (int k = 0; k < half; ++k) {
      write_columns(child->block, k, cs[k].state);
      ids_[static_cast<std::size_t>(child->block) * bucket_ + k] = cs[k].id;
      const State st = box_point(cs[k].state);
      if (k == 0) {
        child->lo = child->hi = st;
      } else {
        grow_box(*child, st);
      }
    }
  }
  Node& parent = nodes_[leaf];
  parent.split_dim = dim;
  parent.split_value = split_value;
  parent.count = 0;
  parent.left = static_cast<int>(nodes_.size());
  parent.right = parent.left + 1;
  nodes_.push_back(left);  // within the reserved capacity: `parent` stays valid
  nodes_.push_back(right);
}

template <int D>
NearestKdTree::Gap NearestKdTree::box_gap(const Node& node, const State& q) const {
  // Branch-free over the metric's D coordinates, known at compile time, so the compiler
  // unrolls and pairs them.
  Gap g;
  for (int i = 0; i < D; ++i) {
    const double lo = node.lo[i], hi = node.hi[i], qi = q[i];
    double gap = std::max(std::max(lo - qi, qi - hi), 0.0);
    // On the circle (q and the interval in [-pi, pi)), the other way round is
    // 2 pi - (hi - lo) - gap, which is >= 0 when q is inside; elsewhere circumference_ is inf.
    gap = std::min(gap, circumference_[i] - (hi - lo) - gap);
    g.squared += position_mask_[i] * (gap * gap);
    g.linear += metric_.term_weight[i] * gap;
  }
  return g;
}

// The far child's states lie on the other side of the split: the right child's keys are >=
// split_value, the left child's <= it. On the circle the way round is shorter when q is near
// the other end of [-pi, pi).
inline NearestKdTree::Gap NearestKdTree::plane_gap(const Node& node, const State& q, bool far_is_right) const {
  const int d = node.split_dim;
  const double sign = far_is_right ? 1.0 : -1.0;
  double gap = sign * (node.split_value - q[d]);
  if (metric_.is_angle[d]) gap = std::min(gap, std::numbers::pi + sign * q[d]);
  return {position_mask_[d] * (gap * gap), metric_.term_weight[d] * gap};
}

// Whether factor * sqrt(g.squared) + g.linear, the least metric value over the box, may be
// <= best: tested without the square root. The margin is relative (every term is a sum or
// product of non-negative values, each rounded by at most 2^-53), and the one subtraction,
// best - linear, errs by at most 2^-52 * best, far inside the margin.
bool NearestKdTree::may_hold(const Gap& g, double best) const {
  const double limit = best * kBoundMargin, rest = limit - g.linear;
  // Both tests always, no early return: the compiler can then avoid a branch, which a search
  // would mispredict about half the time.
  return (g.linear <= limit) & (squared_factor_ * g.squared <= rest * rest * kBoundMargin);
}

int NearestKdTree::nearest(const State& raw) const { return (this->*query_)(raw); }

template <int D>
int NearestKdTree::nearest_in(const State& raw) const {
  // As the boxes hold it: a NaN where the metric does not look must not reach a box gap.
  const State q = box_point(raw);
  double best = INFINITY;
  int best_id = -1;
  const bool columns = stored_angles_within_pi_ && angles_within_pi(raw);
  Pending* const stack = stack_.data();
  int top = 0;
  int n = 0;
  while (true) {
    // Descend towards q: the child on q's side of the split is entered directly; the other is
    // left on the stack with the gap to its side of the split plane alone, a cheap lower bound
    // of its box's gap, to be searched only if it can still hold the nearest. Which side q is
    // on is a coin toss to the branch predictor, so the descent selects without branching
    // (children are adjacent: right = left + 1) and pushes unconditionally, keeping the entry
    // only if it may hold the nearest.
    bool pruned = false;
    while (nodes_[n].left >= 0) {
      const Node& node = nodes_[n];
      const bool far_is_right = q[node.split_dim] < node.split_value;
      const int near = node.left + !far_is_right;
      const Gap far_gap = plane_gap(node, q, far_is_right);
      stack[top] = {node.left + far_is_right, far_gap};
      top += may_hold(far_gap, best);
      if (best < INFINITY && !may_hold(box_gap<D>(nodes_[near], q), best)) {
        pruned = true;
        break;
      }
      n = near;
    }
    if (!pruned) {
      const Node& leaf = nodes_[n];
      // Slots are in insertion order: the first at the least distance is the leaf's earliest.
      const BlockBest b = leaf_nearest(leaf, raw, best, columns);
      if (b.slot >= 0) {
        const int id = ids_[static_cast<std::size_t>(leaf.block) * bucket_ + b.slot];
        if (b.distance < best || (b.distance == best && id < best_id)) {
          best = b.distance;
          best_id = id;
        }
      }
    }
    // The next subtree that can still hold the nearest (the last pushed, the deepest sibling):
    // first by its plane gap, then by its box's.
    n = -1;
    while (top > 0) {
      const Pending p = stack[--top];
      if (may_hold(p.gap, best) && may_hold(box_gap<D>(nodes_[p.node], q), best)) {
        n = p.node;
        break;
      }
    }
    if (n < 0) break;
  }
  // Only a metric that is not finite against every vertex (a query of NaN or inf) leaves no best.
  if (best_id < 0) throw std::domain_error("nearest vertex: the metric is not finite between the query and any vertex");
  return best_id;
}

}  // namespace rrtbench
