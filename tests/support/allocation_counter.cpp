// The one operator new counter of the no-allocation tests. It replaces the global
// operator new/delete in its own translation unit, where no inlined standard-library code
// sees both the replacement and malloc/free (-Wmismatched-new-delete).
#include "allocation_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace servo::test {

long allocations() { return g_allocations.load(); }

}  // namespace servo::test
