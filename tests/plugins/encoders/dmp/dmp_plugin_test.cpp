// The dmp encoder (Appendix B, Eq. 5), loaded through the loader, reproduced with the adaptive
// PD controller at fixed, critically damped gains and the point-mass robot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/eval/metrics.hpp"
#include "core/runtime/reproduction.hpp"
#include "core/signal/differentiation.hpp"
#include "encoder_checks.hpp"
#include "vite_evaluation.hpp"

namespace {

using mimic::test::StepBuffers;
using mimic::test::vite;

const std::string kFixedGains = "gain = \"fixed\"\nkv = 25.0\nkp = 156.25";

mimic::Attempt reproduce(const std::string& encoder_config, const mimic::DemoSet& demos,
                         int64_t steps, double dt) {
  auto encoder = mimic::test::make_encoder("dmp", encoder_config);
  mimic::ControllerHandle controller(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "adaptive_pd"),
                                     kFixedGains);
  mimic::RobotHandle robot(mimic::test::find_plugin(MIMIC_KIND_ROBOT, "point_mass"), "");
  encoder.fit(demos);
  mimic::ReproductionOptions o;
  o.dt = dt;
  o.steps = steps;
  o.starts.push_back({demos.demos[0].position.col(0), demos.demos[0].velocity.col(0), 0});
  return mimic::reproduce(encoder, controller, robot, o).front();
}

}  // namespace

TEST(DmpPlugin, ReproducesItsSingleDemonstrationAndEndsAtTheGoalAtRest) {
  // One 3-D VITE demonstration that settles (300 extra steps at the last keypoint).
  mimic::ViteOptions vo;
  vo.dims = 3;
  vo.demos = 1;
  vo.settle_steps = 300;
  const auto demos = mimic::generate_vite(vo);
  const auto& demo = demos.demos[0];
  const Eigen::Index T = demo.length();
  // Twice the demonstration's duration: the second half shows where it stays.
  const auto a = reproduce("num_basis = 20\nkv = 25.0", demos, 2 * T, vo.dt);
  const Eigen::MatrixXd first = a.position.leftCols(T);
  const double m1 = mimic::metric_m1(first, {demo.position});
  const double extent =
      (demo.position.rowwise().maxCoeff() - demo.position.rowwise().minCoeff()).norm();
  const Eigen::VectorXd goal = demo.position.col(T - 1);
  const double end_error = (a.position.col(2 * T - 1) - goal).norm();
  const double end_speed = a.velocity.col(2 * T - 1).norm();
  const double peak_speed = demo.velocity.colwise().norm().maxCoeff();
  std::printf(
      "single demo: M1 %.4f (extent %.3f), end %.2e from the goal, speed %.2e (peak %.3f)\n", m1,
      extent, end_error, end_speed, peak_speed);
  // Along time within 3 % of the motion's extent; at rest at the goal within 0.5 % of it.
  EXPECT_LT(m1, 0.03 * extent);
  EXPECT_LT(end_error, 0.005 * extent);
  EXPECT_LT(end_speed, 1e-3 * peak_speed);
}

TEST(DmpPlugin, PeriodicDmpKeepsCyclingWithoutDrift) {
  // Three periods of a 2-D cyclic motion (a figure with two harmonics, T = 1 s, 0.01 s steps).
  const double period = 1.0, dt = 0.01;
  const int per_period = 100;
  auto cycle = [&](double t) {
    const double w = 2.0 * std::numbers::pi / period;
    return Eigen::Vector2d(std::cos(w * t) + 0.3 * std::cos(2 * w * t), std::sin(w * t));
  };
  mimic::Demonstration d;
  d.t = Eigen::VectorXd::LinSpaced(3 * per_period + 1, 0.0, 3.0 * period);
  d.position.resize(2, d.t.size());
  for (Eigen::Index k = 0; k < d.t.size(); ++k) d.position.col(k) = cycle(d.t(k));
  d.velocity = mimic::central_differences(d.position, d.t);
  mimic::DemoSet demos;
  demos.demos.push_back(d);
  // Thirteen periods: the three demonstrated and ten more.
  const auto a = reproduce("mode = \"periodic\"\nperiod = 1.0\nnum_basis = 16\nkv = 25.0", demos,
                           13 * per_period, dt);
  // Per period, the RMS distance to the demonstrated cycle at the same time. The attractor is
  // periodic and the tracking is a stable (critically damped) linear system, so after the
  // start-up transient the reproduction is periodic: the error of period 13 equals that of
  // period 4 (no drift), and both stay within 5 % of the cycle's radius (1), which covers the
  // kernels' smoothing of the two harmonics.
  std::vector<double> rms;
  for (int p = 0; p < 13; ++p) {
    double s = 0;
    for (int k = 0; k < per_period; ++k) {
      const Eigen::Index n = p * per_period + k;
      s += (a.position.col(n) - cycle(a.t(n))).squaredNorm();
    }
    rms.push_back(std::sqrt(s / per_period));
  }
  std::printf("periodic: RMS error period 1 %.4f, 4 %.4f, 13 %.4f\n", rms[0], rms[3], rms[12]);
  for (int p = 3; p < 13; ++p)
    EXPECT_LT(rms[static_cast<std::size_t>(p)], 0.05) << "period " << p + 1;
  EXPECT_NEAR(rms[12], rms[3], 1e-3);
}

TEST(DmpPlugin, StepGivesTheAttractorAndZeroDesiredVelocity) {
  auto enc = mimic::test::make_encoder("dmp", "num_basis = 4");
  const auto demos = vite(2);
  enc.fit(demos);
  EXPECT_EQ(enc.info().num_components, 4);
  enc.reset(demos.demos[0].position.col(0), Eigen::VectorXd(), 0.003);
  StepBuffers b(2, 4);
  b.x = demos.demos[0].position.col(0);
  ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
  EXPECT_EQ(b.target.valid, MIMIC_TARGET_POSITION | MIMIC_TARGET_VELOCITY | MIMIC_TARGET_WEIGHTS);
  EXPECT_EQ(b.v_hat, Eigen::Vector2d::Zero());
  double sum = 0;
  for (double h : b.h) sum += h;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  // The adaptive gain needs a log-likelihood: a clear error, not a silent κP.
  mimic::ControllerHandle adaptive(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "adaptive_pd"),
                                   "kp_max = 2000.0");
  adaptive.reset(2, 0.003);
  Eigen::Vector2d acc;
  mimic_command cmd{sizeof(mimic_command), 2, acc.data(), 0.0, 0.0};
  mimic_error err{};
  EXPECT_NE(adaptive.step(b.now, b.target, 0.003, cmd, err), MIMIC_OK);
  EXPECT_NE(std::string(err.message).find("gain = \"fixed\""), std::string::npos) << err.message;
}

TEST(DmpPlugin, StepAllocatesNothing) {
  mimic::test::expect_step_allocates_nothing("dmp", "num_basis = 4");
  mimic::test::expect_step_allocates_nothing("dmp", "mode = \"periodic\"\nperiod = 0.6");
}

TEST(DmpPlugin, ModelFileRoundTripsAndReproducesBitForBit) {
  mimic::test::expect_model_round_trip("dmp", "num_basis = 4");
  mimic::test::expect_model_round_trip("dmp",
                                       "mode = \"periodic\"\nperiod = 0.6\nspacing = \"phase\"");
}

TEST(DmpPlugin, BadModelFilesAreClearErrors) {
  mimic::test::expect_bad_model_files_rejected("dmp", "num_basis = 4");
}

TEST(DmpPlugin, BadConfigurationsAreClearErrors) {
  using mimic::test::creation_error;
  EXPECT_NE(creation_error("dmp", "num_basis = 0").find("num_basis"), std::string::npos);
  EXPECT_NE(creation_error("dmp", "mode = \"periodic\"").find("period: missing"),
            std::string::npos);
  EXPECT_NE(creation_error("dmp", "width = -1.0").find("width"), std::string::npos);
  EXPECT_NE(creation_error("dmp", "kv = 0.0").find("kv"), std::string::npos);
  EXPECT_NE(creation_error("dmp", "mode = \"rhythmic\"").find("mode"), std::string::npos);
}

// Sec. III, Fig. 5 setting: D = 7, K = 4 kernels, fixed critically damped gains, seeds 1-8.
// Thresholds relative to the demonstrations' spread as for hmm: median at most 2, no attempt
// above 4. And Fig. 4's M3 claim: DMP is smoother than the demonstrations (median jerk ratio
// below 1). Measured: M1 median 0.67, worst 0.74; M2 0.63 / 0.70; M3 / the demonstrations'
// jerk, median 0.36, worst 0.49.
TEST(DmpPlugin, ReproductionsFollowTheDemonstrationsIn7DAndAreSmoother) {
  mimic::test::ViteCase c;
  c.encoder = "dmp";
  c.encoder_config = "num_basis = 4\nkv = 25.0";
  c.controller_config = kFixedGains;
  c.dims = 7;
  const auto s = mimic::test::expect_vite_thresholds(c, 2.0, 4.0);
  if (mimic::test::kViteSeeds == 8) {
    EXPECT_LT(mimic::test::ViteScores::median(s.m3), 1.0);
  }
}
