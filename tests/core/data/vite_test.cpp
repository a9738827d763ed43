// VITE synthetic data (Sec. III-A): schedule, integrator, determinism, option checks.
#include "core/data/vite.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "tests/core/data/test_support.hpp"

namespace mimic {
namespace {

using test::expect_error;

TEST(Vite, SampleCountFollowsTheDocumentedSchedule) {
  const ViteOptions defaults;
  EXPECT_EQ(vite_sample_count(defaults), 1 + 3 * 50 + 50);
  const DemoSet set = generate_vite(defaults);
  ASSERT_EQ(set.size(), 3u);
  for (const Demonstration& d : set.demos) {
    EXPECT_EQ(d.dim(), 2);
    EXPECT_EQ(d.length(), 201);
    EXPECT_DOUBLE_EQ(d.t(200), 200 * 0.003);
  }
  ViteOptions o;
  o.dims = 5;
  o.demos = 2;
  o.keypoints = 3;
  o.steps_per_keypoint = 10;
  o.settle_steps = 5;
  EXPECT_EQ(vite_sample_count(o), 1 + 2 * 10 + 5);
  const DemoSet small = generate_vite(o);
  ASSERT_EQ(small.size(), 2u);
  EXPECT_EQ(small.demos[1].length(), 26);
  EXPECT_EQ(small.dim(), 5);
}

TEST(Vite, EachDemoStartsAtRestOnItsPerturbedFirstKeypoint) {
  const ViteDataset data = generate_vite_dataset(ViteOptions{});
  ASSERT_EQ(data.demo_keypoints.size(), 3u);
  for (std::size_t m = 0; m < 3; ++m) {
    const Demonstration& d = data.set.demos[m];
    EXPECT_EQ(d.velocity.col(0), Eigen::Vector2d::Zero());
    EXPECT_EQ(d.position.col(0), data.demo_keypoints[m].col(0));
    EXPECT_EQ(d.t(0), 0.0);
  }
  // Keypoints are drawn from U(0, 1).
  EXPECT_GE(data.keypoints.minCoeff(), 0.0);
  EXPECT_LT(data.keypoints.maxCoeff(), 1.0);
}

TEST(Vite, FirstStepIsSemiImplicitEulerTowardTheSecondKeypoint) {
  ViteOptions o;
  o.noise = 0.0;
  const ViteDataset data = generate_vite_dataset(o);
  const Eigen::Vector2d x0 = data.keypoints.col(0), target = data.keypoints.col(1);
  const double kp = 25.0 * 25.0 / 4.0, dt = 0.003;
  // v1 = dt kp (X2 - x0) (at rest), x1 = x0 + dt v1.
  const Eigen::Vector2d v1 = dt * kp * (target - x0);
  const Demonstration& d = data.set.demos[0];
  EXPECT_TRUE(d.velocity.col(1).isApprox(v1, 1e-12));
  EXPECT_TRUE(d.position.col(1).isApprox(x0 + dt * v1, 1e-12));
  // Stored velocities are the integrator's own: x_{k+1} - x_k = v_{k+1} dt at every step.
  for (Eigen::Index k = 0; k + 1 < d.length(); ++k) {
    ASSERT_LT((d.position.col(k + 1) - d.position.col(k) - dt * d.velocity.col(k + 1)).norm(),
              1e-14)
        << "k " << k;
  }
  // Without noise every demo is the same motion through the unperturbed keypoints.
  EXPECT_EQ(data.set.demos[1].position, d.position);
  EXPECT_EQ(data.demo_keypoints[2], data.keypoints);
}

TEST(Vite, SwitchesTargetEveryFiftyIterationsThenSettlesOnTheLast) {
  ViteOptions o;
  o.noise = 0.0;
  const ViteDataset data = generate_vite_dataset(o);
  const Demonstration& d = data.set.demos[0];
  const double kv = 25.0, kp = kv * kv / 4.0, dt = 0.003;
  // Iteration k (sample k) integrated a_k = (X - x_{k-1}) kp - v_{k-1} kv toward keypoint X:
  // X_2 for k = 1..50, X_3 for 51..100, X_4 for 101..150 and the 50 settling ones.
  const std::vector<std::pair<Eigen::Index, Eigen::Index>> iteration_target = {
      {1, 1}, {50, 1}, {51, 2}, {100, 2}, {101, 3}, {150, 3}, {151, 3}, {200, 3}};
  for (const auto& [k, target] : iteration_target) {
    const Eigen::Vector2d a = (d.velocity.col(k) - d.velocity.col(k - 1)) / dt;
    const Eigen::Vector2d expected =
        (data.keypoints.col(target) - d.position.col(k - 1)) * kp - d.velocity.col(k - 1) * kv;
    EXPECT_LT((a - expected).norm(), 1e-8 * (1.0 + expected.norm())) << "iteration " << k;
    // And not toward the neighbouring keypoints.
    for (Eigen::Index other : {target - 1, target + 1}) {
      if (other < 1 || other > 3) continue;
      const Eigen::Vector2d wrong =
          (data.keypoints.col(other) - d.position.col(k - 1)) * kp - d.velocity.col(k - 1) * kv;
      EXPECT_GT((a - wrong).norm(), 1e-3) << "iteration " << k << " vs keypoint " << other + 1;
    }
  }
}

TEST(Vite, IsDeterministicPerSeedAndDiffersAcrossSeeds) {
  ViteOptions o;
  const DemoSet a = generate_vite(o);
  const DemoSet b = generate_vite(o);
  for (std::size_t m = 0; m < a.size(); ++m) EXPECT_EQ(a.demos[m].position, b.demos[m].position);
  o.seed = 2;
  const DemoSet c = generate_vite(o);
  EXPECT_GT((a.demos[0].position - c.demos[0].position).norm(), 1e-3);
  EXPECT_EQ(vite_keypoints(o).size(), 3u);
  EXPECT_EQ(vite_keypoints(o)[1], generate_vite_dataset(o).demo_keypoints[1]);
}

TEST(Vite, DemosDifferFromEachOther) {
  const ViteDataset data = generate_vite_dataset(ViteOptions{});
  for (std::size_t m = 1; m < 3; ++m) {
    EXPECT_GT((data.set.demos[m].position - data.set.demos[0].position).norm(), 1e-3);
    // The perturbation is N(0, 0.1^2) per coordinate: 8 coordinates, so a distance of order
    // 0.1 * sqrt(8) = 0.28 between the keypoint sets, far from 0 and from 1.
    const double spread = (data.demo_keypoints[m] - data.keypoints).norm();
    EXPECT_GT(spread, 1e-3);
    EXPECT_LT(spread, 2.0);
  }
}

TEST(Vite, ComesToRestAtTheLastKeypointGivenTimeToSettle) {
  ViteOptions o;
  const DemoSet paper = generate_vite(o);
  ViteOptions long_settle = o;
  long_settle.settle_steps = 2000;
  const ViteDataset data = generate_vite_dataset(long_settle);
  for (std::size_t m = 0; m < data.set.size(); ++m) {
    const Demonstration& d = data.set.demos[m];
    // The slowest pole of the discrete system is ~0.969 per step: 0.969^2000 ~ 1e-27.
    EXPECT_LT(d.velocity.col(d.length() - 1).norm(), 1e-9);
    EXPECT_LT((d.position.col(d.length() - 1) - data.demo_keypoints[m].col(3)).norm(), 1e-9);
    // The paper's 50 settling steps only slow the motion down: the final speed is below the
    // peak speed of the demonstration.
    const Demonstration& p = paper.demos[m];
    const double final_speed = p.velocity.col(p.length() - 1).norm();
    const double peak_speed = p.velocity.colwise().norm().maxCoeff();
    EXPECT_LT(final_speed, peak_speed);
    // Same seed, so the long set starts with the paper's motion.
    EXPECT_EQ(d.position.leftCols(p.length()), p.position);
  }
}

TEST(Vite, InvalidOptionsAreRejectedWithTheirName) {
  ViteOptions o;
  o.dims = 0;
  expect_error([&] { generate_vite(o); }, {"vite", "dims = 0"});
  o = ViteOptions{};
  o.demos = 0;
  expect_error([&] { generate_vite(o); }, {"demos = 0"});
  o = ViteOptions{};
  o.keypoints = 1;
  expect_error([&] { generate_vite(o); }, {"keypoints = 1", ">= 2"});
  o = ViteOptions{};
  o.dt = 0.0;
  expect_error([&] { generate_vite(o); }, {"dt = 0"});
  o = ViteOptions{};
  o.noise = -1.0;
  expect_error([&] { generate_vite(o); }, {"noise = -1"});
  o = ViteOptions{};
  o.steps_per_keypoint = 0;
  expect_error([&] { generate_vite(o); }, {"steps_per_keypoint = 0"});
}

}  // namespace
}  // namespace mimic
