#pragma once
// Replaces the global operator new so a test can show that a code path allocates nothing:
// read allocation_count() before and after. Include from exactly one file of a test binary.
// (GCC cannot see that the replaced new and delete pair malloc with free.)
#include <atomic>
#include <cstdlib>
#include <new>

#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace rrtbench::testing {
inline std::atomic<long> g_allocations{0};
inline long allocation_count() { return g_allocations.load(); }
}  // namespace rrtbench::testing

void* operator new(std::size_t n) {
  rrtbench::testing::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
