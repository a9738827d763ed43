// Issue 10, item 4: on noise-free VITE data each state's linear system of Eq. (2) keeps the
// generator's poles.
//
// Where the poles must be. Within one segment (a fixed target X) the generator of
// core/data/vite.hpp is linear: with semi-implicit Euler, [x - X; v]_{k+1} = M [x - X; v]_k,
// whose eigenvalues z_1,2 solve z² - (2 - Δt kv - Δt² kp) z + (1 - Δt kv) = 0. So
// x_k - X = a z_1^k + b z_2^k, and the stored velocity v_k = (x_k - x_{k-1}) / Δt =
// a z_1^k q_1 + b z_2^k q_2 with q_j = (1 - 1/z_j) / Δt. In D = 2 (a, b independent),
// ẋ = A (x - X) with A a = q_1 a and A b = q_2 b holds at every sample of the segment: a
// first-order linear system fits the segment exactly, with poles q_1,2 = -10.63 and -15.89 /s
// for kv = 25, Δt = 0.003 s (the continuous double pole -kv/2 = -12.5, split by the
// integrator). With no noise the three demonstrations are one, so nothing else varies, and a
// state whose samples all lie in one segment has, by least squares without a ridge, exactly
// the poles q_1,2.
// The bound. Two things move them: samples of a neighbouring segment in the state (another X,
// another affine relation), and a ridge. The test takes the states with at least 95 % of their
// weight in one segment (weights: the states' posteriors on [x; ẋ]) and requires each pole
// within 25 % of the nearer q_j. The exact-fit argument gives the centre; the 25 % is a
// margin for the admixture, not derived: a Bauer-Fike bound κ(V) ||Cov_w(r, x) Cov_w(x)⁻¹||
// on it (r the other segments' residuals from the segment's system) came out at 6-330 /s,
// larger than the poles themselves, because a few samples of a neighbouring segment far
// across the state's narrow direction have a large leverage. Measured: within 0.0-2.8 % for
// the states with at least 99 % in one segment, 13 % and 20 % for the two at 97-98 %. A ridge
// above a state's narrow variance (10⁻⁵-10⁻⁷ against 10⁻² along the path) fails it: the EM
// ridges alone (`state_regression = "fitted"`, the defaults before) put every pole of these
// states more than 50 % away, at -0.2 ± 1.6i for example (second test).
// The first state (from rest) and the terminal states (the goal-anchored A*,
// core/math/terminal_dynamics.hpp) are not the generator's segment systems and are left out.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/data/vite.hpp"
#include "core/runtime/handles.hpp"
#include "plugins.hpp"

namespace {

/// q_1,2 = (1 - 1/z_j) / Δt of the generator's segment dynamics (see above).
std::vector<double> generator_poles(const mimic::ViteOptions& o) {
  const double kp = o.kv * o.kv / 4.0;
  const double trace = 2.0 - o.dt * o.kv - o.dt * o.dt * kp, det = 1.0 - o.dt * o.kv;
  const double disc = std::sqrt(std::max(trace * trace / 4.0 - det, 0.0));
  std::vector<double> q;
  for (const double z : {trace / 2.0 + disc, trace / 2.0 - disc})
    q.push_back((1.0 - 1.0 / z) / o.dt);
  return q;
}

double log_density(const Eigen::VectorXd& z, const Eigen::VectorXd& mean,
                   const Eigen::MatrixXd& covariance) {
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  const Eigen::MatrixXd L = llt.matrixL();
  return -0.5 * L.triangularView<Eigen::Lower>().solve(z - mean).squaredNorm() -
         L.diagonal().array().log().sum();
}

struct SegmentState {
  int seed = 0, state = 0;
  double purity = 0;                        ///< largest share of its weight in one segment
  std::vector<std::complex<double>> poles;  ///< of its A_i
};

/// The non-terminal states after the first, for seeds 1-8 of noise-free 2-D VITE data.
std::vector<SegmentState> segment_states(const std::string& encoder_config,
                                         std::vector<double>* q_out) {
  std::vector<SegmentState> out;
  for (int seed = 1; seed <= 8; ++seed) {
    mimic::ViteOptions vo;
    vo.dims = 2;
    vo.seed = static_cast<std::uint64_t>(seed);
    vo.noise = 0.0;
    const mimic::DemoSet demos = mimic::generate_vite_dataset(vo).set;
    *q_out = generator_poles(vo);
    mimic::EncoderHandle encoder(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "hmm"),
                                 "num_states = 4\n" + encoder_config);
    encoder.fit(demos);
    const auto states = *encoder.linear_states();
    const int K = static_cast<int>(states.size());
    const auto& d = demos.demos.front();  // the three are identical
    const int segments = vo.keypoints - 1;
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(K, segments);
    Eigen::VectorXd h(K);
    for (Eigen::Index k = 1; k < d.length(); ++k) {
      Eigen::VectorXd z(4);
      z << d.position.col(k), d.velocity.col(k);
      for (int i = 0; i < K; ++i) {
        const auto& s = states[static_cast<std::size_t>(i)];
        h(i) = std::log(s.weight) + log_density(z, s.mean, s.covariance);
      }
      h = (h.array() - h.maxCoeff()).exp();
      const auto segment = std::min<Eigen::Index>((k - 1) / vo.steps_per_keypoint, segments - 1);
      mass.col(segment) += h / h.sum();
    }
    const Eigen::VectorXd goal = demos.mean_end();
    for (int i = 1; i < K; ++i) {
      const auto& s = states[static_cast<std::size_t>(i)];
      if ((s.A * goal + s.b).norm() < 1e-9 * (1.0 + s.b.norm())) continue;  // anchored at g
      SegmentState r;
      r.seed = seed;
      r.state = i;
      r.purity = mass.row(i).maxCoeff() / mass.row(i).sum();
      const Eigen::VectorXcd p = s.A.eigenvalues();
      r.poles.assign(p.data(), p.data() + p.size());
      out.push_back(r);
    }
  }
  return out;
}

/// How far the pole is from the nearer generator pole, relative to it.
double relative_miss(std::complex<double> pole, const std::vector<double>& q) {
  double best = INFINITY;
  for (const double qj : q) best = std::min(best, std::abs(pole - qj) / std::abs(qj));
  return best;
}

}  // namespace

TEST(HmmPoles, OnNoiseFreeViteDataAStateWithinOneSegmentHasTheGeneratorsPoles) {
  std::vector<double> q;
  const auto states = segment_states("", &q);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_NEAR(q[0], -10.63, 0.01);
  EXPECT_NEAR(q[1], -15.89, 0.01);
  int within_one_segment = 0;
  for (const auto& s : states) {
    if (s.purity < 0.95) continue;
    ++within_one_segment;
    for (const auto& p : s.poles) {
      std::printf("seed %d state %d (%.0f %% in one segment): pole %.2f%+.2fi, %.1f %% from q\n",
                  s.seed, s.state + 1, 100 * s.purity, p.real(), p.imag(),
                  100 * relative_miss(p, q));
      EXPECT_LE(relative_miss(p, q), 0.25) << "seed " << s.seed << " state " << s.state + 1;
    }
  }
  std::printf("%d of %zu middle states lie within one segment\n", within_one_segment,
              states.size());
  // Not vacuous: most middle states of a K = 4 model on three segments lie within one.
  EXPECT_GE(2 * within_one_segment, static_cast<int>(states.size()));
}

// The same states with each A_i as EM fitted it (its regularization ridges): the poles are
// flattened towards 0, far outside the bound, which is what the held-out regression mends.
TEST(HmmPoles, WithTheRidgesOfEmAloneThePolesAreFlattened) {
  std::vector<double> q;
  const auto states = segment_states("state_regression = \"fitted\"", &q);
  int flattened = 0, within_one_segment = 0;
  for (const auto& s : states) {
    if (s.purity < 0.95) continue;
    ++within_one_segment;
    for (const auto& p : s.poles) flattened += relative_miss(p, q) > 0.5;
  }
  std::printf("fitted: %d poles of %d states more than 50 %% from q\n", flattened,
              within_one_segment);
  EXPECT_EQ(flattened, 2 * within_one_segment);  // both poles of every one
}

// The model file says which states the held-out regression refitted and with what ridge, and
// its fit.log_likelihood is the kept model's (the one score() reads), with EM's beside it; a
// load gives the same record back. With state_regression = "fitted" nothing is refitted and
// the two likelihoods are one.
TEST(HmmPoles, TheModelFileRecordsTheRefittedStatesAndTheKeptModelsLikelihood) {
  mimic::ViteOptions vo;
  vo.dims = 2;
  vo.noise = 0.0;
  const mimic::DemoSet demos = mimic::generate_vite_dataset(vo).set;
  for (const std::string regression : {"held_out", "fitted"}) {
    mimic::EncoderHandle encoder(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "hmm"),
                                 "num_states = 4\nstate_regression = \"" + regression + "\"");
    encoder.fit(demos);
    const std::string saved = encoder.save();
    const auto model = nlohmann::json::parse(saved)["model"];
    const auto& record = model["state_regression"];
    ASSERT_EQ(record["refitted"].size(), 4u) << regression;
    int refitted = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const bool r = record["refitted"][i].get<bool>();
      refitted += r;
      EXPECT_EQ(record["ridge_of_em"][i].get<double>() > 0, r) << regression << " state " << i;
    }
    double kept = 0.0;  // Σ_m log p(demonstration m | the kept model), by the plugin's score
    for (const auto& d : demos.demos) kept += *encoder.score(d);
    const double logged = model["fit"]["log_likelihood"].get<double>();
    const double em = record["em_log_likelihood"].get<double>();
    EXPECT_NEAR(logged, kept, 1e-9 * std::abs(kept)) << regression;
    if (regression == "held_out") {
      EXPECT_GE(refitted, 1);  // noise-free data keep their poles (the tests above)
      EXPECT_NE(logged, em);
    } else {
      EXPECT_EQ(refitted, 0);
      EXPECT_EQ(logged, em);
    }
    mimic::EncoderHandle loaded(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "hmm"),
                                "num_states = 4");
    loaded.load(saved);
    EXPECT_EQ(nlohmann::json::parse(loaded.save())["model"]["state_regression"], record);
  }
}
