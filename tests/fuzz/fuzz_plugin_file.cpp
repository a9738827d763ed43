// Fuzz target: the ELF checks a plugin file passes before dlopen runs any of its code
// (core/runtime/plugin_file_checks.hpp). The file is only read, never opened as a library.
#include "core/runtime/plugin_file_checks.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const auto& file = mimic::fuzz::scratch_file(data, size, ".so");
  mimic::fuzz::expect_only_mimic_errors([&] { mimic::check_plugin_file(file); });
  return 0;
}
