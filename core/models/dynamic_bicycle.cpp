#include "core/models/dynamic_bicycle.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "core/models/estimated_sincos.h"
#include "core/models/integrator.h"

namespace rrtbench {
namespace {
// propagate_all integrates up to this many inputs side by side, its scratch on the stack
// (23 arrays of kBlock doubles, 11.5 kB): the model is shared, const, between threads.
constexpr int kBlock = 64;

bool positive_finite(double v) { return v > 0.0 && std::isfinite(v); }
}  // namespace

DynamicBicycle::DynamicBicycle(DynamicBicycleParams params, std::vector<Input> inputs,
                               StepParams step)
    : params_(params), inputs_(std::move(inputs)), step_(step) {
  if (!positive_finite(params_.mass_kg) || !positive_finite(params_.inertia_kgm2) ||
      !positive_finite(params_.cg_to_rear_m) || !positive_finite(params_.cg_to_front_m) ||
      !positive_finite(params_.min_speed_mps) || !positive_finite(params_.max_slip_rad))
    throw std::invalid_argument("dynamic bicycle parameters must be positive and finite");
  if (!(step_.step_s > 0.0) || step_.substeps < 1)
    throw std::invalid_argument("step must be positive with at least one substep");
  if (step_.integrator != Integrator::kRk4)
    throw std::invalid_argument("the dynamic bicycle has no closed form: use rk4");
  terms_.reserve(inputs_.size());
  for (const Input& u : inputs_)
    terms_.push_back({u[0], u[1], std::cos(u[2]), std::sin(u[2]), u[2], -u[3]});
  for (const InputTerms& t : terms_) {
    lanes_.gamma.push_back(t.gamma);
    lanes_.c_y.push_back(t.c_y);
    lanes_.cos_g.push_back(t.cos_g);
    lanes_.sin_g.push_back(t.sin_g);
    lanes_.rear_x.push_back(t.rear_x);
    lanes_.front_x_cos_g.push_back(t.front_x * t.cos_g);
    lanes_.front_x_sin_g.push_back(t.front_x * t.sin_g);
  }
  lanes_.max_slip = params_.max_slip_rad;
}

std::pair<double, double> DynamicBicycle::slip_angles(const State& x, int input) const {
  const double vx = x[3], vy = x[4], r = x[5];
  const double vx_guarded =
      (vx < 0.0 ? -1.0 : 1.0) * std::max(std::fabs(vx), params_.min_speed_mps);
  const double alpha_f = (vy + r * params_.cg_to_front_m) / vx_guarded - terms_[input].gamma;
  const double alpha_r = (vy - params_.cg_to_rear_m * r) / vx_guarded;
  const double bound = params_.max_slip_rad;
  return {std::clamp(alpha_f, -bound, bound), std::clamp(alpha_r, -bound, bound)};
}

State DynamicBicycle::derivative(const State& x, int input) const {
  const InputTerms& u = terms_[input];
  const auto [alpha_f, alpha_r] = slip_angles(x, input);
  const double f_fy = u.c_y * alpha_f, f_ry = u.c_y * alpha_r;
  const double vx = x[3], vy = x[4], r = x[5];
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  const double front_lateral = f_fy * u.cos_g + u.front_x * u.sin_g;  // front force along body y
  State d{};
  d[0] = vx * c - vy * s;
  d[1] = vx * s + vy * c;
  d[2] = r;
  d[3] = (u.rear_x - f_fy * u.sin_g + u.front_x * u.cos_g) / params_.mass_kg + vy * r;
  d[4] = (f_ry + front_lateral) / params_.mass_kg - vx * r;
  d[5] = (params_.cg_to_front_m * front_lateral - params_.cg_to_rear_m * f_ry) /
         params_.inertia_kgm2;
  return d;
}

State DynamicBicycle::integrate(const State& x, int input, double duration_s,
                                int substeps) const {
  State end = rk4([&](const State& s) { return derivative(s, input); }, x, duration_s,
                  substeps, 6);
  end[2] = wrap_angle(end[2]);
  return end;
}

State DynamicBicycle::propagate(const State& x, int input) const {
  return integrate(x, input, step_.step_s, step_.substeps);
}

// propagate_all does propagate()'s work for every input and gives its bits: the same
// operations on the same operands in the same order (C++ does not reassociate, and
// -ffp-contract=off forbids contracting into FMA), the same std::cos/std::sin calls on the same
// arguments. What changes:
//  - in the first RK4 step every input starts at x, so k1's heading x[2], guarded Vx and slip
//    quotients are shared, and so is k2's heading x[2] + h/2 * r (k1's theta' is r for every
//    input): of the four stages' cos/sin, k1's and k2's are done once instead of per input,
//    which halves the libm calls (two per input are left);
//  - the inputs' stage values are structure of arrays, so each stage is one loop over the
//    inputs (derivative and RK4 bookkeeping fused) that vectorises, the divisions and slip
//    clamps included, two inputs per SSE2 instruction.
void DynamicBicycle::propagate_all(const State& x, std::span<State> out) const {
  const int n = input_count();
  for (int first = 0; first < n; first += kBlock)
    propagate_block<false>(x, first, std::min(kBlock, n - first), out.data() + first, nullptr, nullptr);
}

// The estimate is propagate_all's work with estimated_sincos for the headings that differ
// between inputs (k3's and k4's, two libm sincos an input), which only x and y use: the other
// coordinates are exact. Each input keeps the first step's values its exact x and y are formed
// from, so exact_position is two sincos and a few operations: value v of input i is
// estimates[estimate_column(v) + i]. One RK4 step only: with more, later steps start from
// estimated x and y.
bool DynamicBicycle::estimate_all(const State& x, std::span<State> out, std::span<double> position_error,
                                  std::span<double> estimates) const {
  if (step_.substeps != 1) return false;
  const int n = input_count();
  for (int first = 0; first < n; first += kBlock)
    propagate_block<true>(x, first, std::min(kBlock, n - first), out.data() + first, position_error.data() + first,
                          estimates.data() + first);
  return true;
}

// The last RK4 stages of propagate_block's first step for x and y, the same operations on the
// same operands.
void DynamicBicycle::exact_position(const State& x, std::span<const double> estimates, int input, State& end) const {
  auto value = [&](EstimateValue v) { return estimates[estimate_column(v) + static_cast<std::size_t>(input)]; };
  const double sixth = step_.step_s / step_.substeps / 6.0;
  const double vx3 = value(kVx3), vy3 = value(kVy3), vx4 = value(kVx4), vy4 = value(kVy4);
  const double cos3 = std::cos(value(kHeading3)), sin3 = std::sin(value(kHeading3));
  const double cos4 = std::cos(value(kHeading4)), sin4 = std::sin(value(kHeading4));
  const double k3x = vx3 * cos3 - vy3 * sin3, k3y = vx3 * sin3 + vy3 * cos3;
  const double k4x = vx4 * cos4 - vy4 * sin4, k4y = vx4 * sin4 + vy4 * cos4;
  end[0] = x[0] + sixth * ((value(kSumX) + 2.0 * k3x) + k4x);
  end[1] = x[1] + sixth * ((value(kSumY) + 2.0 * k3y) + k4y);
}

template <bool Estimate>
void DynamicBicycle::propagate_block(const State& x, int first, int m, State* out, double* position_error,
                                     double* estimates) const {
  const double* const gamma = lanes_.gamma.data() + first;
  const double* const c_y = lanes_.c_y.data() + first;
  const double* const cos_g = lanes_.cos_g.data() + first;
  const double* const sin_g = lanes_.sin_g.data() + first;
  const double* const rear_x = lanes_.rear_x.data() + first;
  const double* const front_x_cos_g = lanes_.front_x_cos_g.data() + first;
  const double* const front_x_sin_g = lanes_.front_x_sin_g.data() + first;
  const double mass = params_.mass_kg, inertia = params_.inertia_kgm2;
  const double a = params_.cg_to_rear_m, b = params_.cg_to_front_m;
  const double min_speed = params_.min_speed_mps;
  const double max_slip = lanes_.max_slip;
  // std::clamp(v, -max_slip_rad, max_slip_rad)'s value (NaN and -0.0 pass through), formed as
  // libstdc++ forms it, min(max(v, lo), hi).
  auto clamp_slip = [=](double v) { return std::min(std::max(v, -max_slip), max_slip); };
  // rk4()'s h and its step factors, formed as there.
  const double h = step_.step_s / step_.substeps, half = 0.5 * h, sixth = h / 6.0;

  // Lane j is input first + j. xs: the lanes' states after the first RK4 step (before it,
  // every lane is at x); st: a stage's Vx, Vy, r (at [3..5]) from k2 on; sum: k1 + 2 k2 +
  // 2 k3 so far; (cs, sn), (next_cs, next_sn): cos and sin of this stage's headings and the
  // next's, per lane; heading: the next stage's headings (zeroed only because GCC 12 cannot
  // see that the lanes read are lanes written).
  double xs[6][kBlock], st[6][kBlock], sum[6][kBlock];
  double cs_a[kBlock], sn_a[kBlock], cs_b[kBlock], sn_b[kBlock], heading[kBlock] = {};
  double *cs = cs_a, *sn = sn_a, *next_cs = cs_b, *next_sn = sn_b;
  struct Shared {  // values every lane shares in the first step's k1 and k2
    double cos_th = 0.0, sin_th = 0.0, quotient_f = 0.0, alpha_r = 0.0;
  };

  // Stage S (1..4) of the first RK4 step (First) or a later one, in lane j: k = derivative()
  // at the stage state, then rk4()'s sum and next stage state. Values every lane shares are
  // read as scalars (x, shared), so GCC keeps them out of the loop.
  auto lane = [&]<int S, bool First>(int j, double factor, const Shared& shared) {
    constexpr bool at_x = First && S == 1;         // the stage state is x
    constexpr bool one_heading = First && S <= 2;  // the stage heading is shared
    auto start = [&](int c) { return First ? x[c] : xs[c][j]; };  // the step's start
    auto state = [&](int c) { return S == 1 ? start(c) : st[c][j]; };
    const double vx = state(3), vy = state(4), r = state(5);
    const double cos_th = one_heading ? shared.cos_th : cs[j];
    const double sin_th = one_heading ? shared.sin_th : sn[j];
    double alpha_f, alpha_r;
    if constexpr (at_x) {
      alpha_f = shared.quotient_f - gamma[j];
      alpha_r = shared.alpha_r;
    } else {
      const double vx_guarded = (vx < 0.0 ? -1.0 : 1.0) * std::max(std::fabs(vx), min_speed);
      alpha_f = (vy + r * b) / vx_guarded - gamma[j];
      alpha_r = clamp_slip((vy - a * r) / vx_guarded);
    }
    alpha_f = clamp_slip(alpha_f);
    const double f_fy = c_y[j] * alpha_f, f_ry = c_y[j] * alpha_r;
    const double front_lateral = f_fy * cos_g[j] + front_x_sin_g[j];
    const double k[6] = {vx * cos_th - vy * sin_th,
                         vx * sin_th + vy * cos_th,
                         r,
                         (rear_x[j] - f_fy * sin_g[j] + front_x_cos_g[j]) / mass + vy * r,
                         (f_ry + front_lateral) / mass - vx * r,
                         (b * front_lateral - a * f_ry) / inertia};
    for (int c = 0; c < 6; ++c) {
      if constexpr (S == 1) sum[c][j] = k[c];
      if constexpr (S == 2 || S == 3) sum[c][j] = sum[c][j] + 2.0 * k[c];
      if constexpr (S == 4) xs[c][j] = start(c) + sixth * (sum[c][j] + k[c]);
    }
    if constexpr (S < 4)
      for (int c = 3; c < 6; ++c) st[c][j] = start(c) + factor * k[c];
  };
  // One stage over all lanes. next_per_lane: the next stage's headings, start theta + factor
  // * this stage's r, differ between lanes: their cos/sin first, before st[5] moves on.
  auto stage = [&]<int S, bool First>(double factor, const Shared& shared, bool next_per_lane) {
    if (next_per_lane) {
      for (int j = 0; j < m; ++j) heading[j] = (First ? x[2] : xs[2][j]) + factor * (S == 1 ? xs[5][j] : st[5][j]);
      if constexpr (Estimate)
        estimated_sincos_all(heading, m, next_sn, next_cs);
      else
        for (int j = 0; j < m; ++j) next_cs[j] = std::cos(heading[j]), next_sn[j] = std::sin(heading[j]);
    }
    for (int j = 0; j < m; ++j) lane.template operator()<S, First>(j, factor, shared);
    std::swap(cs, next_cs);
    std::swap(sn, next_sn);
  };

  {
    // The first step: every lane starts at x, so k1's heading, guarded Vx and slip
    // quotients are shared, and so is k2's heading x[2] + h/2 * r.
    Shared k1, k2;
    const double vx = x[3], vy = x[4], r = x[5];
    const double vx_guarded = (vx < 0.0 ? -1.0 : 1.0) * std::max(std::fabs(vx), min_speed);
    k1.quotient_f = (vy + r * b) / vx_guarded;
    k1.alpha_r = clamp_slip((vy - a * r) / vx_guarded);
    k1.cos_th = std::cos(x[2]);
    k1.sin_th = std::sin(x[2]);
    const double theta2 = x[2] + half * r;
    k2.cos_th = std::cos(theta2);
    k2.sin_th = std::sin(theta2);
    stage.template operator()<1, true>(half, k1, false);
    stage.template operator()<2, true>(half, k2, true);
    // estimate_all's values for exact_position (the argument points at this block's first).
    auto kept = [&](EstimateValue v) { return estimates + estimate_column(v); };
    auto keep = [&](EstimateValue v, const double* from) {
      if constexpr (Estimate) std::copy(from, from + m, kept(v));
    };
    keep(kSumX, sum[0]);
    keep(kSumY, sum[1]);
    keep(kVx3, st[3]);
    keep(kVy3, st[4]);
    keep(kHeading3, heading);
    stage.template operator()<3, true>(h, Shared{}, true);
    keep(kVx4, st[3]);
    keep(kVy4, st[4]);
    keep(kHeading4, heading);
    stage.template operator()<4, true>(0.0, Shared{}, false);
    if constexpr (Estimate) {
      // x and y differ from exact_position's only through k3's and k4's cos and sin (k1's and
      // k2's are libm's): by at most sixth * (2 |dk3| + |dk4|), |dk| <= (|Vx| + |Vy|) * the
      // sincos error, taken twice over for room; and each of the two evaluations is within 6
      // roundings (gamma_6 < 7e-16) of its real value, relative to the sum of its terms'
      // magnitudes, which M below bounds (|cos|, |sin| <= 1 + 1e-12): 1e-14 M covers both
      // evaluations' roundings, with room.
      const double *const sum_x = kept(kSumX), *const sum_y = kept(kSumY), *const vx3 = kept(kVx3),
                          *const vy3 = kept(kVy3), *const vx4 = kept(kVx4), *const vy4 = kept(kVy4),
                          *const heading3 = kept(kHeading3), *const heading4 = kept(kHeading4);
      for (int j = 0; j < m; ++j) {
        const double speeds =
            2.0 * (std::fabs(vx3[j]) + std::fabs(vy3[j])) + std::fabs(vx4[j]) + std::fabs(vy4[j]);
        const double magnitude =
            std::fabs(x[0]) + std::fabs(x[1]) + sixth * (std::fabs(sum_x[j]) + std::fabs(sum_y[j]) + 2.0 * speeds);
        const bool in_range =
            std::fabs(heading3[j]) <= kEstimatedSinCosRange && std::fabs(heading4[j]) <= kEstimatedSinCosRange;
        position_error[j] = in_range ? sixth * speeds * (2.0 * kEstimatedSinCosError) + 1e-14 * magnitude : INFINITY;
      }
    }
  }
  for (int step = 1; !Estimate && step < step_.substeps; ++step) {
    for (int j = 0; j < m; ++j) cs[j] = std::cos(xs[2][j]), sn[j] = std::sin(xs[2][j]);
    stage.template operator()<1, false>(half, Shared{}, true);
    stage.template operator()<2, false>(half, Shared{}, true);
    stage.template operator()<3, false>(h, Shared{}, true);
    stage.template operator()<4, false>(0.0, Shared{}, false);
  }
  for (int j = 0; j < m; ++j)
    out[j] = {xs[0][j], xs[1][j], wrap_angle(xs[2][j]), xs[3][j], xs[4][j], xs[5][j]};
}

}  // namespace rrtbench
