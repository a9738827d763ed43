// Fuzz target: a CSV file of demonstrations, read both ways (numbered and named columns). A set
// that loads must be a valid one (validate_demo_set: finite, >= 3 samples, time increasing).
#include "core/data/csv_loader.hpp"
#include "core/data/validate.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto& file = mimic::fuzz::scratch_file(data, size, ".csv");
  mimic::DemoSet set;
  if (mimic::fuzz::expect_only_mimic_errors([&] { set = mimic::load_csv(file); }))
    MIMIC_FUZZ_ASSERT_NO_ERROR([&] { mimic::validate_demo_set(set, "fuzz"); },
                               "load_csv accepted an invalid set");
  mimic::NamedDemoSet named;
  if (mimic::fuzz::expect_only_mimic_errors([&] { named = mimic::load_named_csv(file); })) {
    MIMIC_FUZZ_ASSERT_NO_ERROR([&] { mimic::validate_demo_set(named.set, "fuzz"); },
                               "load_named_csv accepted an invalid set");
    MIMIC_FUZZ_ASSERT_TRUE(static_cast<int>(named.columns.size()) == named.set.dim(),
                           "load_named_csv: one name per position column");
  }
  return 0;
}
