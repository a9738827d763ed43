// Counting heap allocations, to prove that real-time steps allocate nothing.
// Replaces operator new/delete and malloc/calloc/realloc/free in the test
// executable (exported, so plugin .so files loaded into it use them too).
// Not available in sanitizer builds, whose runtime owns the allocator.
#pragma once

#include <cstdint>

namespace mimic::test {

/// False in sanitizer builds: counting is then impossible and tests skip it.
bool allocation_counting_available();

/// Counts allocations made while alive (on any thread).
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  std::int64_t count() const;

 private:
  std::int64_t start_;
};

}  // namespace mimic::test
