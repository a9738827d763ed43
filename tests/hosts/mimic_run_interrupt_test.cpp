// End-to-end: a run that is killed or stopped with Ctrl-C leaves no half-written run folder.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/data/csv_loader.hpp"
#include "host_support.hpp"
#include "mimic/abi.h"

using namespace mimic::test;

// Issue 14: SIGKILL at random moments of `mimic run --out X`, many times: X always holds one
// whole run (its files present and all from the same run, named by --set name), never a mix of
// two or a half-written one; a killed run leaves at most a folder named as incomplete beside it.
TEST(MimicRun, AKilledRunNeverLeavesAHalfOrMixedRunFolder) {
  const fs::path root = scratch("kill");
  const fs::path out = root / "run";
  fs::create_directories(root);
  auto spawn = [&](int k) {
    const std::vector<std::string> args = {MIMIC_HOST_BINARY,
                                           "-q",
                                           "run",
                                           "--out",
                                           out.string(),
                                           "--set",
                                           "name=run_" + std::to_string(k)};
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t io;
    posix_spawn_file_actions_init(&io);
    posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&io, 1, 2);
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, argv[0], &io, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&io);
    return pid;
  };
  // One whole run first, timed.
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  waitpid(spawn(0), &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> when(0.0, 1.2 * seconds);
  int finished = 0, killed = 0;
#ifdef MIMIC_SANITIZE_BUILD
  const int kRuns = 6;  // each run is 10-20 times slower there
#else
  const int kRuns = 16;
#endif
  for (int k = 1; k <= kRuns; ++k) {
    const pid_t pid = spawn(k);
    usleep(static_cast<useconds_t>(when(rng) * 1e6));
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    (WIFSIGNALED(status) ? killed : finished) += 1;
    SCOPED_TRACE("run " + std::to_string(k));
    for (const char* f : {"pipeline.toml", "demos.csv", "reproductions.csv", "metrics.json",
                          "model.json", "inspect.json", "plots/trajectories.png"})
      ASSERT_TRUE(fs::exists(out / f)) << f;
    const std::string toml = slurp(out / "pipeline.toml");
    const auto at = toml.find("name = '");
    ASSERT_NE(at, std::string::npos) << toml;
    const std::string name = toml.substr(at + 8, toml.find('\'', at + 8) - at - 8);
    const auto metrics = nlohmann::json::parse(slurp(out / "metrics.json"));
    EXPECT_EQ(metrics.at("pipeline").get<std::string>(), name);  // not a mix of two runs
    EXPECT_LE(std::stoi(name.substr(4)), k);
  }
  // Anything else beside it is a killed run's folder, named as such.
  for (const auto& e : fs::directory_iterator(root)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "run" || n.rfind(".run.incomplete-", 0) == 0) << n;
  }
  std::printf("%d runs killed at random moments, %d finished first; the run folder stayed whole\n",
              killed, finished);
  EXPECT_GE(killed, kRuns / 2);
  fs::remove_all(root);
}

// Ctrl-C during a long fit: the host asks the plugin to stop through the host table, the fit
// returns MIMIC_E_CANCELLED, and mimic exits with 130 saying it stopped, without a model or
// reproductions. One SIGINT is sent to the host process alone, as a terminal's Ctrl-C would
// (a second one kills it); a host that ignored it is killed after a minute.
TEST(MimicRun, CtrlCDuringTheFitStopsCleanlyWithExitCode130) {
  const fs::path out = scratch("sigint");
  fs::create_directories(out.parent_path());
  const fs::path log = out.string() + ".log";
  const std::vector<std::string> args = {MIMIC_HOST_BINARY, "run",
                                         "--out",           out.string(),
                                         "--set",           "data.dims=10",
                                         "--set",           "data.demos=30",
                                         "--set",           "encoder.num_states=bic",
                                         "--set",           "encoder.bic_range=[2, 200]",
                                         "--set",           "encoder.tolerance=0",
                                         "--set",           "encoder.max_iterations=1000000",
                                         "--set",           "reproduction.extra_starts=[]"};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, 1, 2);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &io, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&io);
  // Wait until the fit is under way (its first progress line), then press Ctrl-C once.
  auto wait_for_exit = [&](double seconds) {
    int status = 0;
    for (int i = 0; i < static_cast<int>(seconds * 20); ++i) {
      if (waitpid(pid, &status, WNOHANG) == pid) return std::optional<int>(status);
      usleep(50000);
    }
    return std::optional<int>();
  };
  for (int i = 0; i < 1200 && slurp(log).find("baum_welch") == std::string::npos; ++i)
    usleep(50000);
  ASSERT_NE(slurp(log).find("baum_welch"), std::string::npos) << slurp(log);
  kill(pid, SIGINT);
  std::optional<int> status = wait_for_exit(60);
  if (!status) {
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    FAIL() << "the host did not stop within 60 s of Ctrl-C:\n" << slurp(log);
  }
  const std::string output = slurp(log);
  ASSERT_TRUE(WIFEXITED(*status)) << "killed by a signal:\n" << output;
  EXPECT_EQ(WEXITSTATUS(*status), 130) << output;
  EXPECT_NE(output.find("mimic: stopped: "), std::string::npos) << output;
  EXPECT_NE(output.find("cancelled by the host during baum_welch"), std::string::npos) << output;
  EXPECT_EQ(output.find("mimic: error:"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out / "model.json"));
  EXPECT_FALSE(fs::exists(out / "reproductions.csv"));
  fs::remove_all(out);
  fs::remove(log);
}
