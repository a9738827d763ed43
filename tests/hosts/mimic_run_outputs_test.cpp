// End-to-end: what a run writes for issue 11: held-out demonstrations scored in metrics.json
// and the plots fit for a paper.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "host_support.hpp"

using namespace mimic::test;

// Issue 11: [data] test names held-out demonstrations. They are reproduced from their starts
// and scored in metrics.json's "test" block, against themselves over their own duration, but
// never learned from; a rollout run longer than the demonstrations scores the same M1-M3.
TEST(MimicRun, HeldOutDemonstrationsAreReproducedAndScoredButNeverLearnedFrom) {
  const fs::path plain = scratch("train_only"), split = scratch("held_out"),
                 longer = scratch("held_out_longer");
  ASSERT_EQ(host("run -q --set data.demos=3 --out " + plain.string()).code, 0);
  Result r = host(
      "run -q --set data.demos=3 --set data.test=2 --set reproduction.demo_durations=1 "
      "--out " +
      split.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(slurp(plain / "model.json"), slurp(split / "model.json"));
  EXPECT_TRUE(fs::exists(split / "held_out.csv"));
  EXPECT_NE(slurp(split / "plots" / "trajectories.gp").find("title 'held-out demonstrations'"),
            std::string::npos);
  EXPECT_EQ(slurp(plain / "plots" / "trajectories.gp").find("held-out"), std::string::npos);
  const auto m = nlohmann::json::parse(slurp(split / "metrics.json"));
  ASSERT_EQ(m["attempts"].size(), 6u);  // 3 training starts, 2 held-out ones, the extra start
  for (int a = 0; a < 5; ++a) {
    const auto& at = m["attempts"][a];
    EXPECT_EQ(at["split"], a < 3 ? "train" : "test") << a;
    EXPECT_EQ(at["demo"], a + 1) << a;
    for (const char* key : {"M1", "M2", "M3", "DTWD", "SEA", "velocity_rmse", "direction_error"})
      EXPECT_TRUE(at["own"][key].is_number()) << key << " of attempt " << a + 1;
  }
  EXPECT_FALSE(m["attempts"][5].contains("split"));
  EXPECT_TRUE(m["attempts"][5]["final_distance"].is_number());
  EXPECT_TRUE(m["attempts"][5]["reached"].is_boolean());
  for (const char* block : {"train", "test"}) {
    for (const char* key : {"M1", "M2", "M3", "velocity_rmse", "direction_error", "DTWD", "SEA",
                            "final_distance", "final_speed", "goal_tolerance", "rest_speed"})
      EXPECT_TRUE(m[block][key].is_number()) << block << "." << key;
    EXPECT_TRUE(m[block]["reached"].is_number_integer()) << block;
    EXPECT_EQ(m[block]["shorter_than_demonstration"], 0) << block;
  }
  EXPECT_EQ(m["train"]["demos"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(m["test"]["demos"], nlohmann::json::array({4, 5}));
  EXPECT_EQ(m["test"]["attempts"], 2);

  // Three times as long ([reproduction] demo_durations = 3): each rollout is compared over its
  // demonstration's duration, so its M1-M3 and SEA do not change (its first steps are the same).
  const int64_t steps = m["steps"].get<int64_t>();
  r = host(
      "run -q --set data.demos=3 --set data.test=2 --set reproduction.demo_durations=3 "
      "--out " +
      longer.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const auto l = nlohmann::json::parse(slurp(longer / "metrics.json"));
  EXPECT_EQ(l["steps"].get<int64_t>(), 3 * (steps - 1) + 1);  // three times the duration
  for (int a = 0; a < 5; ++a)
    for (const char* key : {"M1", "M2", "M3", "SEA"})
      EXPECT_NEAR(l["attempts"][a]["own"][key].get<double>(),
                  m["attempts"][a]["own"][key].get<double>(),
                  1e-9 * std::max(1.0, m["attempts"][a]["own"][key].get<double>()))
          << key << " of attempt " << a + 1;
  // The paper's M1 stretches the demonstrations to the rollout's length: it does change.
  EXPECT_GT(std::abs(l["attempts"][3]["M1"].get<double>() - m["attempts"][3]["M1"].get<double>()),
            1e-6);
  for (const auto& f : {plain, split, longer}) fs::remove_all(f);
}

// Issue 11: a controller whose κP is NaN (not meaningful) still gets gains.png, saying so; 7-D
// data are drawn as pairs of their first four dimensions, each with the states' ellipses.
TEST(MimicRun, PlotsSurviveANaNGainAndShowPairsOfDimensionsAboveTwo) {
  const fs::path out = scratch("no_gain"), seven = scratch("pairs");
  const std::string fixture = std::string(MIMIC_FIXTURE_DIR) + "/mimic_controller_no_gain.so";
  Result r = host("run -q --set controller.plugin=" + fixture + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string gains = slurp(out / "plots" / "gains.gp");
  EXPECT_NE(gains.find("no kP from this controller"), std::string::npos) << gains;
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (gnuplot) {
    EXPECT_TRUE(fs::exists(out / "plots" / "gains.png"));
  }
  r = host("run -q --set data.dims=7 --set reproduction.extra_starts=[] --out " + seven.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string pairs = slurp(seven / "plots" / "trajectories.gp");
  EXPECT_NE(pairs.find("pairs of x1..x4 of 7 dimensions"), std::string::npos) << pairs;
  EXPECT_NE(pairs.find("set multiplot layout 2,3"), std::string::npos) << pairs;
  for (const char* panel : {"set xlabel 'x1'\nset ylabel 'x2'", "set xlabel 'x3'\nset ylabel 'x4'",
                            "'ellipses.dat' index 5"})
    EXPECT_NE(pairs.find(panel), std::string::npos) << panel;
  // Every ellipse block holds points (the 4 states in each of the 6 pairs).
  std::istringstream ellipses(slurp(seven / "plots" / "ellipses.dat"));
  std::string line;
  int nan_blocks = 0;
  while (std::getline(ellipses, line)) nan_blocks += line == "nan nan" ? 1 : 0;
  EXPECT_EQ(nan_blocks, 0);
  if (gnuplot) {
    EXPECT_TRUE(fs::exists(seven / "plots" / "trajectories.svg"));
  }
  fs::remove_all(out);
  fs::remove_all(seven);
}

// A rollout that never leaves its start is named: dmp's target velocity is 0 (Eq. 5 is all in
// κP (x̂ - x)), so adaptive_pd with gain = "fixed" and its default kp = 0 holds the robot still.
TEST(MimicRun, ARolloutThatNeverLeavesItsStartIsReported) {
  const fs::path still = scratch("never_moved"), moving = scratch("moved");
  Result r = host(
      "run --set encoder.plugin=dmp --set controller.gain=fixed --set controller.kv=25 --out " +
      still.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("never left their start"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("set controller.kp"), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(slurp(still / "metrics.json"))["never_moved"], 4);
  r = host(
      "run --set encoder.plugin=dmp --set controller.gain=fixed --set controller.kv=25 "
      "--set controller.kp=156.25 --out " +
      moving.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.find("never left their start"), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(slurp(moving / "metrics.json"))["never_moved"], 0);
}
