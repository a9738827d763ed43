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
  // A learning option beside the model does not change it, and is said to be ignored.
  const Result seven = host("run -q --out " + b.string() + " --set encoder.num_states=7" +
                            " --set encoder.model=" + (a / "model.json").string());
  ASSERT_EQ(seven.code, 0) << seven.output;
  EXPECT_NE(seven.output.find("[encoder] num_states (--set encoder.num_states): ignored"),
            std::string::npos)
      << seven.output;
  EXPECT_EQ(slurp(a / "reproductions.csv"), slurp(b / "reproductions.csv"));
  // Replaying into the model's own folder would delete the model, unless it is the folder's
  // model.json and the run saves it again: refused, however the folder is spelled.
  const fs::path a_again = a / ".." / a.filename();
  const Result self = host("run -q --out " + a_again.string() + "/ --set output.save_model=false" +
                           " --set encoder.model=" + (a / "model.json").string());
  EXPECT_EQ(self.code, 1);
  EXPECT_NE(self.output.find("lies in the run folder"), std::string::npos) << self.output;
  EXPECT_TRUE(fs::exists(a / "model.json"));
  fs::copy_file(a / "model.json", a / "fit.json");
  const Result other_name =
      host("run -q --out " + a.string() + " --set encoder.model=" + (a / "fit.json").string());
  EXPECT_EQ(other_name.code, 1) << other_name.output;
  EXPECT_TRUE(fs::exists(a / "fit.json"));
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
