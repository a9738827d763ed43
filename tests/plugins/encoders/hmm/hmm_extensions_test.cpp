// The hmm encoder's extensions through the loader: mimic.encoder.state_space/1 (the systems
// the stability analysis and the field plot read) and mimic.encoder.score/1 (recognition).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/data/mat_loader.hpp"
#include "core/math/linear_systems.hpp"
#include "encoder_checks.hpp"
#include "json_eigen.hpp"
#include "real_data_evaluation.hpp"

using mimic::test::make_encoder;
using mimic::test::vite;

namespace {

using mimic::test::json_matrix;
using mimic::test::json_vector;

double log_gaussian(const Eigen::VectorXd& x, const Eigen::VectorXd& mu, const Eigen::MatrixXd& S) {
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  const Eigen::VectorXd z = llt.matrixL().solve(x - mu);
  const double log_det = 2.0 * llt.matrixL().toDenseMatrix().diagonal().array().log().sum();
  return -0.5 * (z.squaredNorm() + log_det +
                 static_cast<double>(x.size()) * std::log(2 * std::numbers::pi));
}

}  // namespace

// log p(O | λ) by the forward algorithm equals the sum over all K^T state paths of
// π_{s1} b_{s1}(o_1) Π_t a_{s(t-1) s(t)} b_{st}(o_t).
TEST(HmmScore, EqualsBruteForceEnumerationOnATinyModel) {
  auto enc = make_encoder("hmm", "num_states = 3\ntopology = \"ergodic\"");
  const auto demos = vite(2);
  enc.fit(demos);
  const auto model = nlohmann::json::parse(enc.save())["model"];
  const Eigen::VectorXd prior = json_vector(model["prior"]);
  const Eigen::MatrixXd a = json_matrix(model["transition"]);
  std::vector<Eigen::VectorXd> mu;
  std::vector<Eigen::MatrixXd> sigma;
  for (const auto& s : model["states"]) {
    mu.push_back(json_vector(s["mean"]));
    sigma.push_back(json_matrix(s["covariance"]));
  }
  const int K = 3, T = 6;
  mimic::Demonstration trajectory = demos.demos[1];
  const Eigen::Index from = 40;  // a stretch in the middle, where every state is plausible
  trajectory.t = trajectory.t.segment(from, T).eval();
  trajectory.position = trajectory.position.middleCols(from, T).eval();
  trajectory.velocity = trajectory.velocity.middleCols(from, T).eval();
  Eigen::MatrixXd log_b(K, T);
  for (int t = 0; t < T; ++t) {
    Eigen::VectorXd o(4);
    o << trajectory.position.col(t), trajectory.velocity.col(t);
    for (int i = 0; i < K; ++i) log_b(i, t) = log_gaussian(o, mu[i], sigma[i]);
  }
  // Every path, in log space with a running maximum.
  std::vector<double> terms;
  std::vector<int> s(T, 0);
  for (int path = 0; path < std::pow(K, T); ++path) {
    int code = path;
    for (int t = 0; t < T; ++t, code /= K) s[t] = code % K;
    double l = std::log(prior(s[0])) + log_b(s[0], 0);
    for (int t = 1; t < T; ++t) l += std::log(a(s[t - 1], s[t])) + log_b(s[t], t);
    terms.push_back(l);
  }
  const double top = *std::max_element(terms.begin(), terms.end());
  double sum = 0.0;
  for (double l : terms) sum += std::exp(l - top);
  const double brute = top + std::log(sum);
  ASSERT_TRUE(std::isfinite(brute));
  const auto score = enc.score(trajectory);
  ASSERT_TRUE(score.has_value());
  EXPECT_NEAR(*score, brute, 1e-8 * std::abs(brute));
}

TEST(HmmScore, RejectsAnotherDimensionAndNonFiniteSamples) {
  auto enc = make_encoder("hmm", "");
  enc.fit(vite(2));
  EXPECT_THROW(enc.score(vite(3).demos[0]), mimic::Error);
  mimic::Demonstration d = vite(2).demos[0];
  d.position(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(enc.score(d), mimic::Error);
}

// Recognition on real handwriting: one model per letter (demonstrations 1-3), and each
// held-out demonstration (4-5) is scored under every model; the best model names the letter.
TEST(HmmScore, RecognisesHeldOutLettersAmongAllTwentyModels) {
  const auto files = mimic::test::shared_mat_files("letters");
  if (files.empty()) GTEST_SKIP() << "../shared/data/letters is absent";
  std::vector<std::unique_ptr<mimic::EncoderHandle>> models;
  std::vector<mimic::DemoSet> tests;
  for (const auto& f : files) {
    mimic::MatOptions train, test;
    train.demos = {1, 2, 3};
    test.demos = {4, 5};
    models.push_back(std::make_unique<mimic::EncoderHandle>(
        mimic::test::find_plugin(MIMIC_KIND_ENCODER, "hmm"), ""));
    models.back()->fit(mimic::load_letters(f, train));
    tests.push_back(mimic::load_letters(f, test));
  }
  int right = 0, total = 0;
  std::string confusions;
  for (std::size_t truth = 0; truth < tests.size(); ++truth)
    for (const auto& d : tests[truth].demos) {
      std::size_t best = 0;
      double best_score = -std::numeric_limits<double>::infinity();
      for (std::size_t m = 0; m < models.size(); ++m) {
        const double s = *models[m]->score(d);
        if (s > best_score) best_score = s, best = m;
      }
      ++total;
      if (best == truth)
        ++right;
      else
        confusions.append(" ")
            .append(files[truth].stem().string())
            .append("->")
            .append(files[best].stem().string());
    }
  std::printf("letters recognised: %d of %d;%s\n", right, total, confusions.c_str());
  EXPECT_GE(right, total * 9 / 10) << confusions;
}

// The state-space view is the Gaussians the reproduction uses: A, b of Eq. (2) from each one,
// and the field f(x) is GMR over them with spatial weights.
TEST(HmmStateSpace, SystemsAreEq2OfTheReproductionsGaussiansAndTheFieldIsTheirMixture) {
  auto enc = make_encoder("hmm", "convergence = \"none\"\ntarget_position = \"gmr_on_velocity\"");
  enc.fit(vite(2));
  const auto states = enc.linear_states();
  ASSERT_TRUE(states.has_value());
  const auto inspect = nlohmann::json::parse(enc.inspect());
  ASSERT_EQ(states->size(), inspect["gaussians"].size());
  Eigen::VectorXd log_w(static_cast<Eigen::Index>(states->size()));
  for (std::size_t i = 0; i < states->size(); ++i) {
    const auto& st = (*states)[i];
    const mimic::math::Gaussian g{json_vector(inspect["gaussians"][i]["mean"]),
                                  json_matrix(inspect["gaussians"][i]["covariance"])};
    const auto basic = mimic::math::basic_system(g, 2);
    EXPECT_TRUE(st.A.isApprox(basic.A, 1e-10));
    EXPECT_TRUE(st.b.isApprox(basic.b, 1e-10));
    // gmr_on_velocity: x̂ = M' ẋ + v' (Appendix A).
    const Eigen::MatrixXd Mp = g.covariance.bottomRightCorner(2, 2)
                                   .llt()
                                   .solve(g.covariance.topRightCorner(2, 2).transpose())
                                   .transpose();
    EXPECT_TRUE(st.P.isZero());
    EXPECT_TRUE(st.Q.isApprox(Mp, 1e-10));
    EXPECT_TRUE(st.r.isApprox(g.mean.head(2) - Mp * g.mean.tail(2), 1e-10));
    log_w(static_cast<Eigen::Index>(i)) = std::log(st.weight);
  }
  // f(x) at a point: Σ h_i (A_i x + b_i), h_i ∝ π_i N(x; μ_i^x, Σ_i^x).
  const Eigen::Vector2d x = vite(2).demos[0].position.col(60);
  Eigen::VectorXd h(log_w.size());
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    const auto& st = (*states)[static_cast<std::size_t>(i)];
    h(i) = log_w(i) + log_gaussian(x, st.mean.head(2), st.covariance.topLeftCorner(2, 2));
  }
  h = (h.array() - h.maxCoeff()).exp();
  h /= h.sum();
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  for (Eigen::Index i = 0; i < h.size(); ++i) {
    const auto& st = (*states)[static_cast<std::size_t>(i)];
    f += h(i) * (st.A * x + st.b);
  }
  EXPECT_TRUE(enc.field_velocity(x).isApprox(f, 1e-9));
}

// A terminal state (convergence = "terminal") is anchored at the goal g: its system has g as
// equilibrium, and with gmr_on_desired_velocity it reports x̂ = x, so κP adds no pull there.
TEST(HmmStateSpace, ATerminalStateReportsTheGoalAsEquilibriumAndItsTargetReading) {
  auto enc = make_encoder("hmm", "");  // terminal, gmr_on_desired_velocity
  const auto demos = vite(2);
  enc.fit(demos);
  const auto states = enc.linear_states();
  ASSERT_TRUE(states.has_value());
  const auto inspect = nlohmann::json::parse(enc.inspect());
  const Eigen::VectorXd g = json_vector(inspect["goal"]);
  int terminal = 0;
  for (std::size_t i = 0; i < states->size(); ++i) {
    if (!inspect["gaussians"][i]["terminal"].get<bool>()) continue;
    ++terminal;
    const auto& st = (*states)[i];
    EXPECT_LT((st.A * g + st.b).norm(), 1e-9);  // ẋ(g) = 0
    EXPECT_TRUE(st.P.isIdentity(1e-12));
    EXPECT_TRUE(st.Q.isZero());
    EXPECT_TRUE(st.r.isZero());
  }
  EXPECT_GE(terminal, 1);
}
