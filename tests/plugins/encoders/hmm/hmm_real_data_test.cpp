// The paper's method on real human demonstrations with its defaults (issue 10): every LASA
// shape and every pbdlib letter of ../shared/data, trained on some demonstrations and rolled
// out from the starts of the others for three times their duration. The reproduction must
// come to rest at the demonstrations' end point: the goal is a stable equilibrium of the
// model with zero velocity there (hmm's `convergence`), and the forward variable must not
// stall before the last stroke.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string>

#include "real_data_evaluation.hpp"

namespace {

using mimic::test::Rollout;

/// SEDS's held-out DTW distance per LASA shape (mm, mean of 10 repetitions; LPV-DS authors'
/// raw results, ../shared/docs/lasa-reference.md).
const std::map<std::string, double> kSedsTestDtwd = {
    {"Angle", 1171},  {"BendedLine", 10279}, {"CShape", 19540},  {"DoubleBendedLine", 7120},
    {"GShape", 3364}, {"JShape", 819},       {"JShape_2", 4854}, {"Leaf_1", 7768},
    {"Line", 244},    {"LShape", 624},       {"NShape", 4621},   {"PShape", 1900},
    {"RShape", 935},  {"Saeghe", 1705},      {"Sharpc", 2359},   {"Sine", 508},
    {"Spoon", 486},   {"Sshape", 5392},      {"Trapezoid", 864}, {"Worm", 396},
    {"Zshape", 9044}};

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v ? v : fallback;
}

}  // namespace

// A development aid, not a check: prints every rollout for the configurations given in
// MIMIC_EVAL_ENCODER_CONFIG / MIMIC_EVAL_CONTROLLER_CONFIG (TOML bodies), so options can be
// compared on all the real data (run with --gtest_also_run_disabled_tests).
TEST(HmmRealData, DISABLED_PrintRollouts) {
  mimic::test::RealDataCase c;
  c.encoder_config = env_or("MIMIC_EVAL_ENCODER_CONFIG", "");
  c.controller_config = env_or("MIMIC_EVAL_CONTROLLER_CONFIG", "");
  const auto which = env_or("MIMIC_EVAL_DATA", "lasa,letters");
  if (which.find("lasa") != std::string::npos)
    mimic::test::print_rollouts("LASA", mimic::test::lasa_rollouts(c));
  if (which.find("letters") != std::string::npos)
    mimic::test::print_rollouts("letters", mimic::test::letters_rollouts(c));
}

namespace {

bool at_rest_at_goal_lasa(const Rollout& r) { return r.end_distance < 1.0 && r.end_speed < 0.1; }

bool at_rest_at_end_letter(const Rollout& r) {
  return r.end_distance < 0.01 * r.extent && r.end_speed < 1e-3 * r.extent;
}

}  // namespace

// Every LASA shape, demos 1-4 train and 5-7 test, defaults: at least 95 % of the rollouts end
// within 1 mm of the goal at below 0.1 mm/s, and the per-shape mean DTW distance to the test
// demonstrations is at most SEDS's on most shapes. Measured: 72 of 72 rollouts at rest at the
// goal (farthest 0.0003 mm); DTWD at most SEDS's on 14 of the 21 shapes with a published figure
// (15 with duration = "demonstrated", 16 with the earlier ridge, 14 with the paper's fixed
// kp_max = 2000 instead of "auto").
// With convergence = "none" (the paper's plain GMR) none of the 72 reached the goal.
TEST(HmmRealData, LasaRolloutsComeToRestAtTheGoal) {
  if (mimic::test::shared_mat_files("lasa").empty()) GTEST_SKIP() << "../shared/data/lasa absent";
  const auto rollouts = mimic::test::lasa_rollouts({});
  mimic::test::print_rollouts("LASA, hmm defaults", rollouts);
  std::size_t reached = 0;
  std::map<std::string, std::pair<double, int>> dtwd;  // sum, count per shape
  for (const auto& r : rollouts) {
    reached += at_rest_at_goal_lasa(r);
    dtwd[r.shape].first += r.dtwd;
    dtwd[r.shape].second += 1;
  }
  int compared = 0, at_most_seds = 0;
  std::string above;
  for (const auto& [shape, sc] : dtwd)
    if (const auto it = kSedsTestDtwd.find(shape); it != kSedsTestDtwd.end()) {
      ++compared;
      const double ratio = sc.first / sc.second / it->second;
      at_most_seds += ratio <= 1.0;
      if (ratio > 1.0) above += " " + shape + " (" + std::to_string(ratio).substr(0, 4) + "x)";
    }
  std::printf(
      "LASA: %zu of %zu rollouts at rest at the goal; DTWD <= SEDS on %d of %d shapes; above:%s\n",
      reached, rollouts.size(), at_most_seds, compared, above.c_str());
  EXPECT_GE(static_cast<double>(reached), 0.95 * static_cast<double>(rollouts.size()));
  EXPECT_GT(2 * at_most_seds, compared);
}

// The paper's plain reading (convergence = "none") leaves the goal without an equilibrium: the
// last state's mean velocity carries the robot past it. Fewer than half the LASA rollouts end at
// rest at the goal (measured: 0 of 72), which is what the terminal states fix.
TEST(HmmRealData, WithoutConvergenceLasaRolloutsMissTheGoal) {
  if (mimic::test::shared_mat_files("lasa").empty()) GTEST_SKIP() << "../shared/data/lasa absent";
  mimic::test::RealDataCase c;
  c.encoder_config = "convergence = \"none\"";
  const auto rollouts = mimic::test::lasa_rollouts(c);
  std::size_t reached = 0;
  for (const auto& r : rollouts) reached += at_rest_at_goal_lasa(r);
  std::printf("LASA, convergence = none: %zu of %zu at rest at the goal\n", reached,
              rollouts.size());
  EXPECT_LT(2 * reached, rollouts.size());
}

// Every letter, demos 1-3 train and 4-5 test, defaults: at least 90 % of the rollouts end within
// 1 % of the letter's extent from the demonstrations' mean end at below 10⁻³ extents/s, and no
// rollout stalls on the way: each comes within 5 % of the extent of the end within 1.5 times its
// test demonstration's duration. Measured: 40 of 40 at rest at the end, all arrived within 1.30
// durations. With the paper's forward variable (duration = "geometric",
// forward_likelihood_scale = 1) 18 of the 40 never arrived: B, D, F, H,
// M, N, R, T and V stalled at a stroke reversal, 0.2-0.7 of the way along.
TEST(HmmRealData, LettersRolloutsComeToRestAtTheEndWithoutStalling) {
  if (mimic::test::shared_mat_files("letters").empty())
    GTEST_SKIP() << "../shared/data/letters absent";
  const auto rollouts = mimic::test::letters_rollouts({});
  mimic::test::print_rollouts("letters, hmm defaults", rollouts);
  std::size_t reached = 0;
  for (const auto& r : rollouts) {
    reached += at_rest_at_end_letter(r);
    EXPECT_LE(r.arrival, 1.5) << r.shape << " demo " << r.test_demo << " stalled";
  }
  std::printf("letters: %zu of %zu rollouts at rest at the end\n", reached, rollouts.size());
  EXPECT_GE(static_cast<double>(reached), 0.9 * static_cast<double>(rollouts.size()));
}
