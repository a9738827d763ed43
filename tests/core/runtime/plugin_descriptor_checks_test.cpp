// A library's factory, descriptors and api tables, checked field by field
// (plugin_descriptor_checks.hpp): versions, sizes, strings, pointers.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/runtime/plugin_library.hpp"
#include "loader_support.hpp"

namespace fs = std::filesystem;
using mimic::test::error_of;
using mimic::test::kFixtures;
using mimic::test::load_error;

namespace {
// The version this host speaks, as its messages spell it.
const std::string kHostAbi =
    "ABI " + std::to_string(MIMIC_ABI_MAJOR) + "." + std::to_string(MIMIC_ABI_MINOR);
}  // namespace

TEST(PluginDescriptorChecks, RejectsAnotherAbiMajorNamingBothVersionsAndTheFile) {
  const fs::path path = kFixtures / "mimic_encoder_wrong_major.so";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("ABI 99.3"), std::string::npos) << message;
  EXPECT_NE(message.find(kHostAbi), std::string::npos) << message;
}

// A plugin built against ABI 1.0 returned its descriptor from the same entry symbol, with
// abi_major and abi_minor first: refused with both versions and the file named.
TEST(PluginDescriptorChecks, RefusesAnAbi1PluginNamingBothVersions) {
  const fs::path path = kFixtures / "mimic_controller_abi1_plugin.so";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("built for mimic ABI 1.0"), std::string::npos) << message;
  EXPECT_NE(message.find(std::string("this host speaks ") + kHostAbi), std::string::npos)
      << message;
}

TEST(PluginDescriptorChecks, RejectsAnApiTableMissingARequiredFunction) {
  const std::string message = load_error(kFixtures / "mimic_controller_missing_function.so");
  EXPECT_NE(message.find("api table lacks"), std::string::npos) << message;
}

// Issue 14: a descriptor with a wild id or api pointer crashed the host. Every pointer of the
// factory, the descriptor and the api table is now read without being trusted: each fixture is
// refused with the field named, in this process, which goes on.
TEST(PluginDescriptorChecks, AWildPointerOrAnOverlongStringIsNamedNotFollowed) {
  const std::pair<const char*, const char*> cases[] = {
      {"wild_id", "descriptor's id points to memory that cannot be read"},
      {"wild_api", "api table points to memory that cannot be read"},
      {"wild_step", "api table's function 5 points outside every loaded library"},
      {"wild_factory", "returned a pointer to memory that cannot be read"},
      {"long_summary", "descriptor's summary is longer than 4096 bytes"},
  };
  for (const auto& [name, expected] : cases) {
    SCOPED_TRACE(name);
    const fs::path path = kFixtures / "wild" / (std::string("mimic_controller_") + name + ".so");
    const std::string message = load_error(path);
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(expected), std::string::npos) << message;
  }
}

// Every shipped plugin passes the same checks.
TEST(PluginDescriptorChecks, EveryShippedPluginPassesThem) {
  for (const auto& entry : fs::directory_iterator(MIMIC_BUILD_PLUGIN_DIR)) {
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(error_of([&] { EXPECT_FALSE(mimic::load_library(entry.path()).empty()); }), "");
  }
}
