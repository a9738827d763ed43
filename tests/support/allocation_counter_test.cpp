// The allocation counter that the real-time tests rely on: it counts malloc and operator new
// while a counter is alive, and only then.
#include "allocation_counter.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

namespace {

void* volatile g_sink = nullptr;  // keeps the allocations observable

}  // namespace

TEST(AllocationCounter, CountsMallocAndNewWhileAliveAndNothingElse) {
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  { mimic::test::AllocationCounter scoped; }
  void* outside = std::malloc(32);  // no counter alive: not counted
  g_sink = outside;
  std::int64_t at_start = -1, after_malloc = -1, after_new = -1, after_free = -1;
  {
    mimic::test::AllocationCounter counter;
    at_start = counter.count();
    void* p = std::malloc(64);
    g_sink = p;
    after_malloc = counter.count();
    void* q = ::operator new(64);
    g_sink = q;
    after_new = counter.count();
    ::operator delete(q);
    std::free(p);
    after_free = counter.count();  // freeing is not an allocation
  }
  std::free(outside);
  EXPECT_EQ(at_start, 0);
  EXPECT_EQ(after_malloc, 1);
  EXPECT_EQ(after_new, 2);
  EXPECT_EQ(after_free, 2);
}
