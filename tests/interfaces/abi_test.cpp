// The C ABI compiles as C++20 (this file, -Werror) and as C11 (abi_c11.c); both pin the 2.0
// layout of abi_layout.h and agree on every struct's size and every field's offset.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <type_traits>

#include "abi_layout.h"

extern "C" const size_t* mimic_test_c_sizes(void);
extern "C" const size_t* mimic_test_c_offsets(void);

#if UINTPTR_MAX == 0xffffffffffffffffu
#define PIN_SIZE(S, n) static_assert(sizeof(S) == n, "size of " #S);
#define PIN_FIELD(S, f, o) static_assert(offsetof(S, f) == o, "offset of " #S "." #f);
MIMIC_ABI_STRUCTS(PIN_SIZE)
MIMIC_ABI_FIELDS(PIN_FIELD)
#endif

#define TRIVIAL(S, n) static_assert(std::is_standard_layout_v<S> && std::is_trivial_v<S>, #S);
MIMIC_ABI_STRUCTS(TRIVIAL)

// abi_major and abi_minor lead what the entry returns, in every version: a host reads them
// before trusting anything else (1.x returned its descriptor, which began the same way).
static_assert(offsetof(mimic_library, abi_major) == 0 && offsetof(mimic_library, abi_minor) == 4);

TEST(CAbi, CompilesAsC11AndCxx20WithTheSameLayout) {
  struct Entry {
    const char* name;
    size_t cxx;
  };
#define CXX_SIZE(S, n) {#S, sizeof(S)},
#define CXX_FIELD(S, f, o) {#S "." #f, offsetof(S, f)},
  const Entry sizes[] = {MIMIC_ABI_STRUCTS(CXX_SIZE)};
  const Entry offsets[] = {MIMIC_ABI_FIELDS(CXX_FIELD)};
  const size_t* c_sizes = mimic_test_c_sizes();
  const size_t* c_offsets = mimic_test_c_offsets();
  for (std::size_t i = 0; i < std::size(sizes); ++i)
    EXPECT_EQ(c_sizes[i], sizes[i].cxx) << "sizeof(" << sizes[i].name << ")";
  for (std::size_t i = 0; i < std::size(offsets); ++i)
    EXPECT_EQ(c_offsets[i], offsets[i].cxx) << "offsetof " << offsets[i].name;
  EXPECT_EQ(c_sizes[std::size(sizes)], 0u);  // the lists have the same length
}

TEST(CAbi, EveryStructThatGrowsStartsWithItsSize) {
  // Every struct but the error buffer (fixed) and the factory (which leads with the versions,
  // then its size) starts with uint32_t struct_size.
#define LEADS(S, n)                              \
  EXPECT_EQ(offsetof(S, struct_size), 0u) << #S; \
  EXPECT_TRUE((std::is_same_v<decltype(S::struct_size), uint32_t>)) << #S;
  MIMIC_ABI_SIZED_STRUCTS(LEADS)
  EXPECT_EQ(offsetof(mimic_library, struct_size), 8u);
}

TEST(CAbi, StatusCodesAreDistinctAndOkIsZero) {
  const int codes[] = {MIMIC_OK,   MIMIC_E_ARGUMENT,    MIMIC_E_STATE,    MIMIC_E_NUMERIC,
                       MIMIC_E_IO, MIMIC_E_UNSUPPORTED, MIMIC_E_INTERNAL, MIMIC_E_CANCELLED};
  EXPECT_EQ(codes[0], 0);
  for (std::size_t i = 0; i < std::size(codes); ++i)
    for (std::size_t j = i + 1; j < std::size(codes); ++j) EXPECT_NE(codes[i], codes[j]);
}

TEST(CAbi, TargetBitsAreTheCapabilityBitsOfTheSameName) {
  EXPECT_EQ(MIMIC_TARGET_POSITION, MIMIC_CAP_TARGET_POSITION);
  EXPECT_EQ(MIMIC_TARGET_VELOCITY, MIMIC_CAP_TARGET_VELOCITY);
  EXPECT_EQ(MIMIC_TARGET_POSITION_COVARIANCE, MIMIC_CAP_POSITION_COVARIANCE);
  EXPECT_EQ(MIMIC_TARGET_VELOCITY_COVARIANCE, MIMIC_CAP_VELOCITY_COVARIANCE);
  EXPECT_EQ(MIMIC_TARGET_LOG_LIKELIHOOD, MIMIC_CAP_LOG_LIKELIHOOD);
  EXPECT_EQ(MIMIC_TARGET_WEIGHTS, MIMIC_CAP_WEIGHTS);
}
