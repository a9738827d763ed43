// The tgmr encoder (time-dependent GMR, Sec. III-B), loaded through the loader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/eval/metrics.hpp"
#include "core/signal/differentiation.hpp"
#include "encoder_checks.hpp"
#include "vite_evaluation.hpp"

namespace {

using mimic::test::StepBuffers;
using mimic::test::vite;

mimic::EncoderHandle make(const std::string& config = "num_states = 4") {
  return mimic::test::make_encoder("tgmr", config);
}

/// One demonstration x(s) = [sin(π s), s², cos(2 s)], s in [0, 1], T samples 0.003 s apart.
Eigen::MatrixXd path(const Eigen::VectorXd& s) {
  Eigen::MatrixXd x(3, s.size());
  for (Eigen::Index k = 0; k < s.size(); ++k)
    x.col(k) << std::sin(std::numbers::pi * s(k)), s(k) * s(k), std::cos(2.0 * s(k));
  return x;
}

mimic::Demonstration demo_at(const Eigen::VectorXd& s) {
  mimic::Demonstration d;
  d.t = Eigen::VectorXd::LinSpaced(s.size(), 0.0, 0.003 * static_cast<double>(s.size() - 1));
  d.position = path(s);
  d.velocity = mimic::central_differences(d.position, d.t);
  return d;
}

}  // namespace

TEST(TgmrPlugin, FitsAndStepsGivingEveryOutput) {
  auto enc = make();
  const auto demos = vite(2);
  enc.fit(demos);
  EXPECT_EQ(enc.info().dim, 2);
  EXPECT_EQ(enc.info().num_components, 4);
  enc.reset(demos.demos[0].position.col(0), Eigen::VectorXd(), 0.003);
  StepBuffers b(2, 4);
  b.x = demos.demos[0].position.col(0);
  ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
  EXPECT_EQ(b.target.valid, MIMIC_TARGET_POSITION | MIMIC_TARGET_VELOCITY |
                                MIMIC_TARGET_POSITION_COVARIANCE |
                                MIMIC_TARGET_VELOCITY_COVARIANCE | MIMIC_TARGET_LOG_LIKELIHOOD |
                                MIMIC_TARGET_WEIGHTS);
  EXPECT_LE(b.target.log_likelihood, b.target.log_likelihood_max);
  EXPECT_LT(b.target.log_likelihood_min, b.target.log_likelihood_max);
  // At t = 0 the target is where the demonstrations start (VITE: within their keypoint noise).
  EXPECT_LT((b.x_hat - demos.demos[0].position.col(0)).norm(), 0.3);
  const auto j = nlohmann::json::parse(enc.inspect());
  EXPECT_EQ(j["gaussians"].size(), 4u);
  EXPECT_EQ(j["gaussians"][0]["mean"].size(), 4u);  // over [x; ẋ], t marginalised out
}

TEST(TgmrPlugin, RecoversOneDemonstrationFromTimeShiftedCopies) {
  // Three copies of one motion with different timing (a late start, a uniform pace, an early
  // finish) and lengths: aligned by DTW and encoded with time as input, the retrieval x̂(t)
  // follows the demonstrated path.
  mimic::DemoSet set;
  const auto warped = [](int T, double power) {
    Eigen::VectorXd s(T);
    for (int k = 0; k < T; ++k) s(k) = std::pow(static_cast<double>(k) / (T - 1), power);
    return s;
  };
  set.demos = {demo_at(warped(220, 1.3)), demo_at(warped(200, 1.0)), demo_at(warped(180, 0.8))};
  auto enc = make("num_states = 8");
  enc.fit(set);
  const Eigen::Index T = set.demos[1].length();  // the medoid: the uniform pace
  enc.reset(set.demos[1].position.col(0), Eigen::VectorXd(), 0.003);
  StepBuffers b(3, 8);
  Eigen::MatrixXd retrieved(3, T);
  for (Eigen::Index k = 0; k < T; ++k) {
    b.x = set.demos[1].position.col(k);
    ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
    retrieved.col(k) = b.x_hat;
  }
  const Eigen::MatrixXd truth = path(Eigen::VectorXd::LinSpaced(T, 0.0, 1.0));
  // Along time, against the uniform-pace demonstration (the path spans about 1.5), and along
  // the path (DTW), against the true curve.
  const double m1 = mimic::metric_m1(retrieved, {set.demos[1].position});
  const double m2 = mimic::metric_m2(retrieved, {truth});
  const double end = (retrieved.col(T - 1) - truth.col(T - 1)).norm();
  std::printf("time-shifted copies: M1 %.4f, M2 %.4f, end %.4f\n", m1, m2, end);
  EXPECT_LT(m1, 0.03);
  EXPECT_LT(m2, 0.02);
  EXPECT_LT(end, 0.05);
}

TEST(TgmrPlugin, TimeAdvancesWithTheStepsDtAndRestartsOnReset) {
  auto enc = make();
  const auto demos = vite(2);
  enc.fit(demos);
  StepBuffers b(2, 4);
  b.x = demos.demos[0].position.col(0);
  enc.reset(b.x, Eigen::VectorXd(), 0.003);
  ASSERT_EQ(enc.step(b.now, 0.3, b.target, b.err), MIMIC_OK);
  const Eigen::VectorXd at0 = b.x_hat;
  ASSERT_EQ(enc.step(b.now, 0.3, b.target, b.err), MIMIC_OK);  // t = 0.3 s
  const Eigen::VectorXd at03 = b.x_hat;
  EXPECT_GT((at03 - at0).norm(), 0.05);  // the target moved with time, the state did not
  enc.reset(b.x, Eigen::VectorXd(), 0.003);
  ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK);
  EXPECT_EQ(b.x_hat, at0);
}

TEST(TgmrPlugin, StepAllocatesNothing) {
  mimic::test::expect_step_allocates_nothing("tgmr", "num_states = 4");
}

TEST(TgmrPlugin, ModelFileRoundTripsAndReproducesBitForBit) {
  mimic::test::expect_model_round_trip("tgmr", "num_states = 4");
}

TEST(TgmrPlugin, BadModelFilesAreClearErrors) {
  mimic::test::expect_bad_model_files_rejected("tgmr", "num_states = 4");
}

TEST(TgmrPlugin, BadConfigurationsAreClearErrors) {
  EXPECT_NE(mimic::test::creation_error("tgmr", "num_states = 0").find("num_states"),
            std::string::npos);
  EXPECT_NE(mimic::test::creation_error("tgmr", "init = \"random\"").find("init"),
            std::string::npos);
  EXPECT_NE(
      mimic::test::creation_error("tgmr", "alignment_iterations = 0").find("alignment_iterations"),
      std::string::npos);
  auto enc = make();
  StepBuffers b(2, 4);
  EXPECT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_E_STATE);
}

// Sec. III, Fig. 5 setting: D = 7, K = 4, the adaptive PD controller, seeds 1-8. Thresholds
// relative to the demonstrations' own spread, as for hmm (hmm_vite_test.cpp): median at most 2,
// no attempt above 4 (TGMR replays a time-indexed mean of the demonstrations, so it sits among
// them). Measured: M1 median 0.95, worst 1.5; M2 0.93, worst 1.5.
TEST(TgmrPlugin, ReproductionsFollowTheDemonstrationsIn7D) {
  mimic::test::ViteCase c;
  c.encoder = "tgmr";
  c.encoder_config = "num_states = 4";
  c.dims = 7;
  mimic::test::expect_vite_thresholds(c, 2.0, 4.0);
}

// Run for three times the demonstrations' duration, tgmr holds t at the reference's duration
// (after_end = "hold"): the robot comes to rest at the demonstrations' end, within 5 % of their
// extent at below 10⁻³ extents/s, on seeds 1-8 in D = 2 and 7. With after_end = "extrapolate"
// GMR given t beyond the trained range carries the target away (on LASA 65-248 mm from the
// goal, still moving): the test shows it leaves the end on most attempts.
TEST(TgmrPlugin, RunPastItsDurationItComesToRestAtTheEnd) {
  for (int dims : {2, 7}) {
    mimic::test::ViteCase c;
    c.encoder = "tgmr";
    c.encoder_config = "num_states = 4";
    c.dims = dims;
    c.duration_factor = 3.0;
    const auto held = mimic::test::evaluate_on_vite(c, 1, 8);
    c.encoder_config += "\nafter_end = \"extrapolate\"";
    const auto extrapolated = mimic::test::evaluate_on_vite(c, 1, 8);
    int left = 0;
    for (std::size_t a = 0; a < held.end_distance.size(); ++a) {
      EXPECT_LT(held.end_distance[a], 0.05) << "D = " << dims << " attempt " << a;
      EXPECT_LT(held.end_speed[a], 1e-3) << "D = " << dims << " attempt " << a;
      left += extrapolated.end_distance[a] > 0.05;
    }
    std::printf(
        "D = %d: held ends at most %.2g of the extent away (speed %.2g /s); "
        "extrapolated: %d of %zu end farther than 5 %%\n",
        dims, mimic::test::ViteScores::max(held.end_distance),
        mimic::test::ViteScores::max(held.end_speed), left, held.end_distance.size());
    EXPECT_GT(2 * left, static_cast<int>(held.end_distance.size()));
  }
}
