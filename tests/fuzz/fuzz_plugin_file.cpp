// Fuzz target: the ELF checks a plugin file passes before dlopen runs any of its code
// (core/runtime/plugin_file_checks.hpp). The file is only read, never opened as a library. A
// file the checks accept must at least be a 64-bit ELF file (its header whole, its magic).
#include "core/runtime/plugin_file_checks.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto& file = mimic::fuzz::scratch_file(data, size, ".so");
  if (mimic::fuzz::expect_only_mimic_errors([&] { mimic::check_plugin_file(file); }))
    MIMIC_FUZZ_ASSERT_TRUE(size >= 64 && data[0] == 0x7f && data[1] == 'E' && data[2] == 'L' &&
                               data[3] == 'F' && data[4] == 2,
                           "check_plugin_file accepted a file that is not a 64-bit ELF file");
  return 0;
}
