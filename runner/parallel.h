#pragma once
// Runs fn(index, worker) for every index in [0, count) on `jobs` threads. Work is handed out
// by index, and every result is keyed by its index, so what is computed never depends on the
// number of threads, only how fast. The first exception thrown by fn is rethrown here.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rrtbench::cli {

inline int default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

inline void parallel_for(int count, int jobs, const std::function<void(int index, int worker)>& fn) {
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](int worker) {
    for (int i; (i = next.fetch_add(1)) < count;) {
      try {
        fn(i, worker);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out work
      }
    }
  };
  jobs = std::max(1, std::min(jobs, count));
  std::vector<std::thread> threads;
  for (int w = 1; w < jobs; ++w) threads.emplace_back(work, w);
  work(0);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace rrtbench::cli
