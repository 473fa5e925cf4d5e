#include "support/allocation_counter.h"

#include <cstdlib>
#include <new>

// The one replacement of the global allocation functions in reflexgrasp_tests.
void* operator new(std::size_t n) {
  if (rg::test::g_counting_allocations) ++rg::test::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
