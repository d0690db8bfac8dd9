#pragma once
// The progress line on stderr: runs done / total, runs per second, ETA. Rewritten in place on a
// terminal; otherwise a plain line at most every 10% or 10 s, so logs stay short.
#include <chrono>
#include <cstdio>
#include <mutex>
#include <unistd.h>

namespace rrtbench::cli {

class Progress {
 public:
  Progress(int total, int already_done)
      : total_(total), done_(already_done), start_done_(already_done), tty_(::isatty(2) != 0),
        start_(std::chrono::steady_clock::now()), last_(start_) {}

  /// Call once per finished run; safe from several threads.
  void tick() {
    std::lock_guard<std::mutex> lock(mutex_);
    ++done_;
    const auto now = std::chrono::steady_clock::now();
    const double since_print = std::chrono::duration<double>(now - last_).count();
    const bool step = (done_ - printed_at_) * 10 >= total_;
    if (!tty_ && !step && since_print < 10.0 && done_ != total_) return;
    if (tty_ && since_print < 0.1 && done_ != total_) return;
    last_ = now;
    printed_at_ = done_;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? (done_ - start_done_) / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
    std::fprintf(stderr, "%s%d / %d runs  %.1f runs/s  ETA %.0f s%s", tty_ ? "\r" : "", done_, total_, rate,
                 eta, tty_ ? (done_ == total_ ? "\n" : "   ") : "\n");
    std::fflush(stderr);
  }

 private:
  int total_, done_, start_done_, printed_at_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_, last_;
  std::mutex mutex_;
};

}  // namespace rrtbench::cli
