// Fuzz target: a MATLAB MAT-file of demonstrations, read as LASA and as letters (the size walk
// of core/data/mat_structure.hpp first, then libmatio). A set that loads must be a valid one.
#include "core/data/mat_loader.hpp"
#include "core/data/validate.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto& file = mimic::fuzz::scratch_file(data, size, ".mat");
  mimic::DemoSet set;
  if (mimic::fuzz::expect_only_mimic_errors([&] { set = mimic::load_lasa(file); }))
    MIMIC_FUZZ_ASSERT_NO_ERROR([&] { mimic::validate_demo_set(set, "fuzz"); },
                               "load_lasa accepted an invalid set");
  mimic::MatOptions options;
  options.subsample = 2;
  options.velocity = mimic::MatOptions::Velocity::central_differences;
  if (mimic::fuzz::expect_only_mimic_errors([&] { set = mimic::load_letters(file, options); }))
    MIMIC_FUZZ_ASSERT_NO_ERROR([&] { mimic::validate_demo_set(set, "fuzz"); },
                               "load_letters accepted an invalid set");
  return 0;
}
