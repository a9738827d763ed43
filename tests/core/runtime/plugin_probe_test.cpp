// Opening libraries in a child process first (plugin_probe.hpp), and the probe's memory of the
// libraries it opened.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/stat.h>

#include "core/runtime/plugin_probe.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "loader_support.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;
using mimic::test::error_of;
using mimic::test::kFixtures;
using mimic::test::load_error;
using mimic::test::slurp_file;

// Issue 14: a library that crashes, ends the process or hangs while being opened is opened in a
// child process first (plugin_probe.hpp), reported with what happened, and never loaded here;
// the plugins after it are still found.
TEST(PluginProbe, ALibraryThatCrashesExitsOrHangsWhenOpenedIsReportedAndTheScanGoesOn) {
  const fs::path dir = kFixtures / "misbehaving";
  const fs::path velocity =
      mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, "velocity")->path;
  const std::vector<fs::path> files = {dir / "mimic_encoder_crash_on_open.so",
                                       dir / "mimic_encoder_exit_on_open.so",
                                       dir / "mimic_encoder_hang_on_open.so", velocity};
  mimic::PluginLoadOptions options;
  options.probe_timeout = std::chrono::milliseconds(1500);
  const std::vector<std::string> r = mimic::probe_libraries(files, options);
  ASSERT_EQ(r.size(), 4u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NE(r[k].find(files[k].string()), std::string::npos) << r[k];
    EXPECT_NE(r[k].find("(tried in a separate process; not loaded)"), std::string::npos) << r[k];
  }
  // SIGSEGV; under AddressSanitizer its own handler reports and aborts (SIGABRT) or exits.
  EXPECT_TRUE(r[0].find("crashed (signal ") != std::string::npos ||
              r[0].find("ended the process") != std::string::npos)
      << r[0];
  EXPECT_NE(r[1].find("ended the process (exit status 0) while being opened"), std::string::npos)
      << r[1];
  EXPECT_NE(r[2].find("did not finish opening within 1.5"), std::string::npos) << r[2];
  EXPECT_EQ(r[3], "");
  // The registry over that folder: three failures, nothing loaded, and this process goes on.
  const mimic::PluginRegistry registry({dir}, options);
  EXPECT_TRUE(registry.plugins().empty());  // opens every file
  EXPECT_EQ(registry.failures().size(), 3u);
}

// The probe remembers the libraries it opened until they change (plugin_probe.hpp): a file
// rewritten after it was probed is probed again, and the memory is trusted only when no one else
// may write it.
TEST(PluginProbe, TheProbeRemembersOpenedLibrariesUntilTheyChangeAndTrustsOnlyAPrivateCache) {
  const fs::path dir = fs::temp_directory_path() / "mimic_probe_cache";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path plugin = dir / "mimic_controller_probed.so";
  fs::copy_file(mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, "velocity")->path,
                plugin);
  mimic::PluginLoadOptions options;
  options.probe_cache = dir / "cache" / "probed-plugins";
  EXPECT_EQ(mimic::probe_libraries({plugin}, options).front(), "");
  const std::string cached = slurp_file(options.probe_cache);
  EXPECT_NE(cached.find(fs::canonical(plugin).string()), std::string::npos) << cached;
  // Rewritten with a library that ends the process when opened: probed again, and caught.
  const fs::path exits = kFixtures / "misbehaving" / "mimic_encoder_exit_on_open.so";
  fs::copy_file(exits, plugin, fs::copy_options::overwrite_existing);
  EXPECT_NE(mimic::probe_libraries({plugin}, options).front().find("ended the process"),
            std::string::npos);
  // A cache line for that file, as if a probe had passed it: believed from a private cache...
  struct stat st {};
  ASSERT_EQ(::stat(plugin.c_str(), &st), 0);
  std::ofstream(options.probe_cache)
      << st.st_dev << " " << st.st_ino << " " << st.st_size << " " << st.st_mtim.tv_sec << "."
      << st.st_mtim.tv_nsec << " " << st.st_ctim.tv_sec << "." << st.st_ctim.tv_nsec << " "
      << fs::canonical(plugin).string() << "\n";
  fs::permissions(options.probe_cache, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(mimic::probe_libraries({plugin}, options).front(), "");
  // ...and ignored from one that others may write.
  fs::permissions(options.probe_cache, fs::perms::others_write, fs::perm_options::add);
  EXPECT_NE(mimic::probe_libraries({plugin}, options).front().find("ended the process"),
            std::string::npos);
  fs::remove_all(dir);
}
