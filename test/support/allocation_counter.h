#pragma once
// Counts heap allocations (every replaceable operator new, test/support/allocation_counter.cc)
// while a CountAllocations is alive, to prove a code path never allocates.

#include <atomic>

namespace rg::test {

inline std::atomic<bool> g_counting_allocations{false};
inline std::atomic<long> g_allocations{0};

class CountAllocations {
 public:
  CountAllocations() {
    g_allocations = 0;
    g_counting_allocations = true;
  }
  ~CountAllocations() { g_counting_allocations = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long count() const { return g_allocations.load(); }
};

}  // namespace rg::test
