// stability.json: the extended model's poles for each reading of x̂.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>

#include "core/math/linear_systems.hpp"
#include "core/runtime/analyze.hpp"
#include "core/runtime/stability.hpp"
#include "core/sdk/model_file.hpp"

namespace {

/// A random SPD Gaussian over [x; ẋ] with D = 2.
mimic::math::Gaussian random_state(unsigned seed) {
  std::srand(seed);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Random(4, 4);
  return {Eigen::VectorXd::Random(4), R * R.transpose() + 0.5 * Eigen::MatrixXd::Identity(4, 4)};
}

nlohmann::json inspect_of(const std::vector<mimic::math::Gaussian>& states) {
  nlohmann::json j;
  j["dim"] = 2;
  j["gaussians"] = nlohmann::json::array();
  for (const auto& g : states)
    j["gaussians"].push_back(
        {{"mean", mimic::sdk::to_json(g.mean)}, {"covariance", mimic::sdk::to_json(g.covariance)}});
  return j;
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
  s.target_position = "gmr_on_velocity";
  const auto report = mimic::stability_report(inspect_of(states), s);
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
  }
}

// Footnote 5: κP = 0, κV = 1/Δt is the basic model; its Euler map has eigenvalues 1 + Δt eig(A).
TEST(Stability, WithoutStiffnessTheDiscreteMapIsTheBasicModelsEulerStep) {
  const std::vector<mimic::math::Gaussian> states = {random_state(3)};
  mimic::StabilitySettings s;
  s.dt = 0.01;
  s.kv = 1.0 / s.dt;
  for (const char* reading : {"gmr_on_velocity", "gmr_on_desired_velocity", "weighted_centers"}) {
    s.target_position = reading;
    const auto report = mimic::stability_report(inspect_of(states), s);
    const auto basic = mimic::math::basic_system(states[0], 2);
    std::vector<std::complex<double>> expected;
    for (Eigen::Index k = 0; k < basic.poles.size(); ++k)
      expected.push_back(1.0 + s.dt * basic.poles(k));
    expected.push_back(0.0);
    expected.push_back(0.0);
    std::sort(expected.begin(), expected.end(), by_real_then_imag);
    const auto got = sorted(report["states"][0]["extended"][0]["discrete"]["poles"]);
    ASSERT_EQ(got.size(), expected.size()) << reading;
    for (std::size_t k = 0; k < got.size(); ++k)
      EXPECT_NEAR(std::abs(got[k] - expected[k]), 0.0, 1e-6) << reading;
  }
}

TEST(Stability, AnUnknownReadingIsAnError) {
  mimic::StabilitySettings s;
  s.target_position = "somewhere";
  EXPECT_THROW(mimic::stability_report(inspect_of({random_state(4)}), s), std::exception);
}

// The analysis uses the stiffness adaptive_pd can reach: κP_max, capped at the deadbeat gain
// 1/Δt² (κV = 1/Δt) at a coarse control period; fixed gains are analysed as given.
TEST(StabilitySettings, AdaptiveStiffnessIsTheControllersCappedKpMax) {
  const toml::table adaptive =
      toml::parse("[controller]\nplugin = \"adaptive_pd\"\nkp_max = 2000.0\n");
  EXPECT_DOUBLE_EQ(mimic::stability_settings(adaptive, 0.003, "adaptive_pd").kp_max, 2000.0);
  EXPECT_DOUBLE_EQ(mimic::stability_settings(adaptive, 0.05, "adaptive_pd").kp_max, 400.0);
  const toml::table fixed = toml::parse(
      "[controller]\nplugin = \"adaptive_pd\"\ngain = \"fixed\"\nkp = 156.25\nkv = 25.0\n");
  EXPECT_DOUBLE_EQ(mimic::stability_settings(fixed, 0.003, "adaptive_pd").kp_max, 156.25);
  EXPECT_DOUBLE_EQ(mimic::stability_settings(fixed, 0.003, "adaptive_pd").kv, 25.0);
}
