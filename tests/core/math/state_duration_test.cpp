// Explicit state durations of the forward variable (core/math/state_duration.hpp).
#include "core/math/state_duration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/common/error.hpp"
#include "core/math/forward_variable.hpp"

using namespace mimic::math;

namespace {

/// η(τ) = -d/dτ log Q((τ - μ)/σ), by a central difference of the log survival.
double numerical_hazard(double tau, double mean, double sd) {
  auto log_survival = [&](double t) {
    return std::log(0.5 * std::erfc((t - mean) / (sd * std::numbers::sqrt2)));
  };
  const double h = 1e-5 * sd;
  return -(log_survival(tau + h) - log_survival(tau - h)) / (2 * h);
}

}  // namespace

TEST(StateDuration, HazardIsTheGaussianSurvivalsLogDerivative) {
  for (double z : {-3.0, -1.0, 0.0, 1.0, 2.5, 4.9, 12.0, 19.0}) {
    const double tau = 2.0 + 0.5 * z;
    EXPECT_NEAR(gaussian_hazard(tau, 2.0, 0.5), numerical_hazard(tau, 2.0, 0.5),
                1e-5 * numerical_hazard(tau, 2.0, 0.5))
        << "z = " << z;
  }
}

TEST(StateDuration, HazardIsContinuousAtTheAsymptoticSwitchAndGrowsWithoutBound) {
  const double below = gaussian_hazard(2.0 + 0.5 * (20.0 - 1e-9), 2.0, 0.5);
  const double above = gaussian_hazard(2.0 + 0.5 * (20.0 + 1e-9), 2.0, 0.5);
  EXPECT_NEAR(below, above, 1e-8 * below);  // the series truncated after 15/z⁷: about 105/z⁸
  EXPECT_GT(gaussian_hazard(2.0 + 0.5 * 40, 2.0, 0.5), 70.0);  // ≈ z / σ = 80
  EXPECT_TRUE(std::isfinite(gaussian_hazard(1e6, 2.0, 0.5)));
  EXPECT_LT(gaussian_hazard(0.0, 2.0, 0.5), 1e-3);  // well before μ: almost no pressure
}

TEST(StateDuration, DurationsAreTheMeanAndSpreadOverDemonstrationsWithAFloor) {
  const StateDurations s = state_durations({Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(3.0, 2.0)});
  EXPECT_DOUBLE_EQ(s.mean(0), 2.0);
  EXPECT_DOUBLE_EQ(s.stddev(0), 1.0);                       // the spread over demonstrations
  EXPECT_DOUBLE_EQ(s.stddev(1), kMinDurationSpread * 2.0);  // identical durations: the floor
  EXPECT_THROW(state_durations({}), mimic::Error);
  EXPECT_THROW(state_durations({Eigen::Vector2d(1, 2), Eigen::Vector3d(1, 2, 3)}), mimic::Error);
}

TEST(StateDuration, StepTransitionsStayStochasticAndKeepTheExitsProportions) {
  Eigen::Matrix3d a;
  a << 0.8, 0.15, 0.05, 0.0, 0.9, 0.1, 0.0, 0.0, 1.0;
  const StateDurations d{Eigen::Vector3d(0.2, 0.3, 0.4), Eigen::Vector3d(0.05, 0.05, 0.1)};
  Eigen::Matrix3d out;
  for (double tau : {0.0, 0.2, 0.5, 5.0}) {
    duration_transition(a, d, Eigen::Vector3d::Constant(tau), 0.01, out);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.row(i).sum(), 1.0, 1e-12);
    EXPECT_NEAR(out(0, 1) / out(0, 2), 3.0, 1e-9);  // leaving mass shared as a_ij
    EXPECT_EQ(out(2, 2), 1.0);                      // no exit from the last state
    EXPECT_LE(out(0, 0), a(0, 0));                  // the paper's a_ii at most
  }
  duration_transition(a, d, Eigen::Vector3d::Constant(5.0), 0.01, out);
  EXPECT_LT(out(0, 0), 1e-3);  // 96 σ past its mean duration, state 1 is left at once
}

TEST(StateDuration, DwellTimesAgeTheMassThatStaysAndRestartTheMassThatArrives) {
  Eigen::Matrix2d s;
  s << 0.5, 0.5, 0.0, 1.0;
  Eigen::Vector2d tau(1.0, 0.0);
  advance_dwell_times(Eigen::Vector2d(1.0, 0.0), s, 0.1, tau);
  EXPECT_DOUBLE_EQ(tau(0), 1.1);  // all of state 1's mass stayed and aged
  EXPECT_DOUBLE_EQ(tau(1), 0.1);  // state 2's mass just arrived
  tau << 1.0, 2.0;
  advance_dwell_times(Eigen::Vector2d(0.5, 0.5), s, 0.1, tau);
  // state 2: 0.5 stayed (dwell 2.1), 0.25 arrived (dwell 0.1): mean 1.4333
  EXPECT_NEAR(tau(1), (0.5 * 2.1 + 0.25 * 0.1) / 0.75, 1e-12);
}

// A robot that stops in state 1 (its position evidence favours state 1 by e^0.5 at every step,
// as a likelihood ratio of e^25 does at β = 0.02) stays there for ever with the paper's
// geometric durations, and is moved on once the state has lasted well beyond the
// demonstrations' duration of it. The pressure grows as η ≈ (τ - μ)/σ², so it overcomes any
// fixed per-step evidence ratio r once η Δt > log r.
TEST(StateDuration, ForwardVariableLeavesAStateThatLastsTooLong) {
  Eigen::Matrix2d a;
  a << 0.98, 0.02, 0.0, 1.0;
  const Eigen::Vector2d log_b(0.0, -0.5);  // state 2 is less likely, every step
  ForwardFilter geometric(Eigen::Vector2d(1, 0), a), timed(Eigen::Vector2d(1, 0), a);
  timed.set_durations({Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(0.125, 0.25)});
  for (int t = 0; t < 300; ++t) {  // 3 s at 100 Hz
    geometric.update(log_b, 0.01);
    timed.update(log_b, 0.01);
  }
  EXPECT_GT(geometric.h()(0), 0.9);
  EXPECT_GT(timed.h()(1), 0.99);
  EXPECT_GT(timed.dwell_times()(1), 0.5);
}

// The control loop's prediction (DurationPrediction) is the reference's: the K x K step
// transitions, the dwell times advanced from them, and p_j = Σ_i h_i s_ij, on random left-right
// and ergodic models, with a_ii kept and replaced, at dwell times from well before to far past the
// mean durations.
TEST(StateDuration, PredictionEqualsTheStepTransitionsAndDwellTimesItStandsFor) {
  std::mt19937_64 rng(140);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int K = 1 + trial % 9;
    Eigen::MatrixXd a(K, K);
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) a(i, j) = (trial % 2 == 0 && j < i) ? 0.0 : u(rng);
    if (trial % 5 == 0) a.row(K - 1).setZero(), a(K - 1, K - 1) = 1.0;  // no way out
    for (int i = 0; i < K; ++i) a.row(i) /= a.row(i).sum();
    const StateDurations d{
        Eigen::VectorXd::Random(K).cwiseAbs() + Eigen::VectorXd::Constant(K, 0.1),
        Eigen::VectorXd::Random(K).cwiseAbs() + Eigen::VectorXd::Constant(K, 0.01)};
    Eigen::VectorXd h = Eigen::VectorXd::Random(K).cwiseAbs();
    h /= h.sum();
    Eigen::VectorXd tau = 3.0 * Eigen::VectorXd::Random(K).cwiseAbs();  // up to ~300 σ past μ
    const double dt = trial % 3 == 0 ? 0.003 : 0.05;
    const SelfTransition self =
        (trial / 2) % 2 == 0 ? SelfTransition::kept : SelfTransition::replaced;
    const double period = trial % 7 < 3 ? 0.0 : 0.01;  // a_ij per update, or per 10 ms

    Eigen::MatrixXd s(K, K);
    duration_transition(a, d, tau, dt, s, self, period);
    Eigen::VectorXd expected_tau = tau;
    advance_dwell_times(h, s, dt, expected_tau);
    const Eigen::VectorXd expected = s.transpose() * h;

    DurationPrediction prediction(a, d, self, period);
    Eigen::VectorXd predicted(K);
    prediction.predict(h, dt, tau, predicted);
    for (int j = 0; j < K; ++j) {
      EXPECT_NEAR(predicted(j), expected(j), 1e-13) << "trial " << trial << ", state " << j;
      EXPECT_NEAR(tau(j), expected_tau(j), 1e-12 * (1 + expected_tau(j)))
          << "trial " << trial << ", state " << j;
    }
  }
  EXPECT_THROW(DurationPrediction(Eigen::MatrixXd::Identity(2, 2),
                                  {Eigen::VectorXd::Ones(3), Eigen::VectorXd::Ones(3)}),
               mimic::Error);
  for (const double bad : {-0.01, std::nan(""), double{INFINITY}})
    EXPECT_THROW(DurationPrediction(Eigen::MatrixXd::Identity(2, 2),
                                    {Eigen::VectorXd::Ones(2), Eigen::VectorXd::Ones(2)},
                                    SelfTransition::kept, bad),
                 mimic::Error)
        << bad;
  EXPECT_THROW(DurationPrediction(Eigen::MatrixXd::Identity(2, 2), 0.0), mimic::Error);
}

// a_ij read in seconds (self_transition_over): the paper's chain at its own sample interval
// Δt_d, and the same pace at ten times the rate. With no position evidence the mass left in
// state 1 of a two-state left-right chain is Π_t a_11^(Δt_t / Δt_d) = a_11^(t / Δt_d) whatever
// the steps; applied once per update (the default of ForwardFilter), ten times faster at a
// tenth of Δt_d. A step of Δt_d is a_ij itself on an ergodic chain, and no time moves nothing.
TEST(StateDuration, ReadInSecondsTheChainKeepsTheDemonstrationsPaceAtAnyControlRate) {
  Eigen::Matrix2d a;
  a << 0.9, 0.1, 0.0, 1.0;
  const double period = 0.01;
  ForwardFilter at_period(Eigen::Vector2d(1, 0), a), faster(Eigen::Vector2d(1, 0), a),
      per_update(Eigen::Vector2d(1, 0), a);
  at_period.set_sample_period(period);
  faster.set_sample_period(period);
  const Eigen::Vector2d no_evidence = Eigen::Vector2d::Zero();
  for (ForwardFilter* f : {&at_period, &faster, &per_update}) f->update(no_evidence, period);
  for (int step = 0; step < 20; ++step) at_period.update(no_evidence, period);
  for (int step = 0; step < 200; ++step) {
    faster.update(no_evidence, period / 10);
    per_update.update(no_evidence, period / 10);
  }
  EXPECT_NEAR(at_period.h()(0), std::pow(0.9, 20), 1e-12);  // the paper's 20 steps
  EXPECT_NEAR(faster.h()(0), std::pow(0.9, 20), 1e-12);     // 200 steps of a tenth
  EXPECT_NEAR(per_update.h()(0), std::pow(0.9, 200), 1e-12);
  for (const double none : {0.0, -1.0, std::nan("")}) faster.update(no_evidence, none);
  EXPECT_NEAR(faster.h()(0), std::pow(0.9, 20), 1e-12);

  Eigen::Matrix3d ergodic;
  ergodic << 0.7, 0.2, 0.1, 0.3, 0.5, 0.2, 0.25, 0.25, 0.5;
  DurationPrediction timed(ergodic, period);
  const Eigen::Vector3d h(0.2, 0.5, 0.3);
  Eigen::Vector3d tau = Eigen::Vector3d::Zero(), predicted;
  timed.predict(h, period, tau, predicted);
  const Eigen::Vector3d paper = ergodic.transpose() * h;
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(predicted(j), paper(j), 1e-15) << j;
  EXPECT_EQ(self_transition_over(0.0, 0.0, period), 1.0);  // a state always left, no time
  EXPECT_EQ(self_transition_over(0.0, 0.001, period), 0.0);
  EXPECT_EQ(self_transition_over(0.9, 0.02, 0.0), 0.9);  // per update

  // With the durations' survival too: a_11 over time times Q, so the kept chain leaks at 10 %
  // per 10 ms at any rate (here 5 ms steps: 0.9^(t / Δt_d) before the survival falls).
  const StateDurations d{Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.25, 1.25)};
  ForwardFilter kept(Eigen::Vector2d(1, 0), a);
  kept.set_durations(d, SelfTransition::kept);
  kept.set_sample_period(period);
  kept.update(no_evidence, 0.005);
  for (int step = 0; step < 40; ++step) kept.update(no_evidence, 0.005);
  EXPECT_NEAR(kept.h()(0), std::pow(0.9, 20), 2e-5);  // survival Q((0.2 - 5) / 1.25) = 1 - 6e-5
  EXPECT_THROW(kept.set_sample_period(-1.0), mimic::Error);
}

// Without position evidence, the semi-Markov forward variable leaves state 1 when the
// demonstrations did: all of state 1's mass entered at t = 0, so its dwell time is t and its
// survival Π exp(-η(τ) Δt) is the Gaussian's Q((t - μ)/σ), and h_2(t) = Φ((t - μ)/σ) (up to one
// step). With a_ii kept, a_11 applies at every update, whatever Δt: here every 1 ms, so
// 1 - 0.98^250 > 99 % has leaked by μ/2 (a transition fitted at another sampling rate than the
// control loop's leaks at the wrong rate; the survival alone is in seconds).
TEST(StateDuration, SemiMarkovWeightsLeaveAStateAsItsDurationSays) {
  Eigen::Matrix2d a;
  a << 0.98, 0.02, 0.0, 1.0;  // per step of the filter
  const StateDurations d{Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(0.125, 0.25)};
  ForwardFilter kept(Eigen::Vector2d(1, 0), a), replaced(Eigen::Vector2d(1, 0), a);
  kept.set_durations(d, SelfTransition::kept);
  replaced.set_durations(d, SelfTransition::replaced);
  const Eigen::Vector2d no_evidence = Eigen::Vector2d::Zero();
  const double dt = 0.001;
  kept.update(no_evidence, dt);  // the first step is h ∝ Π: t = 0
  replaced.update(no_evidence, dt);
  for (int step = 1; step <= 1000; ++step) {
    kept.update(no_evidence, dt);
    replaced.update(no_evidence, dt);
    const double t = step * dt;
    if (step % 125 == 0) {
      const double phi = 0.5 * std::erfc(-(t - 0.5) / (0.125 * std::numbers::sqrt2));
      EXPECT_NEAR(replaced.h()(1), phi, 0.01) << "t = " << t;
    }
    if (step == 250) {
      EXPECT_LT(replaced.h()(1), 0.03);  // Φ(-2) = 0.023
      EXPECT_GT(kept.h()(1), 0.99);      // leaked at 2 % per update
    }
  }
  EXPECT_GT(replaced.h()(1), 0.999);  // t = μ + 4σ
}

// A step of no time (dt = 0, or a NaN the caller let through) ages no state: the semi-Markov
// weights do not move however many such updates come, while the paper's a_ij (kept) applies at
// each. Before, dt = 0 fell back to the plain a_ij even with the survival in place of a_ii.
TEST(StateDuration, AStepOfNoTimeMovesNoSemiMarkovWeight) {
  Eigen::Matrix2d a;
  a << 0.98, 0.02, 0.0, 1.0;
  const StateDurations d{Eigen::Vector2d(0.5, 1.0), Eigen::Vector2d(0.125, 0.25)};
  ForwardFilter kept(Eigen::Vector2d(1, 0), a), replaced(Eigen::Vector2d(1, 0), a);
  kept.set_durations(d, SelfTransition::kept);
  replaced.set_durations(d, SelfTransition::replaced);
  const Eigen::Vector2d no_evidence = Eigen::Vector2d::Zero();
  kept.update(no_evidence, 0.01);
  replaced.update(no_evidence, 0.01);
  for (int step = 0; step < 50; ++step) replaced.update(no_evidence, 0.01);  // t = μ_1
  const Eigen::Vector2d h = replaced.h(), tau = replaced.dwell_times();
  ASSERT_GT(h(0), 0.3);  // half-way out of state 1
  ASSERT_GT(h(1), 0.3);
  for (const double none : {0.0, -1.0, std::nan("")})
    for (int step = 0; step < 100; ++step) {
      replaced.update(no_evidence, none);
      kept.update(no_evidence, none);
    }
  for (int i = 0; i < 2; ++i) {  // to rounding (p_j = h_j, τ_j = h_j τ_j / p_j)
    EXPECT_NEAR(replaced.h()(i), h(i), 1e-12) << i;
    EXPECT_NEAR(replaced.dwell_times()(i), tau(i), 1e-12) << i;
  }
  EXPECT_GT(kept.h()(1), 0.99);  // 0.98^300 of state 1 left
}
