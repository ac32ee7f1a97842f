#pragma once
// Counts heap allocations made by this thread while a scope is open, to prove real-time code
// allocates nothing. Linking allocation_counter.cc interposes malloc/calloc/realloc (which
// Eigen and operator new both end in), so every path to the heap is seen; under
// AddressSanitizer, which owns malloc, it counts through ASan's allocation hook instead.

#include <cstdint>

namespace skate::test {

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  std::int64_t count() const;
};

}  // namespace skate::test
