// stability.json: the extended model's poles for each reading of x̂.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>

#include <Eigen/Cholesky>
#include "core/common/error.hpp"
#include "core/math/linear_systems.hpp"
#include "core/runtime/analyze.hpp"
#include "core/runtime/stability.hpp"

namespace {

/// A random SPD Gaussian over [x; ẋ] with D = 2.
mimic::math::Gaussian random_state(unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Random(4, 4);
  return {Eigen::VectorXd::Random(4), R * R.transpose() + 0.5 * Eigen::MatrixXd::Identity(4, 4)};
}

/// The state as an encoder reading x̂ by GMR of x given ẋ (Appendix A) reports it through
/// mimic.encoder.state_space/1: A, b of Eq. (2); P = 0, Q = M', r = v'.
mimic::LinearState appendix_a_state(const mimic::math::Gaussian& g) {
  const auto basic = mimic::math::basic_system(g, 2);
  mimic::LinearState s;
  s.weight = 1.0;
  s.mean = g.mean;
  s.covariance = g.covariance;
  s.A = basic.A;
  s.b = basic.b;
  const Eigen::MatrixXd Mp = g.covariance.bottomRightCorner(2, 2)
                                 .llt()
                                 .solve(g.covariance.topRightCorner(2, 2).transpose())
                                 .transpose();
  s.P = Eigen::MatrixXd::Zero(2, 2);
  s.Q = Mp;
  s.r = g.mean.head(2) - Mp * g.mean.tail(2);
  return s;
}

bool by_real_then_imag(std::complex<double> a, std::complex<double> b) {
  return a.real() < b.real() || (a.real() == b.real() && a.imag() < b.imag());
}

std::vector<std::complex<double>> sorted(const nlohmann::json& poles) {
  std::vector<std::complex<double>> v;
  for (const auto& p : poles) v.emplace_back(p[0].get<double>(), p[1].get<double>());
  std::sort(v.begin(), v.end(), by_real_then_imag);
  return v;
}

std::vector<std::complex<double>> sorted(const Eigen::VectorXcd& poles) {
  std::vector<std::complex<double>> v(poles.data(), poles.data() + poles.size());
  std::sort(v.begin(), v.end(), by_real_then_imag);
  return v;
}

}  // namespace

TEST(Stability, AppendixAReadingMatchesTheMathLibrarysExtendedSystem) {
  const std::vector<mimic::math::Gaussian> states = {random_state(1), random_state(2)};
  mimic::StabilitySettings s;
  s.dt = 0.01;
  s.kv = 100.0;
  s.kp_max = 50.0;
  const auto report =
      mimic::stability_report({appendix_a_state(states[0]), appendix_a_state(states[1])}, s);
  ASSERT_EQ(report["states"].size(), 2u);
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto ext = mimic::math::extended_system(states[i], 2, s.kp_max, s.kv, s.dt);
    const auto a = sorted(report["states"][i]["extended"][1]["continuous"]["poles"]);
    const auto b = sorted(ext.poles_continuous);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k)
      EXPECT_NEAR(std::abs(a[k] - b[k]), 0.0, 1e-8 * (1 + std::abs(b[k])));
    const auto ad = sorted(report["states"][i]["extended"][1]["discrete"]["poles"]);
    const auto bd = sorted(ext.poles_discrete);
    for (std::size_t k = 0; k < ad.size(); ++k) EXPECT_NEAR(std::abs(ad[k] - bd[k]), 0.0, 1e-8);
    const auto basic = sorted(report["states"][i]["basic"]["poles"]);
    const auto expected = sorted(mimic::math::basic_system(states[i], 2).poles);
    for (std::size_t k = 0; k < basic.size(); ++k)
      EXPECT_NEAR(std::abs(basic[k] - expected[k]), 0.0, 1e-9);
  }
}

// Footnote 5: κP = 0, κV = 1/Δt is the basic model; its Euler map has eigenvalues 1 + Δt eig(A),
// whatever target x̂ = P x + Q ẋ + r the encoder reports.
TEST(Stability, WithoutStiffnessTheDiscreteMapIsTheBasicModelsEulerStep) {
  mimic::LinearState st = appendix_a_state(random_state(3));
  mimic::StabilitySettings s;
  s.dt = 0.01;
  s.kv = 1.0 / s.dt;
  std::srand(7);
  for (int trial = 0; trial < 3; ++trial) {
    st.P = Eigen::MatrixXd::Random(2, 2);
    st.Q = Eigen::MatrixXd::Random(2, 2);
    st.r = Eigen::VectorXd::Random(2);
    const auto report = mimic::stability_report({st}, s);
    std::vector<std::complex<double>> expected;
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(st.A).eigenvalues();
    for (Eigen::Index k = 0; k < poles.size(); ++k) expected.push_back(1.0 + s.dt * poles(k));
    expected.push_back(0.0);
    expected.push_back(0.0);
    std::sort(expected.begin(), expected.end(), by_real_then_imag);
    const auto got = sorted(report["states"][0]["extended"][0]["discrete"]["poles"]);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k)
      EXPECT_NEAR(std::abs(got[k] - expected[k]), 0.0, 1e-6) << "trial " << trial;
  }
}

// The target reading matters: x̂ = x (P = I) removes the stiffness from the position error,
// so with κP > 0 the extended poles equal those at κP = 0.
TEST(Stability, TheReportedTargetReadingEntersTheExtendedSystem) {
  mimic::LinearState st = appendix_a_state(random_state(5));
  st.P = Eigen::MatrixXd::Identity(2, 2);
  st.Q.setZero();
  st.r.setZero();
  mimic::StabilitySettings s;
  s.dt = 0.01;
  s.kv = 100.0;
  s.kp_max = 500.0;
  const auto report = mimic::stability_report({st}, s);
  const auto at0 = sorted(report["states"][0]["extended"][0]["continuous"]["poles"]);
  const auto atmax = sorted(report["states"][0]["extended"][1]["continuous"]["poles"]);
  for (std::size_t k = 0; k < at0.size(); ++k) EXPECT_NEAR(std::abs(at0[k] - atmax[k]), 0.0, 1e-9);
  st.P.setZero();  // x̂ = r: now κP acts
  const auto other =
      sorted(mimic::stability_report({st}, s)["states"][0]["extended"][1]["continuous"]["poles"]);
  double moved = 0.0;
  for (std::size_t k = 0; k < at0.size(); ++k) moved = std::max(moved, std::abs(other[k] - at0[k]));
  EXPECT_GT(moved, 1.0);
}

// state_space.json carries what `mimic analyze` needs, and a damaged one names the member.
TEST(Stability, StateSpaceFileRoundTripsAndRejectsDamage) {
  const std::vector<mimic::LinearState> states = {appendix_a_state(random_state(6))};
  mimic::StabilitySettings s;
  s.dt = 0.004;
  s.kv = 250.0;
  s.kp_max = 1000.0;
  s.gains_from = "test";
  const nlohmann::json j = mimic::state_space_json(states, s);
  const auto [back, settings] = mimic::state_space_from_json(j, "state_space.json");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(back[0].A.isApprox(states[0].A));
  EXPECT_TRUE(back[0].Q.isApprox(states[0].Q));
  EXPECT_DOUBLE_EQ(settings.kp_max, 1000.0);
  EXPECT_EQ(mimic::stability_report(back, settings).dump(),
            mimic::stability_report(states, s).dump());
  nlohmann::json bad = j;
  bad["states"][0]["A"][1] = {1.0};
  try {
    mimic::state_space_from_json(bad, "state_space.json");
    FAIL() << "a 2x1 A was accepted";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("states[0].A"), std::string::npos) << e.what();
  }
}
