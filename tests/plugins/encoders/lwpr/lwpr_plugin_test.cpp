// The lwpr encoder (LWPR of ẋ on x, Sec. III-B), loaded through the loader. The algorithm
// itself (the cross function, creation and pruning of receptive fields) is tested in
// tests/core/math/lwpr_test.cpp.
#include <gtest/gtest.h>

#include <tuple>

#include "log_capture.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "encoder_checks.hpp"
#include "vite_evaluation.hpp"

namespace {

using mimic::test::StepBuffers;
using mimic::test::vite;

}  // namespace

TEST(LwprPlugin, MatchesTheTargetNumberOfReceptiveFieldsAsThePaperDid) {
  for (const int K : {4, 8}) {
    auto enc = mimic::test::make_encoder("lwpr", "num_receptive_fields = " + std::to_string(K));
    enc.fit(vite(3));
    EXPECT_EQ(enc.info().num_components, K);
    const auto j = nlohmann::json::parse(enc.inspect());
    EXPECT_GT(j["fit"]["w_gen"].get<double>(), 0.0);
    EXPECT_EQ(j["fit"]["nmse"].size(), 10u);  // ten passes, the paper's setting
  }
}

// A field count no w_gen gives is said, not silently replaced: the fit reports (through the
// host's progress log) whether num_receptive_fields was matched, and the search's progress.
TEST(LwprPlugin, SaysWhetherTheFieldCountWasMatched) {
  // The search reports progress; the verdict goes into the host's log (mimic_host.log).
  auto fit = [](int K) {
    auto enc = mimic::test::make_encoder("lwpr", "num_receptive_fields = " + std::to_string(K));
    std::vector<std::string> stages;
    mimic::test::LogCapture log;
    enc.fit(vite(3), [&](const char* stage, int64_t, int64_t, double) { stages.push_back(stage); });
    return std::make_tuple(stages, log.last_with("num_receptive_fields"),
                           enc.info().num_components);
  };
  const auto [stages4, said4, got4] = fit(4);
  ASSERT_FALSE(stages4.empty());
  EXPECT_EQ(got4, 4);
  EXPECT_NE(said4.find("info: lwpr: num_receptive_fields = 4 matched"), std::string::npos) << said4;
  EXPECT_NE(stages4.front().find("w_gen search"), std::string::npos) << stages4.front();
  const auto [stages1, said1, got1] = fit(1);  // two outputs of VITE-3 keep more than one field
  EXPECT_EQ(said1.find("warning: lwpr:") != std::string::npos &&
                said1.find("cannot be matched") != std::string::npos,
            got1 != 1)
      << said1;
  EXPECT_EQ(said1.find("= 1 matched") != std::string::npos, got1 == 1) << said1;
}

TEST(LwprPlugin, StepGivesVelocityPositionAndLikelihood) {
  auto enc = mimic::test::make_encoder("lwpr", "num_receptive_fields = 4");
  const auto demos = vite(2);
  enc.fit(demos);
  enc.reset(demos.demos[0].position.col(0), Eigen::VectorXd(), 0.003);
  StepBuffers b(2, 4);
  b.x = demos.demos[0].position.col(10);
  ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
  EXPECT_EQ(b.target.valid,
            MIMIC_TARGET_POSITION | MIMIC_TARGET_VELOCITY | MIMIC_TARGET_LOG_LIKELIHOOD);
  EXPECT_LE(b.target.log_likelihood, b.target.log_likelihood_max);
  EXPECT_LT(b.target.log_likelihood_min, b.target.log_likelihood_max);
  // The desired velocity points the way the demonstration went from there.
  const Eigen::Vector2d ahead = demos.demos[0].position.col(30) - demos.demos[0].position.col(10);
  EXPECT_GT(b.v_hat.dot(ahead), 0.0);
  // Far away: finite, with the lowest likelihood.
  b.x << 1e6, -1e6;
  ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
  EXPECT_TRUE(b.x_hat.allFinite() && b.v_hat.allFinite());
  EXPECT_LT(b.target.log_likelihood, b.target.log_likelihood_min);
}

TEST(LwprPlugin, StepAllocatesNothing) {
  mimic::test::expect_step_allocates_nothing("lwpr", "num_receptive_fields = 4");
}

TEST(LwprPlugin, ModelFileRoundTripsAndReproducesBitForBit) {
  mimic::test::expect_model_round_trip("lwpr", "num_receptive_fields = 4");
}

TEST(LwprPlugin, BadModelFilesAreClearErrors) {
  mimic::test::expect_bad_model_files_rejected("lwpr", "");
}

// Issue 14: a receptive field whose distance metric is not positive definite loaded without
// complaint (its weights then grow without bound away from the centre). Refused, in a file whose
// checksum is right.
TEST(LwprPlugin, AModelWhoseMetricIsNotPositiveDefiniteIsRefused) {
  auto fitted = mimic::test::make_encoder("lwpr", "");
  fitted.fit(mimic::test::vite(2));
  auto file = nlohmann::json::parse(fitted.save());
  auto& D = file["model"]["lwpr"]["outputs"][0]["fields"][0]["D"];
  ASSERT_TRUE(D.is_array()) << file["model"]["lwpr"].dump().substr(0, 300);
  D[0][0] = -D[0][0].get<double>();
  file["checksum"] = mimic::sdk::model_checksum(file["model"]);
  auto loaded = mimic::test::make_encoder("lwpr", "");
  try {
    loaded.load(file.dump());
    FAIL() << "a metric that is not positive definite was loaded";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("distance metric D is not symmetric positive definite"),
              std::string::npos)
        << e.what();
  }
}

TEST(LwprPlugin, BadConfigurationsAreClearErrors) {
  using mimic::test::creation_error;
  EXPECT_NE(creation_error("lwpr", "w_gen = 1.5").find("w_gen"), std::string::npos);
  EXPECT_NE(creation_error("lwpr", "passes = 0").find("passes"), std::string::npos);
  EXPECT_NE(creation_error("lwpr", "penalty = -1.0").find("penalty"), std::string::npos);
  EXPECT_NE(creation_error("lwpr", "num_receptive_fields = -2").find("num_receptive_fields"),
            std::string::npos);
}

// Sec. III, Fig. 5 setting: D = 7, K = 4 receptive fields per velocity dimension, the adaptive PD
// controller, seeds 1-8. Thresholds relative to the demonstrations' spread as for hmm: median at
// most 3, no attempt above 4 (the paper finds LWPR "a bit worse" than the others). Measured: M1
// median 1.9, worst 2.7; M2 2.0 / 2.8.
TEST(LwprPlugin, ReproductionsFollowTheDemonstrationsIn7D) {
  mimic::test::ViteCase c;
  c.encoder = "lwpr";
  c.encoder_config = "num_receptive_fields = 4";
  c.dims = 7;
  mimic::test::expect_vite_thresholds(c, 3.0, 4.0);
}
