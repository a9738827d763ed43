// Fuzz target: a CSV file of demonstrations, read both ways (numbered and named columns).
#include "core/data/csv_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto& file = mimic::fuzz::scratch_file(data, size, ".csv");
  mimic::fuzz::expect_only_mimic_errors([&] { (void)mimic::load_csv(file); });
  mimic::fuzz::expect_only_mimic_errors([&] { (void)mimic::load_named_csv(file); });
  return 0;
}
