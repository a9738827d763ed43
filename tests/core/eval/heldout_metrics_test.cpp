// The held-out metrics of issue 11 on hand-computed cases: the swept error area, velocity RMSE
// and ė, a rollout against its demonstration over the demonstration's duration (M1-M3, DTWD),
// and whether a rollout reached the goal at rest.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/eval/demo_comparison.hpp"
#include "core/eval/goal_reaching.hpp"
#include "core/eval/swept_area.hpp"
#include "core/eval/velocity_error.hpp"

namespace mimic {
namespace {

Eigen::VectorXd point2(double x, double y) { return Eigen::Vector2d(x, y); }

/// (step · k, y) for k = 0..T-1.
Eigen::MatrixXd straight(Eigen::Index T, double y, double step = 1.0) {
  Eigen::MatrixXd m(2, T);
  for (Eigen::Index k = 0; k < T; ++k) m.col(k) << step * static_cast<double>(k), y;
  return m;
}

Demonstration timed_demo(const Eigen::MatrixXd& x, double dt) {
  Demonstration d;
  d.position = x;
  d.t = Eigen::VectorXd::LinSpaced(x.cols(), 0.0, dt * static_cast<double>(x.cols() - 1));
  d.velocity = Eigen::MatrixXd::Ones(x.rows(), x.cols());
  d.label = "test demo";
  return d;
}

TEST(SweptArea, TwoParallelLinesSweepLengthTimesDistance) {
  // 10 samples one apart at y = 0 and y = 0.5: nine unit-wide rectangles of height 0.5.
  EXPECT_NEAR(swept_error_area(straight(10, 0.5), straight(10, 0.0)), 9 * 0.5, 1e-12);
  // The same in 3-D (z = 0 added): the planar quadrilaterals' triangulations are exact.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3, 10), b = Eigen::MatrixXd::Zero(3, 10);
  a.topRows(2) = straight(10, 0.5);
  b.topRows(2) = straight(10, 0.0);
  EXPECT_NEAR(swept_error_area(a, b), 4.5, 1e-12);
  // One sample sweeps nothing.
  EXPECT_EQ(swept_error_area(straight(1, 1.0), straight(1, 0.0)), 0.0);
}

TEST(SweptArea, CrossingPathsAddTheirTwoTrianglesInsteadOfCancelling) {
  // (0,0) -> (1,1) against (0,1) -> (1,0): they cross at (0.5, 0.5). The shoelace formula of
  // the bow tie gives 0; its two triangles have 0.25 each.
  Eigen::MatrixXd r(2, 2), d(2, 2);
  r << 0, 1, 0, 1;
  d << 0, 1, 1, 0;
  EXPECT_NEAR(swept_error_area(r, d), 0.5, 1e-12);
  // Rungs that cross (a -> b -> c -> d with b c and d a crossing at (0.5, 0.5)).
  EXPECT_NEAR(quadrilateral_area(point2(0, 0), point2(1, 0), point2(0, 1), point2(1, 1)), 0.5,
              1e-12);
  // A concave (simple) quadrilateral, (0,0) (1,0) (0.4,0.4) (0,1): the shoelace formula, 0.4.
  EXPECT_NEAR(quadrilateral_area(point2(0, 0), point2(1, 0), point2(0.4, 0.4), point2(0, 1)), 0.4,
              1e-12);
  // The same in 3-D: the smaller triangulation (0.2 + 0.2, not 0.5 + 0.1) is its area.
  const auto lift = [](double x, double y) { return Eigen::VectorXd(Eigen::Vector3d(x, y, 0)); };
  EXPECT_NEAR(quadrilateral_area(lift(0, 0), lift(1, 0), lift(0.4, 0.4), lift(0, 1)), 0.4, 1e-12);
}

TEST(SweptArea, RefusesTrajectoriesOfDifferentShapes) {
  EXPECT_THROW(swept_error_area(straight(10, 0.0), straight(9, 0.0)), Error);
  EXPECT_THROW(swept_error_area(Eigen::MatrixXd(2, 0), Eigen::MatrixXd(2, 0)), Error);
}

TEST(VelocityError, ParallelOppositeAndPerpendicularFields) {
  Eigen::MatrixXd xdot(2, 3);
  xdot << 1, 0, 3, 0, 2, 4;  // speeds 1, 2, 5
  const VelocityError parallel = velocity_error(2.0 * xdot, xdot);
  EXPECT_NEAR(parallel.direction_error, 0.0, 1e-15);
  // ||2ẋ - ẋ|| / sqrt(2) = speed / sqrt(2).
  EXPECT_NEAR(parallel.rmse, (1.0 + 2.0 + 5.0) / 3.0 / std::sqrt(2.0), 1e-12);
  const VelocityError opposite = velocity_error(-xdot, xdot);
  EXPECT_NEAR(opposite.direction_error, 2.0, 1e-15);
  EXPECT_NEAR(opposite.rmse, 2.0 * (1.0 + 2.0 + 5.0) / 3.0 / std::sqrt(2.0), 1e-12);
  Eigen::MatrixXd perpendicular(2, 3);
  perpendicular << 0, -2, -4, 1, 0, 3;
  EXPECT_NEAR(velocity_error(perpendicular, xdot).direction_error, 1.0, 1e-15);
}

TEST(VelocityError, AKnownLinearFieldOnKnownPoints) {
  // f(x) = -x at x = (1, 0) and (0, 2), demonstrated ẋ = (-1, 1) and (0, -1).
  Eigen::MatrixXd f(2, 2), xdot(2, 2);
  f << -1, 0, 0, -2;
  xdot << -1, 0, 1, -1;
  const VelocityError e = velocity_error(f, xdot);
  // Errors (0, -1) and (0, -1): sqrt(1 / 2) each.
  EXPECT_NEAR(e.rmse, std::sqrt(0.5), 1e-15);
  // cos = 1 / sqrt(2) at the first point, 1 at the second.
  EXPECT_NEAR(e.direction_error, 0.5 * (1.0 - 1.0 / std::sqrt(2.0)), 1e-15);
  EXPECT_EQ(e.direction_samples, 2);
}

TEST(VelocityError, AZeroVelocityHasNoDirectionAndIsLeftOutOfIt) {
  Eigen::MatrixXd f(2, 2), xdot(2, 2);
  f << 1, 0, 0, 0;  // the second point's field is zero
  xdot << 1, 1, 0, 0;
  const VelocityError e = velocity_error(f, xdot);
  EXPECT_EQ(e.direction_samples, 1);
  EXPECT_NEAR(e.direction_error, 0.0, 1e-15);
  EXPECT_NEAR(e.rmse, 0.5 * std::sqrt(0.5), 1e-15);
  EXPECT_TRUE(std::isnan(velocity_error(Eigen::MatrixXd::Zero(2, 2), xdot).direction_error));
  Eigen::MatrixXd bad = f;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(velocity_error(bad, xdot), Error);
  EXPECT_THROW(velocity_error(f, xdot.leftCols(1)), Error);
}

TEST(DemoComparison, ALaggedCopyHasTheSumOfItsLagsAsDtwd) {
  // d_k = (k, 0), k = 0..9, one sample per 0.1 s; the rollout lags by two samples:
  // x'_k = d_{max(k-2, 0)}. DTW pairs the repeated d_0 with d_0 at no cost and the demo's last
  // two samples with the rollout's last, d_7: 1 + 2 = 3.
  const Demonstration demo = timed_demo(straight(10, 0.0), 0.1);
  Eigen::MatrixXd lagged(2, 10);
  for (int k = 0; k < 10; ++k) lagged.col(k) = demo.position.col(std::max(k - 2, 0));
  const Eigen::MatrixXd moving = Eigen::MatrixXd::Ones(2, 10);  // never at rest
  const DemoComparison c = compare_with_demonstration({demo.t, lagged, moving}, demo, 1e-3);
  EXPECT_NEAR(c.dtwd, 3.0, 1e-12);
  // M1: 0, 1, then 2 at every later sample.
  EXPECT_NEAR(c.m1, (0.0 + 1.0 + 8 * 2.0) / 10.0, 1e-12);
  EXPECT_TRUE(c.covers_duration);
  EXPECT_EQ(c.compared_samples, 10);
  // A perpendicular offset of 0.5 keeps DTW on the diagonal: 10 · 0.5, M1 = M2 = 0.5, and the
  // swept area is 9 · 0.5.
  const Eigen::MatrixXd offset = straight(10, 0.5);
  const DemoComparison o = compare_with_demonstration({demo.t, offset, moving}, demo, 1e-3);
  EXPECT_NEAR(o.dtwd, 5.0, 1e-12);
  EXPECT_NEAR(o.m1, 0.5, 1e-12);
  EXPECT_NEAR(o.m2, 0.5, 1e-12);
  EXPECT_NEAR(o.sea, 4.5, 1e-12);
  // Straight lines at constant speed have no jerk.
  EXPECT_NEAR(o.m3, 0.0, 1e-6);
}

TEST(DemoComparison, ARolloutRunLongerThanTheDemonstrationHasTheSameM1M2M3AndSea) {
  // The demonstration: 10 samples along x at 0.1 s. The rollout follows it 0.5 above, sampled
  // four times as often, then holds the last point at rest for twice as long again.
  const Demonstration demo = timed_demo(straight(10, 0.0), 0.1);
  const Eigen::Index fine = 37;  // 0 .. 0.9 s every 0.025 s
  Eigen::VectorXd t_short = Eigen::VectorXd::LinSpaced(fine, 0.0, 0.9);
  const Eigen::MatrixXd x_short = straight(fine, 0.5, 0.25);
  const Eigen::MatrixXd v_short = Eigen::MatrixXd::Constant(2, fine, 10.0);
  const DemoComparison a = compare_with_demonstration({t_short, x_short, v_short}, demo, 1e-3);

  const Eigen::Index longer = fine + 72;
  Eigen::VectorXd t_long = Eigen::VectorXd::LinSpaced(longer, 0.0, 0.025 * (longer - 1));
  Eigen::MatrixXd x_long(2, longer), v_long = Eigen::MatrixXd::Zero(2, longer);
  x_long.leftCols(fine) = x_short;
  x_long.rightCols(longer - fine).colwise() = x_short.col(fine - 1);
  v_long.leftCols(fine) = v_short;
  const DemoComparison b = compare_with_demonstration({t_long, x_long, v_long}, demo, 1e-3);
  EXPECT_NEAR(a.m1, 0.5, 1e-12);
  EXPECT_NEAR(b.m1, a.m1, 1e-12);
  EXPECT_NEAR(b.m2, a.m2, 1e-12);
  EXPECT_NEAR(b.sea, a.sea, 1e-12);
  EXPECT_NEAR(b.m3, a.m3, 1e-6);
  // At rest from sample `fine` on: DTWD compares the same motion (plus the first rest sample,
  // which repeats the last position).
  EXPECT_NEAR(b.dtwd, a.dtwd, 1e-12);
  // A rollout shorter than the demonstration is compared over the time it covers.
  const DemoComparison part = compare_with_demonstration(
      {Eigen::VectorXd(t_short.head(17)), Eigen::MatrixXd(x_short.leftCols(17)),
       Eigen::MatrixXd(v_short.leftCols(17))},
      demo, 1e-3);
  EXPECT_FALSE(part.covers_duration);
  EXPECT_EQ(part.compared_samples, 5);  // 0 .. 0.4 s
  EXPECT_NEAR(part.m1, 0.5, 1e-12);
}

TEST(DemoComparison, MotionEndsWhereTheSpeedStaysBelowRest) {
  Eigen::MatrixXd v(1, 6);
  v << 1, 1, 0, 0.5, 0, 0;  // slow at sample 2, moving again, at rest from 4 on
  EXPECT_EQ(motion_end(v, 0.1), 4);
  EXPECT_EQ(motion_end(Eigen::MatrixXd::Ones(1, 3), 0.1), 3);
  EXPECT_EQ(motion_end(Eigen::MatrixXd::Zero(1, 3), 0.1), 0);
}

TEST(DemoComparison, SampleAtInterpolatesAndHoldsTheEnds) {
  Eigen::VectorXd t(3);
  t << 0, 1, 3;
  Eigen::MatrixXd x(1, 3);
  x << 0, 2, 6;
  Eigen::VectorXd at(5);
  at << -1, 0.5, 2, 3, 4;
  Eigen::MatrixXd expected(1, 5);
  expected << 0, 1, 4, 6, 6;
  EXPECT_TRUE(sample_at(t, x, at).isApprox(expected, 1e-15));
}

TEST(DemoComparison, RefusesMismatchedShapesAndBadRestSpeeds) {
  const Demonstration demo = timed_demo(straight(10, 0.0), 0.1);
  const Eigen::MatrixXd x3 = Eigen::MatrixXd::Zero(3, 10);
  EXPECT_THROW(compare_with_demonstration({demo.t, x3, x3}, demo, 1e-3), Error);
  const Eigen::MatrixXd x = straight(10, 0.0);
  EXPECT_THROW(compare_with_demonstration({demo.t, x, x}, demo, -1.0), Error);
  EXPECT_THROW(
      compare_with_demonstration({demo.t, x, x}, demo, std::numeric_limits<double>::infinity()),
      Error);
}

TEST(GoalReaching, DistanceSpeedAndTolerances) {
  DemoSet demos;
  demos.demos.push_back(timed_demo(straight(5, 0.0), 0.1));  // x from 0 to 4, speed 1 everywhere
  demos.demos.push_back(timed_demo(straight(5, 3.0), 0.1));  // y = 3: the box is 4 x 3
  EXPECT_NEAR(demonstrations_extent(demos), 5.0, 1e-15);
  EXPECT_NEAR(mean_peak_speed(demos), std::sqrt(2.0), 1e-15);  // velocities (1, 1)
  const GoalTolerances tol = GoalTolerances::relative_to(demos, 0.01, 0.001);
  EXPECT_NEAR(tol.distance, 0.05, 1e-15);
  EXPECT_NEAR(tol.speed, 0.001 * std::sqrt(2.0), 1e-15);

  Eigen::MatrixXd x(2, 2), v = Eigen::MatrixXd::Zero(2, 2);
  x << 0, 4.03, 0, 1.5;
  const GoalReaching near = goal_reaching(x, v, point2(4, 1.5), tol);
  EXPECT_NEAR(near.final_distance, 0.03, 1e-12);
  EXPECT_TRUE(near.reached);
  v(0, 1) = 0.01;  // still moving
  EXPECT_FALSE(goal_reaching(x, v, point2(4, 1.5), tol).reached);
  EXPECT_NEAR(goal_reaching(x, v, point2(4, 1.5), tol).final_speed, 0.01, 1e-15);
  v.setZero();
  EXPECT_FALSE(goal_reaching(x, v, point2(4, 1.6), tol).reached);  // 0.104 away
  EXPECT_THROW(goal_reaching(x, v, Eigen::VectorXd::Zero(3), tol), Error);
}

}  // namespace
}  // namespace mimic
