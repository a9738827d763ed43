// Force-included (-include) into EVERY translation unit of mimic_math_nomalloc_tests, the
// core/math sources as well as the test, so that all of them see the same Eigen configuration
// (no ODR mix of guarded and unguarded inline Eigen code):
//  - EIGEN_RUNTIME_NO_MALLOC arms Eigen's allocation check (set_is_malloc_allowed);
//  - Eigen reports a forbidden allocation through eigen_assert, which NDEBUG (RelWithDebInfo)
//    compiles out, so eigen_assert is redefined here to count failures instead of aborting.
//    The tests then assert that the count did not move, and one test proves the guard is live.
#pragma once

#ifndef EIGEN_RUNTIME_NO_MALLOC
#define EIGEN_RUNTIME_NO_MALLOC
#endif

namespace mimic_test {
/// Records a failed eigen_assert (defined in nomalloc_test.cpp).
void record_eigen_assert(const char* expression, const char* file, int line) noexcept;
}  // namespace mimic_test

#define eigen_assert(x) \
  ((x) ? static_cast<void>(0) : ::mimic_test::record_eigen_assert(#x, __FILE__, __LINE__))
