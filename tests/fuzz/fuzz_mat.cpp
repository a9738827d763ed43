// Fuzz target: a MATLAB MAT-file of demonstrations, read as LASA and as letters (the size walk
// of core/data/mat_structure.hpp first, then libmatio).
#include "core/data/mat_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto& file = mimic::fuzz::scratch_file(data, size, ".mat");
  mimic::fuzz::expect_only_mimic_errors([&] { (void)mimic::load_lasa(file); });
  mimic::MatOptions options;
  options.subsample = 2;
  options.velocity = mimic::MatOptions::Velocity::central_differences;
  mimic::fuzz::expect_only_mimic_errors([&] { (void)mimic::load_letters(file, options); });
  return 0;
}
