// Metrics M1-M3 (Sec. III-C) on hand-computed cases.
#include "core/eval/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {
namespace {

// (t, y) for t = 0..T-1.
Eigen::MatrixXd line(Eigen::Index T, double y, double step = 1.0) {
  Eigen::MatrixXd m(2, T);
  for (Eigen::Index k = 0; k < T; ++k) m.col(k) << step * static_cast<double>(k), y;
  return m;
}

TEST(Metrics, ConstantOffsetOfOneGivesM1AndM2OfOne) {
  // Offset perpendicular to the motion: every pair (i, j) is at least 1 apart, equality only
  // on the diagonal, so DTW keeps the diagonal and M2 = M1 = 1.
  const Eigen::MatrixXd reproduction = line(10, 1.0);
  const std::vector<Eigen::MatrixXd> demos = {line(10, 0.0), line(10, 2.0)};
  EXPECT_NEAR(metric_m1(reproduction, demos), 1.0, 1e-12);
  EXPECT_NEAR(metric_m2(reproduction, demos), 1.0, 1e-12);
}

TEST(Metrics, M1ResamplesADemoOfAnotherLength) {
  // 19 samples of (k/2, 0) resample to exactly (j, 0), j = 0..9.
  const std::vector<Eigen::MatrixXd> demos = {line(19, 0.0, 0.5)};
  EXPECT_NEAR(metric_m1(line(10, 1.0), demos), 1.0, 1e-12);
}

TEST(Metrics, ATimeShiftedCopyHasM2BelowM1) {
  // d_k on the unit circle, k = 0..49, angle step pi/49; the reproduction lags 5 samples:
  // r_k = d_{max(k - 5, 0)}. Chord between samples m apart: 2 sin(m pi / 98).
  const int T = 50, lag = 5;
  Eigen::MatrixXd d(2, T), r(2, T);
  for (int k = 0; k < T; ++k) {
    const double a = std::numbers::pi * k / 49.0;
    d.col(k) << std::cos(a), std::sin(a);
  }
  for (int k = 0; k < T; ++k) r.col(k) = d.col(std::max(k - lag, 0));
  const auto chord = [](int m) { return 2.0 * std::sin(m * std::numbers::pi / 98.0); };
  // M1 = (1/T) [sum_{k=1..5} chord(k) + 44 chord(5)].
  double expected_m1 = 44 * chord(lag);
  for (int k = 1; k <= lag; ++k) expected_m1 += chord(k);
  expected_m1 /= T;
  const std::vector<Eigen::MatrixXd> demos = {d};
  const double m1 = metric_m1(r, demos);
  EXPECT_NEAR(m1, expected_m1, 1e-12);
  const double m2 = metric_m2(r, demos);
  EXPECT_LT(m2, m1);
  EXPECT_GT(m2, 0.0);  // the last 5 demo samples are never reached by the reproduction
}

TEST(Metrics, M3OfACubicIsItsConstantThirdDerivative) {
  const double dt = 0.1;
  Eigen::MatrixXd x(2, 20);
  for (int k = 0; k < 20; ++k) {
    const double t = k * dt;
    x.col(k) << t * t * t, -2 * t * t * t;  // third derivatives 6 and -12
  }
  EXPECT_NEAR(metric_m3(x.topRows(1), dt), 6.0, 1e-9);
  EXPECT_NEAR(metric_m3(x, dt), 6.0 * std::sqrt(5.0), 1e-9);
}

TEST(Metrics, M3OfAStraightLineOrAParabolaIsZero) {
  const double dt = 0.01;
  Eigen::MatrixXd x(3, 30);
  for (int k = 0; k < 30; ++k) {
    const double t = k * dt;
    x.col(k) << 2 + 3 * t, -t, 0.5 * t * t;
  }
  EXPECT_NEAR(metric_m3(x, dt), 0.0, 1e-6);
}

TEST(Metrics, M3AveragesOverTheTMinus3ValidPoints) {
  // x = [0, 0, 0, 1, 0], dt = 1: third differences 1 - 0 = 1 and 0 - 3 + 0 - 0 = -3, so
  // M3 = (1 + 3) / 2 = 2 (over T - 3 = 2 points, not T = 5).
  Eigen::MatrixXd x(1, 5);
  x << 0, 0, 0, 1, 0;
  EXPECT_DOUBLE_EQ(metric_m3(x, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(metric_m3(x, 0.5), 16.0);  // 1 / dt^3 = 8
}

TEST(Metrics, MeanDemoJerkAveragesTheDemonstrations) {
  const double dt = 0.1;
  Eigen::MatrixXd cubic(1, 10), flat = Eigen::MatrixXd::Zero(1, 12);
  for (int k = 0; k < 10; ++k) cubic(0, k) = std::pow(k * dt, 3);
  EXPECT_NEAR(mean_demo_jerk({cubic, flat}, dt), 3.0, 1e-9);
}

TEST(Metrics, RejectBadInputs) {
  const Eigen::MatrixXd r = line(10, 0.0);
  EXPECT_THROW(metric_m1(r, {}), Error);
  EXPECT_THROW(metric_m2(r, {Eigen::MatrixXd::Zero(3, 10)}), Error);
  EXPECT_THROW(metric_m1(Eigen::MatrixXd(2, 0), {r}), Error);
  EXPECT_THROW(metric_m3(Eigen::MatrixXd::Zero(2, 3), 0.1), Error);
  EXPECT_THROW(metric_m3(r, 0.0), Error);
  EXPECT_THROW(mean_demo_jerk({}, 0.1), Error);
}

}  // namespace
}  // namespace mimic
