// End-to-end: the host binary on real pipelines, as a user runs it.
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

// Issue 3's done-when: fig1_basic.toml and fig2_extended.toml reproduce the paper's Figs. 1-2 on
// the same 2-D data and HMM. Both write the model, trajectories, metrics, the stability report
// and the plots; every covered start ends on the demonstrated path (within its width); from the
// uncovered start the basic model drifts away and stays off the path (measured 0.35 from it,
// width 0.23, over one demonstration's duration) while the extended model comes back onto it
// (0.012, over three: it ends at the goal), as it does in 7-D (fig2_extended_7d.toml: 0.17 from
// the nearest demonstrated sample, width 0.42).
TEST(MimicRun, Fig1AndFig2PipelinesShowTheBasicModelLeavingAndTheExtendedOneReturning) {
  for (const char* name : {"fig1_basic", "fig2_extended", "fig2_extended_7d"}) {
    SCOPED_TRACE(name);
    const fs::path out = scratch(name);
    const EndsOfAttempts e = run_and_measure_ends(name, out);
    for (const char* f : {"model.json", "reproductions.csv", "metrics.json", "stability.json",
                          "plots/trajectories.png", "plots/gains.png", "plots/poles.png"})
      EXPECT_TRUE(fs::exists(out / f)) << f;
    ASSERT_EQ(e.end.size(), 4u);  // three demonstration starts, one uncovered start
    for (std::size_t a = 0; a < 3; ++a) EXPECT_LT(e.end[a], e.width) << "attempt " << a + 1;
    if (std::string(name) == "fig1_basic")
      EXPECT_GT(e.end[3], e.width);  // the basic model does not come back
    else
      EXPECT_LT(e.end[3], e.width);  // the extended model is back on the path
    std::printf("%s: uncovered start ends %.3f from the path (width %.3f)\n", name, e.end[3],
                e.width);
    fs::remove_all(out);
  }
}

TEST(MimicRun, DefaultPipelineWritesACompleteRunFolder) {
  const fs::path out = scratch("default");
  const Result r = host("run --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + fs::absolute(out).string()), std::string::npos) << r.output;
  for (const char* f : {"pipeline.toml", "demos.csv", "reproductions.csv", "metrics.json",
                        "model.json", "inspect.json", "stability.json", "plots/trajectories.png",
                        "plots/gains.png", "plots/field.png", "plots/poles.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
  for (const char* key : {"pipeline", "encoder", "controller", "robot", "M4", "attempts", "mean"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(m["encoder"], "hmm");
  EXPECT_EQ(m["controller"], "adaptive_pd");
  EXPECT_EQ(m["robot"], "point_mass");
  ASSERT_EQ(m["attempts"].size(), 4u);  // one per demonstration start, one uncovered start
  EXPECT_EQ(m["attempts"][3]["demo"], nullptr);
  EXPECT_EQ(m["attempts"][3]["start"], nlohmann::json::array({-0.031, -0.028}));
  for (const auto& a : m["attempts"]) {
    for (const char* key : {"start", "M1", "M2", "M3", "M5"}) EXPECT_TRUE(a.contains(key)) << key;
    EXPECT_TRUE(a["M1"].is_number());
    EXPECT_GT(a["M5"].get<double>(), 0.0);
  }
  for (const char* key : {"M1", "M2", "M3", "M5"}) EXPECT_TRUE(m["mean"][key].is_number()) << key;
  // Issue 10, item 7: every reproduction ends at the goal at rest, the uncovered start's too
  // (the pipeline runs three demonstration durations), and the log says so.
  EXPECT_EQ(m["train"]["reached"], 3) << m["train"].dump();
  EXPECT_TRUE(m["attempts"][3]["reached"].get<bool>()) << m["attempts"][3].dump();
  EXPECT_NE(r.output.find("at the goal at rest at the end: 3 of 3 rollout(s) from the "
                          "demonstrations' starts, 1 of 1 from other starts"),
            std::string::npos)
      << r.output;
  // The trajectories plot says what it shows: a title naming the pipeline, a legend.
  const std::string gp = slurp(out / "plots" / "trajectories.gp");
  EXPECT_NE(gp.find("title 'default: hmm + adaptive_pd"), std::string::npos) << gp;
  for (const char* entry : {"title 'demonstrations'", "title 'states, 1-sigma (numbered)'",
                            "title 'from another start'", "title 'starts'"})
    EXPECT_NE(gp.find(entry), std::string::npos) << entry;
  // Every figure comes as PNG and SVG, titled (issue 11); gains.png has every attempt, the
  // uncovered start's among them, and that start's weights.
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  for (const char* figure : {"trajectories", "gains", "field", "poles"}) {
    const std::string script = slurp(out / "plots" / (std::string(figure) + ".gp"));
    EXPECT_NE(script.find("title '"), std::string::npos) << figure;
    EXPECT_NE(script.find("set terminal svg"), std::string::npos) << figure;
    if (!gnuplot) continue;
    EXPECT_EQ(slurp(out / "plots" / (std::string(figure) + ".png")).substr(0, 8),
              std::string("\x89PNG\r\n\x1a\n", 8))
        << figure;
    EXPECT_NE(slurp(out / "plots" / (std::string(figure) + ".svg")).find("<svg"), std::string::npos)
        << figure;
  }
  const std::string poles = slurp(out / "plots" / "poles.gp");
  for (const char* entry : {"default: hmm + adaptive_pd: poles of each state", "title 'state 1'",
                            "title 'state 4'", "title 'kP = kP_max'"})
    EXPECT_NE(poles.find(entry), std::string::npos) << entry << "\n" << poles;
  const std::string gains = slurp(out / "plots" / "gains.gp");
  for (const char* entry : {"title 'attempt 1, demo 1'", "title 'attempt 3, demo 3'",
                            "title 'attempt 4, another start'", "set ylabel 'h_i, attempt 4"})
    EXPECT_NE(gains.find(entry), std::string::npos) << entry << "\n" << gains;
  // No temporary file is left behind.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  // reproductions.csv: header and one row per attempt and step.
  std::ifstream csv(out / "reproductions.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "attempt,step,t,x1,x2,v1,v2,kp,log_likelihood");
  fs::remove_all(out);
}

TEST(MimicRun, ASavedModelReplaysTheSameTrajectoriesBitForBit) {
  const fs::path a = scratch("fit"), b = scratch("replay");
  ASSERT_EQ(host("run -q --out " + a.string()).code, 0);
  const Result r =
      host("run -q --out " + b.string() + " --set encoder.model=" + (a / "model.json").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(a / "reproductions.csv"), slurp(b / "reproductions.csv"));
  // A model file that does not load is named, with the plugin's reason.
  std::string model = slurp(a / "model.json");
  model[model.find("\"states\"") + 2] = 'X';  // its checksum no longer matches
  std::ofstream(a / "edited.json") << model;
  const Result edited =
      host("run -q --out " + b.string() + " --set encoder.model=" + (a / "edited.json").string());
  EXPECT_EQ(edited.code, 1);
  EXPECT_NE(edited.output.find((a / "edited.json").string() + " ([encoder] model): "),
            std::string::npos)
      << edited.output;
  EXPECT_NE(edited.output.find("checksum"), std::string::npos) << edited.output;
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(MimicRun, SetAppliesToTheDefaultPipeline) {
  const fs::path out = scratch("set");
  const Result r =
      host("run -q --out " + out.string() +
           " --set data.dims=3 --set encoder.num_states=3 --set reproduction.extra_starts=[]");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string resolved = slurp(out / "pipeline.toml");
  EXPECT_NE(resolved.find("dims = 3"), std::string::npos);
  EXPECT_NE(resolved.find("num_states = 3"), std::string::npos);
  std::ifstream csv(out / "reproductions.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "attempt,step,t,x1,x2,x3,v1,v2,v3,kp,log_likelihood");
  fs::remove_all(out);
}

// The default pipeline runs three demonstration durations (demo_durations = 3); a --set of steps
// gives the length itself, and the run says that demo_durations is then not used.
TEST(MimicRun, StepsGivenOverrideDemoDurationsWithAWarning) {
  const fs::path out = scratch("steps");
  const Result r = host("run -q --out " + out.string() + " --set reproduction.steps=50");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[reproduction] steps = 50 gives the length itself: demo_durations = 3 "
                          "is not used"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "metrics.json"))["steps"], 50);
  fs::remove_all(out);
}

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

TEST(MimicRun, Fig3PipelinesRunOnVITEAndOnACsvOfAnotherDimension) {
  const fs::path source = scratch("fig3_source");
  ASSERT_EQ(host("run -q --out " + source.string()).code, 0);  // 2-D demos.csv, 3 demos
  {
    std::ifstream in(source / "demos.csv");
    std::ofstream two(source / "two.csv");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("3,", 0) != 0) two << line << '\n';  // drop demonstration 3
  }
  int count = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MIMIC_SOURCE_DIR) / "configs/pipelines")) {
    const std::string name = e.path().stem().string();
    if (name.rfind("fig3_", 0) != 0) continue;
    ++count;
    SCOPED_TRACE(name);
    const fs::path out = scratch(name);
    Result r = host("run -q " + e.path().string() + " --out " + out.string());
    ASSERT_EQ(r.code, 0) << r.output;
    auto m = nlohmann::json::parse(slurp(out / "metrics.json"));
    EXPECT_EQ(m["encoder"], name.substr(5));
    EXPECT_EQ(m["attempts"].size(), 3u);
    EXPECT_TRUE(m["mean"]["M1"].is_number());
    fs::remove_all(out);
    r = host("run -q " + e.path().string() + " --out " + out.string() +
             " --set data.source=csv --set data.path=" + (source / "two.csv").string());
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream csv(out / "reproductions.csv");
    std::string header;
    std::getline(csv, header);
    EXPECT_EQ(header, "attempt,step,t,x1,x2,v1,v2,kp,log_likelihood");
    m = nlohmann::json::parse(slurp(out / "metrics.json"));
    EXPECT_EQ(m["attempts"].size(), 2u);
    fs::remove_all(out);
  }
  EXPECT_EQ(count, 5);  // hmm, tgmr, lwr, lwpr, dmp
  fs::remove_all(source);
}

// A run folder's pipeline.toml runs again from any working directory and gives the same
// reproductions, without a warning: its data file and model are absolute paths (they were
// relative to the pipeline file), and it holds only the [data] keys its source reads (a file
// source reads none of the VITE generator's seed, noise, dims, lower, upper: a 3-D box kept
// beside 2-D data made the rerun an error).
TEST(MimicRun, ARunFoldersPipelineRunsAgainFromAnotherFolderWithTheSameResult) {
  const fs::path source = scratch("rerun_source"), first = scratch("rerun_first"),
                 again = scratch("rerun_again"), elsewhere = scratch("rerun_elsewhere");
  ASSERT_EQ(host("run -q --out " + source.string()).code, 0);  // demos.csv and model.json
  fs::create_directories(source / "pipelines");
  {
    std::ofstream p(source / "pipelines" / "csv.toml");
    p << "[data]\nsource = \"csv\"\npath = \"../demos.csv\"\n"
      << "dims = 3\nlower = [0, 0, 0]\nupper = [1, 1, 1]\n"  // the generator's, not read here
      << "[encoder]\nplugin = \"hmm\"\nmodel = \"../model.json\"\n"
      << "[reproduction]\nextra_starts = []\n";
  }
  Result r =
      host("run -q " + (source / "pipelines" / "csv.toml").string() + " --out " + first.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string resolved = slurp(first / "pipeline.toml");
  EXPECT_NE(resolved.find("path = '" + (source / "demos.csv").string() + "'"), std::string::npos)
      << resolved;
  EXPECT_NE(resolved.find("model = '" + (source / "model.json").string() + "'"), std::string::npos)
      << resolved;
  for (const char* vite_only : {"seed = ", "noise = ", "keypoints = ", "dims = ", "lower = "})
    EXPECT_EQ(
        resolved
            .substr(resolved.find("[data]"), resolved.find("[encoder]") - resolved.find("[data]"))
            .find(vite_only),
        std::string::npos)
        << vite_only;
  fs::create_directories(elsewhere);
  const fs::path cwd = fs::current_path();
  fs::current_path(elsewhere);
  r = host("run -q " + (first / "pipeline.toml").string() + " --out " + again.string());
  fs::current_path(cwd);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(first / "reproductions.csv"), slurp(again / "reproductions.csv"));
  for (const fs::path& d : {source, first, again, elsewhere}) fs::remove_all(d);
}

// ABI 2.0: a plugin the host knows nothing of gets the stability report and the field plot
// from its extensions alone (mimic.encoder.state_space/1, mimic.controller.gain_range/1).
TEST(MimicRun, AFixtureEncoderGetsStabilityAndAFieldPlotFromItsExtensionsAlone) {
  const fs::path out = scratch("extensions");
  const std::string dir = std::string(MIMIC_FIXTURE_DIR) + "/linear_system";
  fs::create_directories(out);
  std::ofstream(out / "linear.toml") << "[data]\nsource = \"vite\"\ndims = 2\n[encoder]\nplugin "
                                        "= \"linear_system\"\nrate = 2.5\n"
                                        "[controller]\nplugin = \"fixed_gains\"\nkp = 40.0\n";
  const Result r = host("run -q --plugin-dir " + dir + " --out " + (out / "run").string() + " " +
                        (out / "linear.toml").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto report = nlohmann::json::parse(slurp(out / "run" / "stability.json"));
  ASSERT_EQ(report["states"].size(), 1u);
  for (const auto& p : report["states"][0]["basic"]["poles"]) {  // eig(-2.5 I)
    EXPECT_NEAR(p[0].get<double>(), -2.5, 1e-9);
    EXPECT_NEAR(p[1].get<double>(), 0.0, 1e-9);
  }
  EXPECT_DOUBLE_EQ(report["kp_max"].get<double>(), 40.0);  // from the controller's gain range
  EXPECT_NE(report["gains_from"].get<std::string>().find("fixed_gains"), std::string::npos);
  std::ifstream field(out / "run" / "plots" / "field.dat");
  int arrows = 0;
  for (std::string line; std::getline(field, line);)
    if (!line.empty() && line[0] != '#') ++arrows;
  EXPECT_EQ(arrows, 25 * 25);  // f(x) at every point of the grid (none falls on the goal)
  // `mimic analyze` redoes the same report from the run folder alone.
  const std::string before = slurp(out / "run" / "stability.json");
  ASSERT_EQ(host("analyze " + (out / "run").string()).code, 0);
  EXPECT_EQ(slurp(out / "run" / "stability.json"), before);
  fs::remove_all(out);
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

// --set encoder.plugin=ID swaps the encoder: the old plugin's keys go, with a notice, unless
// they are given too; a [data] key the source ignores is a warning.
TEST(MimicRun, SetPluginSwapsTheEncoderAndDropsTheOldKeys) {
  const fs::path out = scratch("swap");
  Result r = host("run --out " + out.string() +
                  " --set encoder.plugin=dmp --set controller.gain=fixed --set controller.kp=100");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("--set encoder.plugin=dmp: dropped hmm's keys (num_states)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(slurp(out / "metrics.json").find("\"encoder\": \"dmp\""), std::string::npos);
  // A key given with the swap is kept (and checked against the new plugin's schema).
  r = host("run --out " + out.string() + " --set encoder.plugin=tgmr --set encoder.num_states=3");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("dropped"), std::string::npos) << r.output;
  // data.dims with a CSV source: said, and the run goes on.
  std::ofstream(out / "csv.toml") << "[data]\nsource = \"csv\"\npath = \""
                                  << (out / "demos.csv").string() << "\"\ndims = 3\n";
  r = host("run --out " + (out / "csv").string() + " " + (out / "csv.toml").string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[data] dims is ignored with source = \"csv\""), std::string::npos)
      << r.output;
  fs::remove_all(out);
}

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
