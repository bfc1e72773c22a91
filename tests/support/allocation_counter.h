#pragma once

namespace servo::test {

// Calls of the global operator new so far in this executable (replaced in
// allocation_counter.cpp, a TU of its own so the compiler cannot see
// malloc/free through the inlined allocators and warn of a mismatch).
long allocations();

class AllocationCount {
 public:
  AllocationCount() : start_(allocations()) {}
  long count() const { return allocations() - start_; }

 private:
  long start_;
};

}  // namespace servo::test
