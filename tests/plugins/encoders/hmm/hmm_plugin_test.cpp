// The hmm encoder, loaded through the loader: fit, real-time step, model files.
#include <gtest/gtest.h>

#include "log_capture.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <nlohmann/json.hpp>

#include "allocation_counter.hpp"
#include "core/common/error.hpp"
#include "core/data/vite.hpp"
#include "core/runtime/handles.hpp"
#include "core/sdk/model_file.hpp"
#include "encoder_checks.hpp"
#include "json_eigen.hpp"
#include "plugins.hpp"

namespace {

using mimic::test::StepBuffers;
using mimic::test::vite;

mimic::EncoderHandle make(const std::string& config = "num_states = 4") {
  return mimic::test::make_encoder("hmm", config);
}

}  // namespace

TEST(HmmPlugin, FitsAndStepsGivingEveryOutput) {
  auto enc = make();
  const auto demos = vite(2);
  enc.fit(demos);
  const auto info = enc.info();
  EXPECT_EQ(info.dim, 2);
  EXPECT_EQ(info.num_components, 4);
  enc.reset(demos.demos[0].position.col(0), demos.demos[0].velocity.col(0), 0.003);
  StepBuffers b(2, 4);
  b.x = demos.demos[0].position.col(0);
  b.v.setZero();
  ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
  const uint32_t all = MIMIC_TARGET_POSITION | MIMIC_TARGET_VELOCITY |
                       MIMIC_TARGET_POSITION_COVARIANCE | MIMIC_TARGET_VELOCITY_COVARIANCE |
                       MIMIC_TARGET_LOG_LIKELIHOOD | MIMIC_TARGET_WEIGHTS;
  EXPECT_EQ(b.target.valid, all);
  EXPECT_EQ(b.target.num_weights, 4);
  double sum = 0;
  for (double w : b.h) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_LE(b.target.log_likelihood, b.target.log_likelihood_max);
  EXPECT_LT(b.target.log_likelihood_min, b.target.log_likelihood_max);
  // The desired velocity at the start points the way the demonstration went.
  const Eigen::Vector2d demo_direction =
      demos.demos[0].position.col(20) - demos.demos[0].position.col(0);
  EXPECT_GT(b.v_hat.dot(demo_direction), 0.0);
}

TEST(HmmPlugin, StepFarFromEveryStateStaysFiniteAndNormalised) {
  auto enc = make();
  enc.fit(vite(2));
  enc.reset(Eigen::Vector2d(0.5, 0.5), Eigen::VectorXd(), 0.003);
  StepBuffers b(2, 4);
  for (double far : {0.5, 50.0, 1e4, 1e8}) {
    b.x << far, -far;
    ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
    EXPECT_TRUE(b.x_hat.allFinite() && b.v_hat.allFinite()) << far;
    double sum = 0;
    for (double w : b.h) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-9) << far;
    EXPECT_TRUE(std::isfinite(b.target.log_likelihood));
  }
}

TEST(HmmPlugin, StepAllocatesNothing) {
  for (const char* config : {"num_states = 4", "num_states = 3\nweights = \"spatial\"",
                             "target_position = \"gmr_on_velocity\"\nlikelihood = \"mixture\""})
    mimic::test::expect_step_allocates_nothing("hmm", config);
}

TEST(HmmPlugin, ModelFileRoundTripsAndReproducesBitForBit) {
  mimic::test::expect_model_round_trip("hmm", "num_states = 4");
}

TEST(HmmPlugin, BadModelFilesAreClearErrors) {
  mimic::test::expect_bad_model_files_rejected("hmm", "num_states = 4");
}

// Version 3's record of the held-out regression: a damaged one is refused, naming the key; a
// version-2 file (EM's states, from before state_regression and state_bound) is refused by
// version, to be refitted, rather than read with today's state_bound.
TEST(HmmPlugin, AModelFilesStateRegressionRecordIsChecked) {
  auto fitted = make();
  fitted.fit(vite(2));
  const auto original = nlohmann::json::parse(fitted.save());
  auto error_of = [](nlohmann::json file) -> std::string {  // re-signed: only the content differs
    file["checksum"] = mimic::sdk::model_checksum(file["model"]);
    auto enc = make();
    try {
      enc.load(file.dump());
    } catch (const mimic::Error& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of(original), "");
  auto j = original;
  j["model"].erase("state_regression");
  EXPECT_NE(error_of(j).find("no \"state_regression\""), std::string::npos) << error_of(j);
  j = original;
  j["model"]["state_regression"]["refitted"].push_back(false);
  EXPECT_NE(error_of(j).find("state_regression.refitted must be an array of 4"), std::string::npos)
      << error_of(j);
  j = original;
  j["model"]["state_regression"]["refitted"][0] = 1;
  EXPECT_NE(error_of(j).find("must hold booleans"), std::string::npos) << error_of(j);
  j = original;
  j["model"]["state_regression"]["ridge_of_em"][1] = -1.0;
  EXPECT_NE(error_of(j).find("ridge_of_em must be >= 0"), std::string::npos) << error_of(j);
  // Δt_d, forward_time's step: the demonstrations' median sample interval; a file written before
  // it was recorded reads their mean interval and loads.
  EXPECT_NEAR(original["model"]["end"]["sample_interval"].get<double>(), 0.003, 1e-12);
  j = original;
  j["model"]["end"].erase("sample_interval");
  EXPECT_EQ(error_of(j), "");
  {  // and saves it again: Σ_m (t_T - t_1) / Σ_m (T_m - 1), 0.003 s on VITE data
    j["checksum"] = mimic::sdk::model_checksum(j["model"]);
    auto old = make();
    old.load(j.dump());
    EXPECT_NEAR(nlohmann::json::parse(old.save())["model"]["end"]["sample_interval"].get<double>(),
                0.003, 1e-12);
  }
  for (const nlohmann::json& bad : {nlohmann::json(-0.003), nlohmann::json(0.0),
                                    nlohmann::json("3 ms"), nlohmann::json(1e300)}) {
    j = original;
    j["model"]["end"]["sample_interval"] = bad;
    EXPECT_NE(error_of(j).find(
                  "end.sample_interval must be a number in (0, end.mean_duration · end.num_demos]"),
              std::string::npos)
        << error_of(j);
  }
  j = original;
  j["version"] = 2;
  j["model"].erase("state_regression");
  EXPECT_NE(error_of(j).find("is version 2, this build reads mimic.hmm version 3: refit it"),
            std::string::npos)
      << error_of(j);
  j["version"] = 4;  // from a newer build
  EXPECT_NE(error_of(j).find("is version 4, this build reads mimic.hmm version 3: it was written "
                             "by a newer mimic"),
            std::string::npos)
      << error_of(j);
}

TEST(HmmPlugin, BadUseAndBadConfigurationAreClearErrors) {
  auto enc = make();
  EXPECT_THROW(enc.reset(Eigen::Vector2d::Zero(), Eigen::VectorXd(), 0.01),
               mimic::Error);  // before fit
  EXPECT_THROW(enc.info(), mimic::Error);
  StepBuffers b(2, 4);
  EXPECT_EQ(enc.step(b.now, 0.01, b.target, b.err), MIMIC_E_STATE);
  EXPECT_THROW(make("num_states = \"several\""), mimic::Error);
  EXPECT_THROW(make("num_states = 0"), mimic::Error);
  EXPECT_THROW(make("weights = \"temporal\""), mimic::Error);
  EXPECT_THROW(make("bic_range = [5, 2]"), mimic::Error);
  // More states than samples.
  mimic::DemoSet tiny;
  mimic::Demonstration d;
  d.t = Eigen::Vector3d(0, 1, 2);
  d.position = Eigen::MatrixXd::Random(2, 3);
  d.velocity = Eigen::MatrixXd::Random(2, 3);
  tiny.demos.push_back(d);
  auto big = make("num_states = 10");
  EXPECT_THROW(big.fit(tiny), mimic::Error);
}

TEST(HmmPlugin, BicSelectsAndReportsItsCurve) {
  auto enc = make("num_states = \"bic\"\nbic_range = [2, 5]");
  enc.fit(vite(2));
  const auto j = nlohmann::json::parse(enc.inspect());
  ASSERT_EQ(j["bic"].size(), 4u);
  double best = 1e300;
  int best_k = 0;
  for (const auto& p : j["bic"])
    if (p["bic"].get<double>() < best) {
      best = p["bic"].get<double>();
      best_k = p["num_states"].get<int>();
    }
  EXPECT_EQ(enc.info().num_components, best_k);
}

// bic_range = "auto" scales with the demonstrations: [2, T̄ / 25] within [8, 30]; a K at the top
// of the range is said (the range may be too narrow) in the model and through the progress log.
TEST(HmmPlugin, BicRangeScalesWithTheDataAndSaysWhenItChoseItsTop) {
  auto enc = make("num_states = \"bic\"");
  std::string last;
  {
    mimic::test::LogCapture log;
    enc.fit(vite(2));
    last = log.last_with("chose K");
  }
  const auto j = nlohmann::json::parse(enc.inspect());
  ASSERT_EQ(j["bic"].size(), 7u);  // 201 samples per demonstration: [2, 8]
  EXPECT_EQ(j["bic"].back()["num_states"], 8);
  EXPECT_NE(last.find("chose K = " + std::to_string(enc.info().num_components) + " of [2, 8]"),
            std::string::npos)
      << last;
  const bool top = enc.info().num_components == 8;
  EXPECT_EQ(j["bic_at_range_top"].get<bool>(), top);
  EXPECT_EQ(last.find("warning: hmm:") != std::string::npos &&
                last.find("too narrow") != std::string::npos,
            top)
      << last;
  // A narrow range whose top wins says so.
  auto narrow = make("num_states = \"bic\"\nbic_range = [1, 2]");
  {
    mimic::test::LogCapture log;
    narrow.fit(vite(2));
    last = log.last_with("chose K");
  }
  EXPECT_EQ(last.find("too narrow") != std::string::npos, narrow.info().num_components == 2)
      << last;
  // Longer demonstrations, a wider range: 8 keypoints give 401 samples each, [2, 16].
  mimic::ViteOptions o;
  o.dims = 2;
  o.keypoints = 8;
  auto longer = make("num_states = \"bic\"");
  longer.fit(mimic::generate_vite(o));
  EXPECT_EQ(nlohmann::json::parse(longer.inspect())["bic"].size(), 15u);
}

// The counter sees allocations made inside the plugin (so a zero above means something).
TEST(HmmPlugin, AllocationCounterSeesThePluginsAllocations) {
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  auto enc = make();
  const auto demos = vite(2);
  mimic::test::AllocationCounter counter;
  enc.fit(demos);  // Eigen matrices inside the .so
  EXPECT_GT(counter.count(), 0);
}

namespace {

using mimic::test::json_matrix;
using mimic::test::json_vector;

/// How many of the inspected states are terminal; each terminal state's linear system of Eq. (2)
/// must have its equilibrium at the goal with a contracting symmetric part.
int expect_terminal_states_anchored(const std::string& config) {
  auto enc = make(config);
  enc.fit(vite(2));
  const auto j = nlohmann::json::parse(enc.inspect());
  const Eigen::VectorXd goal = json_vector(j["goal"]);
  const Eigen::Index D = goal.size();
  int terminal = 0;
  for (const auto& g : j["gaussians"]) {
    if (!g["terminal"].get<bool>()) continue;
    ++terminal;
    const Eigen::VectorXd mu = json_vector(g["mean"]);
    const Eigen::MatrixXd S = json_matrix(g["covariance"]);
    const Eigen::MatrixXd A =
        S.topLeftCorner(D, D).ldlt().solve(S.topRightCorner(D, D)).transpose();  // Σ^ẋx (Σ^x)⁻¹
    const Eigen::VectorXd b = mu.tail(D) - A * mu.head(D);
    EXPECT_LT((A * goal + b).norm(), 1e-9 * (1 + b.norm())) << config;  // ẋ̂(g) = 0
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> sym(0.5 * (A + A.transpose()));
    EXPECT_LT(sym.eigenvalues().maxCoeff(), 0.0) << config;
  }
  return terminal;
}

}  // namespace

// convergence = "terminal": the state in which the demonstrations end (the last of a left-right
// model) has ẋ̂ = A*(x - g), zero at the goal, contracting; "all_states" anchors every state;
// "none" and "lyapunov" none (the latter corrects ẋ̂ online instead).
TEST(HmmPlugin, TerminalStatesHaveTheirEquilibriumAtTheGoal) {
  EXPECT_EQ(expect_terminal_states_anchored("num_states = 4"), 1);
  EXPECT_EQ(expect_terminal_states_anchored("num_states = 4\nconvergence = \"all_states\""), 4);
  EXPECT_EQ(expect_terminal_states_anchored("num_states = 4\nconvergence = \"none\""), 0);
  EXPECT_EQ(expect_terminal_states_anchored("num_states = 4\nconvergence = \"lyapunov\""), 0);
}

// At the goal, in the terminal state, the target is the goal itself at zero velocity: an
// equilibrium of the extended model (Eq. 3) whatever κP. The forward variable is driven into
// the last state by stepping at the goal for longer than the demonstrations lasted.
TEST(HmmPlugin, TheGoalIsAnEquilibriumOfTheTarget) {
  auto enc = make();
  const auto demos = vite(2);
  enc.fit(demos);
  const Eigen::VectorXd goal = json_vector(nlohmann::json::parse(enc.inspect())["goal"]);
  enc.reset(goal, Eigen::VectorXd(), 0.003);
  StepBuffers b(2, 4);
  b.x = goal;
  b.v.setZero();
  for (int t = 0; t < 2000; ++t) ASSERT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_OK);
  EXPECT_GT(b.h[3], 0.999);  // the last state
  EXPECT_LT(b.v_hat.norm(), 1e-9);
  EXPECT_LT((b.x_hat - goal).norm(), 1e-9);
}

// forward_time = "seconds" (the default): a_ij and β are per demonstrated sample interval Δt_d,
// so the forward variable moves at the demonstrations' pace whatever the control period. Played
// back along demonstration 1 (its positions, linearly interpolated) at Δt_d and at Δt_d / 4,
// the weights at the same instants differ by the discretisation only; with "update" (a_ij and
// N(x)^β once per step) the quarter-period run applies four times the transitions' steps and
// four times the evidence per second. Measured on 2-D VITE data (K = 4), the largest L1 gap
// between the two runs' weights over the motion (of at most 2): geometric 0.027 in seconds
// against 1.19 per update, demonstrated 0.024 against 0.99, semi_markov 0.011 against 0.48 (its
// durations' survival was in seconds already; its β was not).
TEST(HmmPlugin, TheForwardVariableKeepsTheDemonstrationsPaceAtAnyControlRate) {
  const auto demos = vite(2);
  const auto& d = demos.demos.front();
  const double dt = d.t(1) - d.t(0);
  auto gap = [&](const std::string& config) {
    auto enc = make("num_states = 4\n" + config);
    enc.fit(demos);
    auto weights_along = [&](int substeps) {
      enc.reset(d.position.col(0), Eigen::VectorXd(), dt / substeps);
      StepBuffers b(2, 4);
      b.v.setZero();
      std::vector<Eigen::Vector4d> at_samples;
      for (Eigen::Index k = 0; k + 1 < d.length(); ++k)
        for (int s = 0; s < substeps; ++s) {
          const double f = static_cast<double>(s) / substeps;
          b.x = (1 - f) * d.position.col(k) + f * d.position.col(k + 1);
          EXPECT_EQ(enc.step(b.now, dt / substeps, b.target, b.err), MIMIC_OK) << b.err.message;
          if (s == 0) at_samples.push_back(Eigen::Map<Eigen::Vector4d>(b.h.data()));
        }
      return at_samples;
    };
    const auto full = weights_along(1), quarter = weights_along(4);
    // The initial step h_1 ∝ Π_i N(x_1)^β spans no interval: the same at either rate.
    EXPECT_LT((full.front() - quarter.front()).lpNorm<1>(), 1e-12) << config;
    double worst = 0;
    for (std::size_t k = 0; k < full.size(); ++k)
      worst = std::max(worst, (full[k] - quarter[k]).lpNorm<1>());
    return worst;
  };
  for (const std::string duration : {"geometric", "demonstrated", "semi_markov"}) {
    const double seconds = gap("duration = \"" + duration + "\"");
    const double update = gap("duration = \"" + duration + "\"\nforward_time = \"update\"");
    std::printf("%s: largest L1 gap %.4f in seconds, %.4f per update\n", duration.c_str(), seconds,
                update);
    EXPECT_LT(seconds, 0.1) << duration;  // 5 % of the weights' L1 range
    EXPECT_GT(update, 5 * seconds) << duration;
  }
}

// A terminal_rate whose goal-anchored field is faster than a step of dt can follow (|1 + dt λ|
// >= 1 for a pole of A*) is one error naming the key, at the first step, not a divergence to
// "not finite" (measured on the default pipeline before the check: terminal_rate 300 reached the
// goal, 400 and 500 left every rollout off it, 600 and 900 diverged to M1 of 10¹⁶ and 10⁴⁰). The
// same model steps at a shorter dt.
TEST(HmmPlugin, ATerminalRateTooFastForTheStepIsAnErrorNamingIt) {
  auto enc = make("num_states = 4\nterminal_rate = 1000");
  const auto demos = vite(2);
  enc.fit(demos);
  StepBuffers b(2, 4);
  b.x = demos.demos[0].position.col(0);
  b.v.setZero();
  enc.reset(b.x, b.v, 0.003);
  EXPECT_EQ(enc.step(b.now, 0.003, b.target, b.err), MIMIC_E_ARGUMENT);
  EXPECT_NE(std::string(b.err.message).find("encoder.terminal_rate"), std::string::npos)
      << b.err.message;
  enc.reset(b.x, b.v, 1e-5);
  EXPECT_EQ(enc.step(b.now, 1e-5, b.target, b.err), MIMIC_OK) << b.err.message;

  auto fine = make("num_states = 4\nterminal_rate = 4");
  fine.fit(demos);
  fine.reset(b.x, b.v, 0.003);
  EXPECT_EQ(fine.step(b.now, 0.003, b.target, b.err), MIMIC_OK) << b.err.message;
}
