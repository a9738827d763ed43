// Issue 10, item 1, at other numbers of states than the paper's 4: a reproduction that leaves
// the demonstrated region mid-motion does not find an equilibrium elsewhere, it comes back and
// ends at rest at the demonstrations' end (observation_outside = "ignored_once_joined").
//
// The mechanism, measured on 7-D VITE data, seed 4, K = 6, with observation_outside = "read"
// (the paper's forward variable, which reads the position wherever the robot is): the second
// attempt falls behind and leaves the path about 0.3 s in. Outside the demonstrated region
// state 2 is the least unlikely by a margin that grows with the distance (log-densities -38
// against -200 for state 3, 0.45 s in), so the forward variable holds it long past its
// duration, and state 2's linear system, whose equilibrium lies far outside W, carries the
// robot on: it ended 2.4 from the goal (the data lie in the unit cube), still moving, with a
// stiffness of about half κP_max. Reading nothing outside the region once the robot has been
// inside it lets the durations move the state on. From an uncovered start the robot has not
// yet been inside, so its weights still follow where it comes back, as the paper's do.
// Measured with mimic run over VITE seeds 1-8, D = 2 and 7, K = 2, 3, 4, 5, 6, 8 and 10 (336
// rollouts of three durations, the host's reached criterion): 8 not at the goal with "read", 1
// with "ignored_once_joined" (2-D, seed 3, K = 10, whose demonstrations share no gesture).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "vite_evaluation.hpp"

namespace {

mimic::test::ViteScores three_durations(int dims, int states, int first_seed, int last_seed,
                                        const std::string& config = "") {
  mimic::test::ViteCase c;
  c.encoder = "hmm";
  c.encoder_config = "num_states = " + std::to_string(states) + "\n" + config;
  c.dims = dims;
  c.duration_factor = 3.0;
  return mimic::test::evaluate_on_vite(c, first_seed, last_seed);
}

/// Rollouts that end farther than 5 % of the extent from the demonstrations' mean end, and
/// rollouts that end nearer but still move faster than 10⁻³ extents per second
/// (hmm_vite_test.cpp's thresholds).
struct Ends {
  int away = 0, moving = 0;
};

Ends ends(const mimic::test::ViteScores& s) {
  Ends e;
  for (std::size_t a = 0; a < s.end_distance.size(); ++a) {
    e.away += !(s.end_distance[a] < 0.05);
    e.moving += s.end_distance[a] < 0.05 && !(s.end_speed[a] < 1e-3);
  }
  return e;
}

}  // namespace

TEST(HmmLeaving, AtSixAndTenStatesTheReproductionsEndAtTheEnd) {
  int rollouts = 0, away = 0, moving = 0;
  for (const int dims : {2, 7})
    for (const int states : {6, 10}) {
      const auto s = three_durations(dims, states, 1, mimic::test::kViteSeeds);
      const Ends e = ends(s);
      std::printf("D = %d, K = %2d: %d of %zu away from the end, %d near it but moving\n", dims,
                  states, e.away, s.end_distance.size(), e.moving);
      rollouts += static_cast<int>(s.end_distance.size());
      away += e.away;
      moving += e.moving;
    }
  EXPECT_EQ(rollouts, 4 * 3 * mimic::test::kViteSeeds);
  // Measured over the 96: none away, 2 moving (2-D, seed 3, K = 10: 0.0002 and 0.002 extents
  // from the end at 0.002 and 0.015 extents/s). With "read": 4 away (0.06, 1.9, 2.7 and 4.2
  // extents), 1 moving.
  EXPECT_EQ(away, 0);
  EXPECT_LE(moving, 2);
}

TEST(HmmLeaving, ReadingThePositionOutsideTheRegionLetsTheLeastUnlikelyStateCarryTheRobotAway) {
  const auto kept = three_durations(7, 6, 4, 4);
  ASSERT_EQ(kept.end_distance.size(), 3u);
  EXPECT_EQ(ends(kept).away + ends(kept).moving, 0);
  EXPECT_LT(mimic::test::ViteScores::max(kept.m1), 2.5);  // issue 10: under 2.5x the spread

  const auto read = three_durations(7, 6, 4, 4, "observation_outside = \"read\"");
  std::printf("seed 4, D = 7, K = 6, read: farthest end %.2f extents, worst M1 %.1f x spread\n",
              mimic::test::ViteScores::max(read.end_distance),
              mimic::test::ViteScores::max(read.m1));
  EXPECT_GT(mimic::test::ViteScores::max(read.end_distance), 1.0);  // lost, not short
}
