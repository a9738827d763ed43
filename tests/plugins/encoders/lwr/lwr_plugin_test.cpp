// The lwr encoder (locally weighted regression, Sec. III-B), loaded through the loader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>

#include "encoder_checks.hpp"
#include "vite_evaluation.hpp"

namespace {

using mimic::test::StepBuffers;
using mimic::test::vite;

}  // namespace

TEST(LwrPlugin, IsExactOnLinearData) {
  // Scattered 2-D positions whose velocities are an affine function of them: a local linear
  // regression reproduces an affine map exactly, whatever the kernel width.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix2d A;
  A << -1.0, 2.0, 0.5, -3.0;
  const Eigen::Vector2d b(0.3, -0.7);
  mimic::DemoSet set;
  for (int m = 0; m < 2; ++m) {
    mimic::Demonstration d;
    d.t = Eigen::VectorXd::LinSpaced(150, 0.0, 1.49);
    d.position.resize(2, 150);
    for (int k = 0; k < 150; ++k) d.position.col(k) << u(rng), u(rng);
    d.velocity = (A * d.position).colwise() + b;
    set.demos.push_back(d);
  }
  for (const char* width : {"0.2", "1.0", "\"fit\""}) {
    SCOPED_TRACE(width);
    auto enc = mimic::test::make_encoder("lwr", std::string("ridge = 0.0\nbandwidth = ") + width);
    enc.fit(set);
    enc.reset(Eigen::Vector2d::Zero(), Eigen::VectorXd(), 0.01);
    StepBuffers s(2, 1);
    for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.1, 0.2), Eigen::Vector2d(-0.5, 0.7)}) {
      s.x = x;
      ASSERT_EQ(enc.step(s.now, 0.01, s.target, s.err), MIMIC_OK) << s.err.message;
      EXPECT_LT((s.v_hat - (A * x + b)).norm(), 1e-8);
      EXPECT_LT((s.x_hat - x).norm(), 0.5);  // the kernel-weighted mean of nearby samples
    }
  }
}

// The width fit is long work: it reports every Ceres iteration and its result through the
// host's progress log.
TEST(LwrPlugin, BandwidthFitReportsItsProgress) {
  auto enc = mimic::test::make_encoder("lwr", "bandwidth = \"fit\"");
  std::vector<std::string> stages;
  enc.fit(vite(3), [&](const char* stage, int64_t, int64_t, double) { stages.push_back(stage); });
  ASSERT_GE(stages.size(), 2u);
  EXPECT_NE(stages.front().find("Ceres iteration"), std::string::npos) << stages.front();
  EXPECT_NE(stages.back().find("bandwidth fit done"), std::string::npos) << stages.back();
}

TEST(LwrPlugin, FittedBandwidthLowersTheHeldOutError) {
  for (const char* cv : {"leave_one_demo_out", "leave_one_out"}) {
    SCOPED_TRACE(cv);
    auto enc = mimic::test::make_encoder(
        "lwr", std::string("bandwidth = \"fit\"\nbandwidth_init = 2.0\ncross_validation = \"") +
                   cv + "\"");
    enc.fit(vite(3));
    const auto j = nlohmann::json::parse(enc.inspect());
    const auto& fit = j["bandwidth_fit"];
    std::printf("%s: held-out error %.3f -> %.3f in %d iterations\n", cv,
                fit["initial_error"].get<double>(), fit["final_error"].get<double>(),
                fit["iterations"].get<int>());
    EXPECT_TRUE(fit["fitted"].get<bool>());
    // Held out by demonstration, the error cannot fall below the demonstrations' own
    // differences (about one velocity deviation on VITE data), so it only has to fall;
    // sample by sample the neighbours predict far better once the kernel narrows.
    EXPECT_LT(fit["final_error"].get<double>(), fit["initial_error"].get<double>());
    if (std::string(cv) == "leave_one_out") {
      EXPECT_LT(fit["final_error"].get<double>(), 0.5 * fit["initial_error"].get<double>());
    }
  }
}

TEST(LwrPlugin, FarFromTheDataStaysFiniteWithTheNearestSamples) {
  auto enc = mimic::test::make_encoder("lwr", "bandwidth = 0.3");
  const auto demos = vite(2);
  enc.fit(demos);
  enc.reset(Eigen::Vector2d::Zero(), Eigen::VectorXd(), 0.003);
  StepBuffers s(2, 1);
  for (const double far : {5.0, 1e3, 1e8}) {
    s.x << far, -far;
    ASSERT_EQ(enc.step(s.now, 0.003, s.target, s.err), MIMIC_OK) << s.err.message;
    EXPECT_TRUE(s.x_hat.allFinite() && s.v_hat.allFinite());
    EXPECT_LT(s.target.log_likelihood, s.target.log_likelihood_min);  // outside W: κP saturates
  }
}

TEST(LwrPlugin, StepAllocatesNothing) {
  mimic::test::expect_step_allocates_nothing("lwr", "bandwidth = 0.3");
}

TEST(LwrPlugin, ModelFileRoundTripsAndReproducesBitForBit) {
  mimic::test::expect_model_round_trip("lwr", "bandwidth = 0.3");
}

TEST(LwrPlugin, BadModelFilesAreClearErrors) {
  mimic::test::expect_bad_model_files_rejected("lwr", "bandwidth = 0.3");
}

TEST(LwrPlugin, BadConfigurationsAreClearErrors) {
  using mimic::test::creation_error;
  EXPECT_NE(creation_error("lwr", "bandwidth = -0.5").find("bandwidth"), std::string::npos);
  EXPECT_NE(creation_error("lwr", "bandwidth = \"wide\"").find("bandwidth"), std::string::npos);
  EXPECT_NE(creation_error("lwr", "cross_validation = \"k_fold\"").find("cross_validation"),
            std::string::npos);
  EXPECT_NE(creation_error("lwr", "ridge = -1.0").find("ridge"), std::string::npos);
}

// Sec. III, Fig. 5 setting: D = 2 and 7, the adaptive PD controller, seeds 1-8. Thresholds
// relative to the demonstrations' spread as for hmm: median at most 2, no attempt above 4.
// Measured (M1 median / worst): D = 2 1.21 / 2.83, D = 7 0.74 / 0.87.
TEST(LwrPlugin, ReproductionsFollowTheDemonstrationsIn2D) {
  mimic::test::ViteCase c;
  c.encoder = "lwr";
  c.dims = 2;
  mimic::test::expect_vite_thresholds(c, 2.0, 4.0);
}

TEST(LwrPlugin, ReproductionsFollowTheDemonstrationsIn7D) {
  mimic::test::ViteCase c;
  c.encoder = "lwr";
  c.dims = 7;
  mimic::test::expect_vite_thresholds(c, 2.0, 4.0);
}
