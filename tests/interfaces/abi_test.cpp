// The C ABI compiles as C++20 (this file, -Werror) and as C11 (abi_c11.c), and
// both compilers agree on every struct's layout.
#include <gtest/gtest.h>

#include <cstddef>
#include <type_traits>

#include "mimic/mimic.h"

extern "C" size_t mimic_test_c_sizeof(int which);

static_assert(std::is_standard_layout_v<mimic_plugin> && std::is_trivial_v<mimic_plugin>);
static_assert(std::is_standard_layout_v<mimic_target> && std::is_trivial_v<mimic_target>);
static_assert(offsetof(mimic_plugin, abi_major) == 0,
              "abi_major must come first, in every version");
static_assert(offsetof(mimic_plugin, abi_minor) == 4,
              "abi_minor must come second, in every version");

TEST(CAbi, CompilesAsC11AndCxx20WithTheSameLayout) {
  EXPECT_EQ(mimic_test_c_sizeof(0), sizeof(mimic_plugin));
  EXPECT_EQ(mimic_test_c_sizeof(1), sizeof(mimic_encoder_api));
  EXPECT_EQ(mimic_test_c_sizeof(2), sizeof(mimic_controller_api));
  EXPECT_EQ(mimic_test_c_sizeof(3), sizeof(mimic_robot_api));
  EXPECT_EQ(mimic_test_c_sizeof(4), sizeof(mimic_target));
  EXPECT_EQ(mimic_test_c_sizeof(5), sizeof(mimic_demo_set));
  EXPECT_EQ(mimic_test_c_sizeof(6), sizeof(mimic_command));
  EXPECT_EQ(mimic_test_c_sizeof(7), sizeof(mimic_state));
  EXPECT_EQ(mimic_test_c_sizeof(8), sizeof(mimic_state_buffer));
  EXPECT_EQ(mimic_test_c_sizeof(9), offsetof(mimic_plugin, api));
  EXPECT_EQ(mimic_test_c_sizeof(10), offsetof(mimic_target, valid));
}

TEST(CAbi, StatusCodesAreDistinctAndOkIsZero) {
  const int codes[] = {MIMIC_OK,   MIMIC_E_ARGUMENT,    MIMIC_E_STATE,   MIMIC_E_NUMERIC,
                       MIMIC_E_IO, MIMIC_E_UNSUPPORTED, MIMIC_E_INTERNAL};
  EXPECT_EQ(codes[0], 0);
  for (int i = 0; i < 7; ++i)
    for (int j = i + 1; j < 7; ++j) EXPECT_NE(codes[i], codes[j]);
}
