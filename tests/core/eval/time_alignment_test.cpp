// DTW alignment of demonstrations (the first step of TGMR, Sec. III-B).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/common/error.hpp"
#include "core/eval/time_alignment.hpp"
#include "core/signal/resample.hpp"

namespace {

/// x(u) = [cos(π u), sin(2π u)] for u in [0, 1], sampled at u = warp(k / (T - 1)), 0.01 s apart.
mimic::Demonstration warped_copy(int T, double (*warp)(double)) {
  mimic::Demonstration d;
  d.t = Eigen::VectorXd::LinSpaced(T, 0.0, 0.01 * (T - 1));
  d.position.resize(2, T);
  for (int k = 0; k < T; ++k) {
    const double u = warp(static_cast<double>(k) / (T - 1));
    d.position.col(k) << std::cos(std::numbers::pi * u), std::sin(2 * std::numbers::pi * u);
  }
  d.velocity = Eigen::MatrixXd::Zero(2, T);
  return d;
}

double identity(double u) { return u; }
double slow_start(double u) { return u * u; }
double fast_start(double u) { return std::sqrt(u); }

}  // namespace

TEST(TimeAlignment, MedoidIsTheDemonstrationBetweenTheOthers) {
  mimic::DemoSet set;
  set.demos = {warped_copy(100, slow_start), warped_copy(100, identity),
               warped_copy(100, fast_start)};
  EXPECT_EQ(mimic::medoid_demonstration(set), 1);
}

TEST(TimeAlignment, WarpedCopiesOfOnePathLandOnTheReferenceTimeline) {
  // Three time warps (and lengths) of one path: after alignment, every copy is close to the
  // unwarped path sample by sample on the reference's time axis.
  mimic::DemoSet set;
  set.demos = {warped_copy(150, slow_start), warped_copy(120, identity),
               warped_copy(90, fast_start)};
  const auto a = mimic::align_demonstrations(set);
  EXPECT_EQ(a.reference, 1);
  const auto& reference = set.demos[1];
  ASSERT_EQ(a.aligned.size(), 3u);
  for (std::size_t m = 0; m < 3; ++m) {
    const auto& d = a.aligned.demos[m];
    ASSERT_EQ(d.length(), reference.length());
    EXPECT_EQ(d.t, reference.t);
    // Mean distance to the unwarped path at the same time, aligned and merely resampled to the
    // same length (which keeps each copy's own timing): DTW removes most of the timing error.
    // The square-root warp rushes through its first samples, so its chords cut the curve
    // there (its worst sample is 0.2 off); the mean stays small.
    const double aligned = (d.position - reference.position).colwise().norm().mean();
    const double resampled =
        (mimic::resample_linear(set.demos[m].position, reference.length()) - reference.position)
            .colwise()
            .norm()
            .mean();
    std::printf("demonstration %zu: aligned %.4f, resampled %.4f\n", m + 1, aligned, resampled);
    EXPECT_LT(aligned, 0.03);
    if (m != 1) {
      EXPECT_LT(aligned, 0.2 * resampled);
    }
    // Velocities are those of the aligned motion on the reference time axis.
    EXPECT_TRUE(d.velocity.allFinite());
    EXPECT_GT(d.velocity.norm(), 0.0);
  }
}

TEST(TimeAlignment, BadInputIsAnError) {
  EXPECT_THROW(mimic::align_demonstrations(mimic::DemoSet{}), mimic::Error);
  mimic::DemoSet one;
  one.demos = {warped_copy(1, identity)};
  EXPECT_THROW(mimic::align_demonstrations(one), mimic::Error);
  mimic::DemoSet ok;
  ok.demos = {warped_copy(10, identity)};
  EXPECT_THROW(mimic::align_demonstrations(ok, {0, 5}), mimic::Error);
}
