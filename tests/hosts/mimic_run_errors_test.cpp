// End-to-end: bad input, a broken plugin and a failing step give one clear error, or stop only
// the attempt they concern.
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

TEST(MimicRun, ErrorsAreOneLineAndNonZero) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "bad.toml")
      << "[data]\nsource = \"vite\"\n[encoder]\nnum_states = \"many\"\n";
  for (const std::string& args :
       {"run " + (dir / "bad.toml").string(), std::string("run /nonexistent.toml"),
        std::string("run --set encoder.num_states=0"), std::string("describe nothing")}) {
    const Result r = host(args);
    EXPECT_NE(r.code, 0) << args;
    EXPECT_NE(r.output.find("mimic: error: "), std::string::npos) << r.output;
  }
  EXPECT_NE(
      host("run " + (dir / "bad.toml").string()).output.find("bad.toml:4:1: [encoder] num_states"),
      std::string::npos);
  // A command line it cannot read: the same one line, exit code 2 (CLI11's own were 105-114).
  for (const std::string args : {"run --bogus", "run --out", "compare", "frob", ""}) {
    const Result usage = host(args);
    EXPECT_EQ(usage.code, 2) << args << "\n" << usage.output;
    EXPECT_EQ(usage.output.rfind("mimic: error: ", 0), 0u) << args << "\n" << usage.output;
  }
  EXPECT_NE(host("frob").output.find("mimic: error: unknown command 'frob'; the commands: run"),
            std::string::npos)
      << host("frob").output;
  EXPECT_EQ(host("--help").code, 0);
  // A control period of most of the motion: refused (at 10⁶ s the metrics resampled the 2-step
  // rollout at the data's 3 ms and ran out of memory).
  const Result coarse = host("run --set reproduction.dt=1e6 --out " + (dir / "coarse").string());
  EXPECT_EQ(coarse.code, 1);
  EXPECT_NE(coarse.output.find("mimic: error: [reproduction] dt = 1000000.000000 s: expected at "
                               "most half the longest demonstration's duration"),
            std::string::npos)
      << coarse.output;
  // Issue 14: a CSV with CR-only line ends was echoed whole, raw bytes included: the error is
  // one printable line, the line ends written as escapes.
  std::ofstream(dir / "cr.csv", std::ios::binary) << "demo,t,x1\r1,0,0\r1,0.1,1\r1,0.2,2\r";
  std::ofstream(dir / "cr.toml") << "[data]\nsource = \"csv\"\npath = \"cr.csv\"\n";
  const Result cr = host("-q run " + (dir / "cr.toml").string());
  EXPECT_EQ(cr.code, 1);
  EXPECT_EQ(cr.output.find('\r'), std::string::npos) << cr.output;
  EXPECT_NE(cr.output.find("mimic: error: "), std::string::npos) << cr.output;
  EXPECT_NE(cr.output.find("cr.csv:1: bad header: column 3 is 'x1\\r1'"), std::string::npos)
      << cr.output;
  // A data file that is not there is named with the key and pipeline that asked for it, not
  // with the held-out selection (it was "file not found ([data] test asks for [5, 6, 7])").
  std::ofstream(dir / "absent.toml")
      << "[data]\nsource = \"lasa\"\npath = \"absent.mat\"\ntest = [5, 6, 7]\n";
  const Result absent = host("-q run " + (dir / "absent.toml").string());
  EXPECT_EQ(absent.code, 1);
  EXPECT_NE(absent.output.find("absent.mat: no such file ([data] path of " +
                               (dir / "absent.toml").string() +
                               ", relative to the pipeline's folder or the working directory)"),
            std::string::npos)
      << absent.output;
  EXPECT_EQ(absent.output.find("asks for"), std::string::npos) << absent.output;
  // Bytes that are not UTF-8 and control bytes in a value are escapes in the message.
  std::ofstream(dir / "bytes.csv", std::ios::binary) << "demo,t,x1\n1,0,\xff\x01\n";
  std::ofstream(dir / "bytes.toml") << "[data]\nsource = \"csv\"\npath = \"bytes.csv\"\n";
  const Result bytes = host("-q run " + (dir / "bytes.toml").string());
  EXPECT_EQ(bytes.code, 1);
  EXPECT_NE(bytes.output.find("'\\xff\\x01' is not a number"), std::string::npos) << bytes.output;
  // Issue 14: 10⁹ steps ended in a bare std::bad_alloc. Issue 13: the steps are streamed to
  // reproductions.csv, whose least size is checked against the disk's free space first (10¹⁵
  // steps need petabytes), and the kept samples against the memory.
  const Result huge =
      host("run --set reproduction.steps=1000000000000000 --out " + (dir / "huge").string());
  EXPECT_EQ(huge.code, 1);
  EXPECT_NE(huge.output.find("mimic: error: [reproduction] steps: the rows of reproductions.csv "
                             "and joints.csv need at least"),
            std::string::npos)
      << huge.output;
  const Result kept =
      host("run --set reproduction.kept_samples=100000000000 --out " + (dir / "kept").string());
  EXPECT_EQ(kept.code, 1);
  EXPECT_NE(kept.output.find("kept_samples"), std::string::npos) << kept.output;
  EXPECT_NE(kept.output.find("268435456"), std::string::npos) << kept.output;
  // A plugin's error names the plugin and the operation once ("hmm: fit: " is the plugin's own
  // prefix, which the host's "encoder 'hmm' (...): fit: " replaces).
  const Result fit = host("run --set encoder.num_states=700 --out " + (dir / "fit").string());
  EXPECT_EQ(fit.code, 1);
  EXPECT_NE(fit.output.find("_hmm.so): fit: fit_hmm: 603 samples in total for num_states = 700"),
            std::string::npos)
      << fit.output;
  EXPECT_EQ(fit.output.find("hmm: fit:"), std::string::npos) << fit.output;
  EXPECT_FALSE(fs::exists(dir / "fit"));  // nothing was written: no run folder, no leftovers
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".fit.incomplete-"), std::string::npos);
  fs::remove_all(dir);
}

TEST(MimicRun, SurvivesAPluginThatThrowsInCreateOrFailsInStep) {
  const fs::path dir = scratch("broken");
  const fs::path out = dir / "run";
  const std::string fixtures(MIMIC_FIXTURE_DIR);
  fs::create_directories(dir);
  std::ofstream(dir / "throws.toml")
      << "[encoder]\nplugin = \"" << fixtures << "/mimic_encoder_throws_in_create.so\"\n";
  Result r = host("run -q --out " + out.string() + " " + (dir / "throws.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("_throws_in_create.so): create: deliberate failure in create"),
            std::string::npos)
      << r.output;
  std::ofstream(dir / "major.toml")
      << "[encoder]\nplugin = \"" << fixtures << "/mimic_encoder_wrong_major.so\"\n";
  r = host("run -q --out " + out.string() + " " + (dir / "major.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("ABI 99.3"), std::string::npos) << r.output;
  // Each error is one line.
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  fs::remove_all(dir);
}

// Issue 14, item 5: a step that fails, or a command that turns NaN, stops that attempt only. The
// host says why (the plugin, the attempt, the step), records it in metrics.json with the steps
// done, keeps what the attempt did, runs the next attempts, writes the whole run folder, and
// exits with 3 ("some attempts stopped early").
TEST(MimicRun, AFailingOrNonFiniteStepStopsThatAttemptAndTheRunGoesOn) {
  const fs::path dir = scratch("faults");
  const std::string fixtures(MIMIC_FIXTURE_DIR);
  struct Case {
    const char* controller;
    const char* message;
    int steps;
  };
  for (const Case& c :
       {Case{"step_error", "step failed at attempt 1, step 0: deliberate numeric failure", 0},
        Case{"nan_command", ": the command at attempt 1, step 10 is not finite (NaN or inf)",
             10}}) {
    SCOPED_TRACE(c.controller);
    const fs::path out = dir / c.controller;
    const Result r = host("run -q --out " + out.string() + " --set controller.plugin=" + fixtures +
                          "/mimic_controller_" + c.controller + ".so");
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("mimic: 4 of 4 attempts stopped early (see metrics.json): "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
    for (const char* f : {"pipeline.toml", "metrics.json", "reproductions.csv", "model.json"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
    const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
    EXPECT_EQ(m.at("stopped_attempts").get<int>(), 4);
    ASSERT_EQ(m.at("attempts").size(), 4u);
    for (std::size_t a = 0; a < 4; ++a) {
      const auto& at = m["attempts"][a];
      EXPECT_EQ(at.at("status"), "stopped");
      EXPECT_EQ(at.at("steps").get<int>(), c.steps);
      EXPECT_NE(at.at("error").get<std::string>().find(", step " + std::to_string(c.steps)),
                std::string::npos);
      EXPECT_TRUE(at.at("M1").is_null());
    }
    EXPECT_TRUE(m["mean"]["M1"].is_null());
    // What the attempts did before they stopped is kept: ten steps each.
    std::ifstream csv(out / "reproductions.csv");
    int rows = -1;
    for (std::string line; std::getline(csv, line);) ++rows;
    EXPECT_EQ(rows, 4 * c.steps);
  }
  fs::remove_all(dir);
}

// Capabilities are checked when the pipeline is resolved: before the (here missing) data file
// is read, with both plugins and the missing capability named.
TEST(MimicRun, AMissingCapabilityIsRefusedBeforeAnyDataIsRead) {
  const fs::path out = scratch("capability");
  fs::create_directories(out);
  std::ofstream(out / "p.toml") << "[data]\nsource = \"csv\"\npath = \"missing.csv\"\n"
                                   "[encoder]\nplugin = \"dmp\"\n[controller]\nplugin = \""
                                << MIMIC_FIXTURE_DIR << "/mimic_controller_needs_covariance.so\"\n";
  Result r = host("run -q --out " + (out / "run").string() + " " + (out / "p.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("controller 'needs_covariance'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("needs position_covariance, which encoder 'dmp'"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("missing.csv"), std::string::npos) << r.output;
  // dmp with adaptive_pd's default adaptive gain (dmp has no likelihood) is refused the same way.
  std::ofstream(out / "dmp.toml") << "[data]\nsource = \"csv\"\npath = \"missing.csv\"\n"
                                     "[encoder]\nplugin = \"dmp\"\n";
  r = host("run -q --out " + (out / "run").string() + " " + (out / "dmp.toml").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("needs log_likelihood"), std::string::npos) << r.output;
  fs::remove_all(out);
}

TEST(MimicRun, AStartOfTheWrongDimensionIsRefusedBeforeTheFit) {
  const fs::path out = scratch("dims");
  const Result r =
      host("run --out " + out.string() + " --set encoder.num_states=6 --set data.dims=3");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("extra_starts[0]: expected a point of 3 numbers"), std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("learned in"), std::string::npos) << r.output;  // no fit ran
  // A plugin parameter of one value per dimension (its schema says length = "dimension").
  const Result box = host("run --out " + out.string() +
                          " --set 'encoder.workspace_lower=[0, 0, 0]'"
                          " --set 'encoder.workspace_upper=[1, 1, 1]'");
  EXPECT_EQ(box.code, 1) << box.output;
  EXPECT_NE(box.output.find("--set encoder.workspace_lower: [encoder] workspace_lower has 3 "
                            "values but the data has D = 2"),
            std::string::npos)
      << box.output;
  EXPECT_EQ(box.output.find("learned in"), std::string::npos) << box.output;
  const Result limits = host("run --out " + out.string() + " --set 'robot.upper=[1]'");
  EXPECT_NE(limits.output.find("[robot] upper has 1 values but the data has D = 2"),
            std::string::npos)
      << limits.output;
  EXPECT_EQ(limits.output.find("learned in"), std::string::npos) << limits.output;
  fs::remove_all(out);
}
