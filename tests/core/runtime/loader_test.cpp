// The loader: real plugins from the build tree, and fixtures built to be broken.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;
using mimic::Error;

namespace {

const fs::path kFixtures(MIMIC_FIXTURE_DIR);

std::string load_error(const fs::path& path) {
  try {
    mimic::load_plugin(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Loader, LoadsEveryRealPluginOfTheBuildTree) {
  const auto& registry = mimic::test::build_registry();
  EXPECT_TRUE(registry.failures().empty()) << registry.failures().front().message;
  for (const char* id : {"velocity", "adaptive_pd"})
    EXPECT_EQ(registry.find(MIMIC_KIND_CONTROLLER, id)->id, id);
  EXPECT_EQ(registry.find(MIMIC_KIND_ROBOT, "point_mass")->abi_major, MIMIC_ABI_MAJOR);
}

TEST(Loader, RejectsAnotherAbiMajorNamingBothVersionsAndTheFile) {
  const fs::path path = kFixtures / "mimic_encoder_wrong_major.so";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("ABI 99.3"), std::string::npos) << message;
  EXPECT_NE(message.find("ABI 1.0"), std::string::npos) << message;
}

TEST(Loader, RejectsALibraryWithoutTheEntrySymbol) {
  const std::string message = load_error(kFixtures / "mimic_robot_no_entry.so");
  EXPECT_NE(message.find("no exported symbol 'mimic_plugin_entry'"), std::string::npos) << message;
}

TEST(Loader, RejectsAnApiTableMissingARequiredFunction) {
  const std::string message = load_error(kFixtures / "mimic_controller_missing_function.so");
  EXPECT_NE(message.find("api table lacks"), std::string::npos) << message;
}

TEST(Loader, RejectsAFileThatIsNotASharedLibrary) {
  const fs::path dir = fs::temp_directory_path() / "mimic_loader_garbage";
  fs::create_directories(dir);
  const fs::path path = dir / "mimic_encoder_garbage.so";
  std::ofstream(path) << "this is not an ELF file";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("cannot load the library"), std::string::npos) << message;
  // A registry over that folder records the failure instead of throwing.
  const mimic::PluginRegistry registry({dir});
  ASSERT_EQ(registry.failures().size(), 1u);
  EXPECT_TRUE(registry.plugins().empty());
  fs::remove_all(dir);
}

TEST(Loader, MissingFileIsOneErrorNamingThePath) {
  const std::string message = load_error("/nonexistent/mimic_encoder_x.so");
  EXPECT_NE(message.find("/nonexistent/mimic_encoder_x.so: no such plugin file"), std::string::npos)
      << message;
}

TEST(Loader, AnExceptionInCreateBecomesAnErrorWithItsMessage) {
  auto plugin = mimic::load_plugin(kFixtures / "mimic_encoder_throws_in_create.so");
  try {
    mimic::EncoderHandle encoder(plugin, "");
    FAIL() << "create should have failed";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("throws_in_create: create: deliberate failure in create"), std::string::npos)
        << m;
    EXPECT_EQ(e.kind(), mimic::ErrorKind::internal);
  }
}

TEST(Loader, AnErrorFromStepIsReportedWithItsStatusAndMessage) {
  auto plugin = mimic::load_plugin(kFixtures / "mimic_controller_step_error.so");
  mimic::ControllerHandle controller(plugin, "");
  controller.reset(2, 0.01);
  double x[2] = {0, 0}, v[2] = {0, 0}, acc[2];
  mimic_state now{2, x, v, 0.0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = 2;
  mimic_command command{sizeof(mimic_command), 2, acc, 0, 0};
  mimic_error err{};
  EXPECT_EQ(controller.step(now, target, 0.01, command, err), MIMIC_E_NUMERIC);
  EXPECT_STREQ(err.message, "step_error: step: deliberate numeric failure");
}

TEST(Loader, FindNamesWhatIsAvailableWhenAnIdIsUnknown) {
  try {
    mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, "no_such_controller");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no controller plugin 'no_such_controller'"), std::string::npos) << m;
    EXPECT_NE(m.find("adaptive_pd"), std::string::npos) << m;
  }
}

TEST(Loader, FindByPathChecksTheKind) {
  const fs::path path = fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_controller_velocity.so";
  EXPECT_EQ(mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, path.string())->id,
            "velocity");
  EXPECT_THROW(mimic::test::build_registry().find(MIMIC_KIND_ROBOT, path.string()), Error);
}

TEST(Loader, DuplicateIdsResolveToTheFirstFolderWithAWarning) {
  const fs::path a = fs::temp_directory_path() / "mimic_dup_a";
  const fs::path b = fs::temp_directory_path() / "mimic_dup_b";
  for (const auto& d : {a, b}) {
    fs::create_directories(d);
    fs::copy_file(fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_controller_velocity.so",
                  d / "mimic_controller_velocity.so", fs::copy_options::overwrite_existing);
  }
  for (const auto& order : {std::vector<fs::path>{a, b}, std::vector<fs::path>{b, a}}) {
    const mimic::PluginRegistry registry(order);
    ASSERT_EQ(registry.plugins().size(), 1u);
    EXPECT_EQ(registry.plugins().front()->path.parent_path(), order.front());
    ASSERT_EQ(registry.warnings().size(), 1u);
    EXPECT_NE(registry.warnings().front().find("shadowed"), std::string::npos);
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Loader, SearchPathPutsPluginDirsFirstThenTheEnvironment) {
  const fs::path a = fs::temp_directory_path() / "mimic_search_a";
  const fs::path b = fs::temp_directory_path() / "mimic_search_b";
  fs::create_directories(a);
  fs::create_directories(b);
  setenv("MIMIC_PLUGIN_PATH", (b.string() + ":/nonexistent").c_str(), 1);
  const auto path = mimic::plugin_search_path({a});
  unsetenv("MIMIC_PLUGIN_PATH");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], fs::weakly_canonical(a));
  EXPECT_EQ(path[1], fs::weakly_canonical(b));
  EXPECT_EQ(path[2], fs::weakly_canonical(MIMIC_BUILD_PLUGIN_DIR));
  fs::remove_all(a);
  fs::remove_all(b);
}
