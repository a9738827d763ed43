// The checks on a plugin file before dlopen runs any of its code (plugin_file_checks.hpp): who
// may have written it, and whether it is a whole shared library for this machine.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "core/runtime/plugin_library.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "loader_support.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;
using mimic::test::error_of;
using mimic::test::kFixtures;
using mimic::test::load_error;

TEST(PluginFileChecks, RejectsALibraryWithoutTheEntrySymbol) {
  const std::string message = load_error(kFixtures / "mimic_robot_no_entry.so");
  EXPECT_NE(message.find("no exported symbol 'mimic_plugin_entry'"), std::string::npos) << message;
}

// Issue 14: a plugin file is checked before dlopen runs any of its code. A copy of a real plugin
// cut short, or with its ELF header damaged, is refused naming the file, never opened.
TEST(PluginFileChecks, RefusesATruncatedOrDamagedLibraryBeforeOpeningIt) {
  const fs::path original =
      mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, "velocity")->path;
  const fs::path dir = fs::temp_directory_path() / "mimic_loader_damaged";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(original, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4096u);
  struct Case {
    const char* name;
    std::string contents;
    const char* expected;
  };
  std::string wrong_machine = bytes, wrong_type = bytes, wrong_class = bytes;
  wrong_machine[18] = static_cast<char>(wrong_machine[18] ^ 0x55);  // e_machine
  wrong_type[16] = 2;                                               // ET_EXEC
  wrong_class[4] = 1;                                               // ELFCLASS32
  const Case cases[] = {
      {"half", bytes.substr(0, bytes.size() / 2), "truncated or corrupt"},
      {"last_byte", bytes.substr(0, bytes.size() - 1), "truncated or corrupt"},
      {"header", bytes.substr(0, 40), "truncated ELF header"},
      {"machine", wrong_machine, "built for another machine"},
      {"type", wrong_type, "not a shared library"},
      {"class", wrong_class, "not a 64-bit ELF file"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path path = dir / (std::string("mimic_controller_") + c.name + ".so");
    std::ofstream(path, std::ios::binary) << c.contents;
    const std::string message = load_error(path);
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  const mimic::PluginRegistry registry({dir});
  EXPECT_TRUE(registry.plugins().empty());  // opens every file
  EXPECT_EQ(registry.failures().size(), std::size(cases));
  fs::remove_all(dir);
}

// Issue 14: as ssh does for keys, a plugin whose file or folder others may write is refused
// with the reason and the fix, unless the host is told to allow it (--allow-unsafe-plugins).
TEST(PluginFileChecks, RefusesAPluginOthersCouldHaveWrittenUnlessAllowed) {
  const fs::path original =
      mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, "velocity")->path;
  const fs::path dir = fs::temp_directory_path() / "mimic_loader_permissions";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path copy = dir / "mimic_controller_velocity.so";
  fs::copy_file(original, copy);
  using fs::perms;
  fs::permissions(dir, perms::owner_all | perms::group_read | perms::group_exec |
                           perms::others_read | perms::others_exec);
  fs::permissions(copy,
                  perms::owner_read | perms::owner_write | perms::group_read | perms::others_read);
  ASSERT_NO_THROW(mimic::load_plugin(copy));

  fs::permissions(copy, perms::others_write, fs::perm_options::add);
  std::string message = load_error(copy);
  EXPECT_NE(message.find("refusing to load the plugin: its file"), std::string::npos) << message;
  EXPECT_NE(message.find("writable by others (mode 0646)"), std::string::npos) << message;
  EXPECT_NE(message.find("chmod go-w"), std::string::npos) << message;
  EXPECT_NE(message.find("--allow-unsafe-plugins"), std::string::npos) << message;
  fs::permissions(copy, perms::others_write, fs::perm_options::remove);

  // Group-write by the user's own private group (as Debian and Ubuntu make for each user) is
  // the user's alone, as ssh accepts it; by another group it is refused. Only root can give the
  // folder to another group; others test the same refusal with write by others.
  const bool root = ::geteuid() == 0;
  if (root) {
    ASSERT_EQ(::chown(dir.c_str(), static_cast<uid_t>(-1), 4242), 0);
  }
  fs::permissions(dir, root ? perms::group_write : perms::others_write, fs::perm_options::add);
  message = load_error(copy);
  EXPECT_NE(message.find("its folder " + fs::weakly_canonical(dir).string() +
                         (root ? " is writable by group" : " is writable by others")),
            std::string::npos)
      << message;
  mimic::PluginLoadOptions allow;
  allow.allow_unsafe_permissions = true;
  EXPECT_NO_THROW(mimic::load_plugin(copy, allow));
  // The registry records the refusal and does not load the plugin.
  EXPECT_TRUE(mimic::PluginRegistry({dir}).plugins().empty());
  EXPECT_EQ(mimic::PluginRegistry({dir}, allow).plugins().size(), 1u);
  fs::permissions(dir, perms::group_write | perms::others_write, fs::perm_options::remove);

  if (root) {  // only root can give a file away
    ASSERT_EQ(::chown(copy.c_str(), 4242, 4242), 0);
    message = load_error(copy);
    EXPECT_NE(message.find("belongs to user 4242, neither you nor root"), std::string::npos)
        << message;
  }
  fs::remove_all(dir);
}

TEST(PluginFileChecks, RejectsAFileThatIsNotASharedLibrary) {
  const fs::path dir = fs::temp_directory_path() / "mimic_loader_garbage";
  fs::create_directories(dir);
  const fs::path path = dir / "mimic_encoder_garbage.so";
  std::ofstream(path) << "this is not an ELF file";
  const std::string message = load_error(path);
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("not an ELF file"), std::string::npos) << message;
  // A registry over that folder records the failure instead of throwing.
  const mimic::PluginRegistry registry({dir});
  EXPECT_TRUE(registry.plugins().empty());  // opens every file
  ASSERT_EQ(registry.failures().size(), 1u);
  fs::remove_all(dir);
}

TEST(PluginFileChecks, MissingFileIsOneErrorNamingThePath) {
  const std::string message = load_error("/nonexistent/mimic_encoder_x.so");
  EXPECT_NE(message.find("/nonexistent/mimic_encoder_x.so: no such plugin file"), std::string::npos)
      << message;
}
