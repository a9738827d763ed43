// adaptive_pd, loaded through the loader: Eq. (3) and the adaptive gain of Eq. (4).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <string>

#include "allocation_counter.hpp"
#include "core/common/error.hpp"
#include "core/runtime/handles.hpp"
#include "plugins.hpp"

namespace {

struct Step {
  double x[3] = {0.1, -0.2, 0.3}, v[3] = {0.5, 0.0, -0.1};
  double x_hat[3] = {0.2, -0.1, 0.1}, v_hat[3] = {0.4, 0.2, 0.0}, acc[3] = {};
  mimic_state now{sizeof(mimic_state), 3, x, v, 0.0};
  mimic_target target{};
  mimic_command command{sizeof(mimic_command), 3, acc, 0, 0};
  mimic_error err{};
  Step() {
    target.struct_size = sizeof target;
    target.dim = 3;
    target.position = x_hat;
    target.velocity = v_hat;
    target.valid = MIMIC_TARGET_POSITION | MIMIC_TARGET_VELOCITY | MIMIC_TARGET_LOG_LIKELIHOOD;
    target.log_likelihood_min = -10.0;
    target.log_likelihood_max = 2.0;
  }
};

mimic::ControllerHandle make(const std::string& config) {
  return mimic::ControllerHandle(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "adaptive_pd"),
                                 config);
}

double kp_at(double log_likelihood) {
  auto c = make("kp_max = 2000.0");
  c.reset(3, 0.01);
  Step s;
  s.target.log_likelihood = log_likelihood;
  EXPECT_EQ(c.step(s.now, s.target, 0.01, s.command, s.err), MIMIC_OK) << s.err.message;
  return s.command.kp;
}

}  // namespace

TEST(AdaptivePd, StiffnessFollowsEq4AndIsClamped) {
  EXPECT_DOUBLE_EQ(kp_at(2.0), 0.0);       // at L_max: follow the velocities
  EXPECT_DOUBLE_EQ(kp_at(-10.0), 2000.0);  // at L_min: the full gain
  EXPECT_DOUBLE_EQ(kp_at(-4.0), 1000.0);   // half way
  EXPECT_DOUBLE_EQ(kp_at(5.0), 0.0);       // above L_max: clamped at 0
  EXPECT_DOUBLE_EQ(kp_at(-50.0), 2000.0);  // below L_min: clamped at kp_max
}

TEST(AdaptivePd, CommandIsEq3WithKvOneOverDt) {
  auto c = make("kp_max = 2000.0");
  c.reset(3, 0.01);
  Step s;
  s.target.log_likelihood = -4.0;  // kp = 1000
  ASSERT_EQ(c.step(s.now, s.target, 0.01, s.command, s.err), MIMIC_OK) << s.err.message;
  EXPECT_DOUBLE_EQ(s.command.kv, 100.0);
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(s.acc[d], (s.v_hat[d] - s.v[d]) * 100.0 + (s.x_hat[d] - s.x[d]) * 1000.0, 1e-9);
}

TEST(AdaptivePd, FixedGainsIgnoreTheLikelihood) {
  auto c = make("gain = \"fixed\"\nkp = 25.0\nkv = 10.0");
  c.reset(3, 0.01);
  Step s;
  s.target.valid &= ~MIMIC_TARGET_LOG_LIKELIHOOD;
  ASSERT_EQ(c.step(s.now, s.target, 0.01, s.command, s.err), MIMIC_OK) << s.err.message;
  for (int d = 0; d < 3; ++d)
    EXPECT_NEAR(s.acc[d], (s.v_hat[d] - s.v[d]) * 10.0 + (s.x_hat[d] - s.x[d]) * 25.0, 1e-12);
}

TEST(AdaptivePd, AdaptiveGainWithoutALikelihoodIsAClearError) {
  auto c = make("kp_max = 2000.0");
  c.reset(3, 0.01);
  Step s;
  s.target.valid &= ~MIMIC_TARGET_LOG_LIKELIHOOD;
  EXPECT_EQ(c.step(s.now, s.target, 0.01, s.command, s.err), MIMIC_E_ARGUMENT);
  EXPECT_NE(std::string(s.err.message).find("gives no log-likelihood"), std::string::npos)
      << s.err.message;
}

TEST(AdaptivePd, BadConfigurationIsRejectedAtCreate) {
  EXPECT_THROW(make("gain = \"sometimes\""), mimic::Error);
  EXPECT_THROW(make("kp_max = -3.0"), mimic::Error);
  EXPECT_THROW(make("kv = \"fast\""), mimic::Error);
}

// Footnote 5: with κV = 1/Δt and κP = 0 the extended controller is the basic model.
TEST(AdaptivePd, EqualsTheVelocityControllerWithKvOneOverDtAndKpZero) {
  auto pd = make("gain = \"fixed\"\nkp = 0.0\nkv = \"inverse_dt\"");
  mimic::ControllerHandle velocity(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "velocity"), "");
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double dt : {0.003, 0.01, 0.1}) {
    pd.reset(3, dt);
    velocity.reset(3, dt);
    for (int trial = 0; trial < 20; ++trial) {
      Step a, b;
      for (int d = 0; d < 3; ++d) {
        a.x[d] = b.x[d] = n(rng);
        a.v[d] = b.v[d] = n(rng);
        a.x_hat[d] = b.x_hat[d] = n(rng);
        a.v_hat[d] = b.v_hat[d] = n(rng);
      }
      ASSERT_EQ(pd.step(a.now, a.target, dt, a.command, a.err), MIMIC_OK);
      ASSERT_EQ(velocity.step(b.now, b.target, dt, b.command, b.err), MIMIC_OK);
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.acc[d], b.acc[d], 1e-9 * (1 + std::abs(b.acc[d])));
    }
  }
}

TEST(AdaptivePd, StepAllocatesNothing) {
  auto c = make("");  // kp_max = "auto"
  c.set_time_scale(2.0, 0.01);
  c.reset(3, 0.01);
  Step s;
  s.target.log_likelihood = -1.0;
  mimic_status status = MIMIC_OK;
  std::int64_t allocations = 0;
  {
    mimic::test::AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) status |= c.step(s.now, s.target, 0.01, s.command, s.err);
    allocations = counter.count();
  }
  EXPECT_EQ(status, MIMIC_OK);
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  EXPECT_EQ(allocations, 0);
}

namespace {

/// Spectral radius of the semi-implicit Euler map of a position error under the PD command
/// with fixed target: v' = (1 - kv dt) v - kp dt e, e' = e + dt v' (euler_stability.hpp).
double euler_spectral_radius(double kp, double kv, double dt) {
  const double a = 1.0 - kv * dt, b = kp * dt * dt;
  const double trace = a + 1.0 - b, det = a;  // [[a, -kp dt], [dt a, 1 - b]]
  const std::complex<double> root = std::sqrt(std::complex<double>(trace * trace - 4.0 * det));
  return std::max(std::abs((trace + root) / 2.0), std::abs((trace - root) / 2.0));
}

bool reset_accepts(const std::string& config, double dt) {
  auto c = make(config);
  try {
    c.reset(3, dt);
    return true;
  } catch (const mimic::Error&) {
    return false;
  }
}

}  // namespace

// With fixed gains, reset rejects exactly the gains for which the Euler step amplifies a
// position error: just below the limit the spectral radius of the error map is below 1 and
// reset accepts, just above it is above 1 and reset refuses, naming the key.
TEST(AdaptivePd, ResetRejectsFixedGainsForWhichTheEulerStepDiverges) {
  for (double kv_dt : {0.2, 1.0, 1.5}) {  // the limit is (4 - 2 κV Δt)/Δt²
    const double dt = 0.01, kv = kv_dt / dt, limit = (4.0 - 2.0 * kv_dt) / (dt * dt);
    EXPECT_LT(euler_spectral_radius(0.99 * limit, kv, dt), 1.0);
    EXPECT_GT(euler_spectral_radius(1.01 * limit, kv, dt), 1.0);
    const std::string fixed = "gain = \"fixed\"\nkv = " + std::to_string(kv) + "\nkp = ";
    EXPECT_TRUE(reset_accepts(fixed + std::to_string(0.99 * limit), dt)) << kv_dt;
    EXPECT_FALSE(reset_accepts(fixed + std::to_string(1.01 * limit), dt)) << kv_dt;
  }
  EXPECT_FALSE(reset_accepts("gain = \"fixed\"\nkv = 250.0\nkp = 1.0", 0.01));  // κV Δt = 2.5
  auto c = make("gain = \"fixed\"\nkv = 100.0\nkp = 20000.0");
  try {
    c.reset(2, 0.01);
    ADD_FAILURE() << "reset accepted kp = 2/Δt²";
  } catch (const mimic::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("controller.kp = 20000 at dt = 0.01 s"), std::string::npos) << m;
    EXPECT_NE(m.find("expected kp < 20000"), std::string::npos) << m;
  }
}

// The adaptive stiffness is capped at the deadbeat gain 1/Δt² (κV = 1/Δt), so the paper's
// κP_max = 2000 still pulls the robot back at a coarse control period. At Δt = 0.05 s it would
// make κP Δt² = 5, where the error map's spectral radius is above 1; capped, a position error
// far from the demonstrations (κP at its maximum) shrinks at every step.
TEST(AdaptivePd, AdaptiveStiffnessIsCappedWhereTheEulerStepWouldDiverge) {
  const double dt = 0.05;
  EXPECT_GT(euler_spectral_radius(2000.0, 1.0 / dt, dt), 1.0);
  auto c = make("kp_max = 2000.0");
  c.reset(3, dt);
  Step s;
  s.target.log_likelihood = -50.0;  // below L_min: κP = κP_max before the cap
  for (int d = 0; d < 3; ++d) s.v_hat[d] = 0.0;
  double x[3] = {1.0, -2.0, 0.5}, v[3] = {0, 0, 0};
  const auto error = [&] {
    double e = 0;
    for (int d = 0; d < 3; ++d) e += (x[d] - s.x_hat[d]) * (x[d] - s.x_hat[d]);
    return std::sqrt(e);
  };
  double previous = error();
  for (int k = 0; k < 20; ++k) {
    for (int d = 0; d < 3; ++d) s.x[d] = x[d], s.v[d] = v[d];
    ASSERT_EQ(c.step(s.now, s.target, dt, s.command, s.err), MIMIC_OK) << s.err.message;
    EXPECT_DOUBLE_EQ(s.command.kp, 1.0 / (dt * dt));  // 400, the deadbeat gain
    for (int d = 0; d < 3; ++d) {  // the point_mass robot's semi-implicit Euler step
      v[d] += s.acc[d] * dt;
      x[d] += v[d] * dt;
    }
    const double now = error();
    if (previous > 1e-12) {
      EXPECT_LT(now, previous) << "step " << k;
    }
    previous = now;
  }
  EXPECT_LT(previous, 1e-9);  // deadbeat: the error is gone
  // Below the cap, Eq. (4) is untouched: at Δt = 0.003 s the cap is 1.1e5.
  EXPECT_DOUBLE_EQ(kp_at(-10.0), 2000.0);
}

// mimic.controller.gain_range/1: the stiffness the controller can actually reach, κP_max capped
// at the deadbeat gain 1/Δt² (κV = 1/Δt) at a coarse control period; fixed gains as given. The
// host's stability analysis reads these and computes no cap of its own.
TEST(AdaptivePdGainRange, IsTheCappedKpMaxOrTheFixedGains) {
  const auto plugin = mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "adaptive_pd");
  mimic::ControllerHandle adaptive(plugin, "kp_max = 2000.0");
  const auto fine = adaptive.gain_range(0.003);
  ASSERT_TRUE(fine.has_value());
  EXPECT_DOUBLE_EQ(fine->kp_min, 0.0);
  EXPECT_DOUBLE_EQ(fine->kp_max, 2000.0);
  EXPECT_DOUBLE_EQ(fine->kv_max, 1.0 / 0.003);
  EXPECT_DOUBLE_EQ(adaptive.gain_range(0.05)->kp_max, 400.0);  // 1/0.05²
  mimic::ControllerHandle fixed(plugin, "gain = \"fixed\"\nkp = 156.25\nkv = 25.0");
  const auto g = fixed.gain_range(0.003);
  EXPECT_DOUBLE_EQ(g->kp_min, 156.25);
  EXPECT_DOUBLE_EQ(g->kp_max, 156.25);
  EXPECT_DOUBLE_EQ(g->kv_min, 25.0);
  // A configuration that cannot run at dt is refused there as in reset.
  EXPECT_THROW(fixed.gain_range(0.1), mimic::Error);  // κV·Δt = 2.5
}

// kp_max = "auto" (the default): κP_max = stiffness_rate κV / T from the demonstrations' mean
// duration T that the host gives through mimic.controller.time_scale/1, so that at κP_max a
// position error decays by e^stiffness_rate over one demonstration whatever the time scale.
// The default rate 3.6 is the paper's setting: 2000 at Δt = 0.003 s over its 0.6 s motions.
TEST(AdaptivePdGainRange, AutoKpMaxFollowsTheDemonstrationsTimeScale) {
  const auto plugin = mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "adaptive_pd");
  mimic::ControllerHandle c(plugin, "");
  EXPECT_TRUE(plugin->provides & MIMIC_CAP_TIME_SCALE);
  // Without the time scale, "auto" cannot be resolved: said at once, not a silent default.
  try {
    c.reset(2, 0.003);
    FAIL() << "reset without a time scale";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("kp_max = \"auto\" needs the demonstrations' duration"),
              std::string::npos)
        << e.what();
  }
  c.set_time_scale(0.6, 0.003);  // VITE: the paper's own case
  EXPECT_NEAR(c.gain_range(0.003)->kp_max, 2000.0, 1e-9);
  c.set_time_scale(3.0, 0.01);  // a handwriting stroke at 100 Hz: the same decay per motion
  EXPECT_NEAR(c.gain_range(0.01)->kp_max, 3.6 * 100.0 / 3.0, 1e-9);
  c.reset(3, 0.01);
  // At L = L_min the stiffness is κP_max: its decay rate κP_max Δt is stiffness_rate / T.
  Step step;
  step.target.log_likelihood = step.target.log_likelihood_min;
  ASSERT_EQ(c.step(step.now, step.target, 0.01, step.command, step.err), MIMIC_OK)
      << step.err.message;
  const mimic_command& cmd = step.command;
  EXPECT_NEAR(cmd.kp, 120.0, 1e-9);
  EXPECT_NEAR(cmd.kp * 0.01 * 3.0, 3.6, 1e-9);  // κP Δt T = stiffness_rate
  // A rate of its own; a given number is used as it is, whatever the time scale.
  mimic::ControllerHandle fast(plugin, "stiffness_rate = 7.2");
  fast.set_time_scale(3.0, 0.01);
  EXPECT_NEAR(fast.gain_range(0.01)->kp_max, 240.0, 1e-9);
  mimic::ControllerHandle paper(plugin, "kp_max = 2000.0");
  paper.set_time_scale(3.0, 0.01);
  EXPECT_NEAR(paper.gain_range(0.01)->kp_max, 2000.0, 1e-9);
}
