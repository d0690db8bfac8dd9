#pragma once
// The wall-clock budget of one run (OMPL's time limit), beside the iteration budget. The clock
// is read once every kIterationsPerCheck iterations, so the budget costs nothing measurable
// per iteration and a run stops at most that many iterations after its time is up (well under a
// millisecond here). Without a limit the clock is never read and runs stay exactly replayable.
#include <chrono>
#include <cmath>

namespace rrtbench {

class Deadline {
 public:
  static constexpr int kIterationsPerCheck = 64;
  using Clock = std::chrono::steady_clock;

  Deadline() = default;
  /// A budget of limit_s seconds from `start`; an infinite limit is none.
  Deadline(Clock::time_point start, double limit_s) : limited_(std::isfinite(limit_s)), start_(start), limit_s_(limit_s) {}

  /// Whether the time is up, looked at on every kIterationsPerCheck-th iteration only. The
  /// elapsed time is compared in seconds as a double: any finite limit, however large, is
  /// representable (an end time in the clock's integer ticks would overflow past ~292 years).
  bool passed(long long iteration) const {
    return limited_ && iteration % kIterationsPerCheck == 0 &&
           std::chrono::duration<double>(Clock::now() - start_).count() >= limit_s_;
  }

 private:
  bool limited_ = false;
  Clock::time_point start_{};
  double limit_s_ = INFINITY;
};

}  // namespace rrtbench
