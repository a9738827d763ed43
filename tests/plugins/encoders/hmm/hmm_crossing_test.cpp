// Sec. IV: a motion that passes through the same point twice (a figure eight).
// With the HMM forward variable the reproduction follows the whole figure; with
// spatial weights GMR averages the two branches at the crossing and may not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/eval/metrics.hpp"
#include "core/runtime/reproduction.hpp"
#include "core/signal/differentiation.hpp"
#include "plugins.hpp"

namespace {

/// Three demonstrations of x = a sin(s), y = b sin(2s), s in [0, 2π], 400 samples 0.01 s apart,
/// with a and b varying a little between demonstrations.
mimic::DemoSet figure_eight() {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  mimic::DemoSet set;
  const int T = 400;
  for (int m = 0; m < 3; ++m) {
    const double a = 1.0 + 0.03 * n(rng), b = 0.5 + 0.02 * n(rng);
    mimic::Demonstration d;
    d.t.resize(T);
    d.position.resize(2, T);
    for (int k = 0; k < T; ++k) {
      const double s = 2.0 * std::numbers::pi * k / (T - 1);
      d.t(k) = 0.01 * k;
      d.position.col(k) << a * std::sin(s), b * std::sin(2.0 * s);
    }
    d.velocity = mimic::central_differences(d.position, d.t);
    set.demos.push_back(d);
  }
  return set;
}

/// One reproduction of 400 steps of 0.01 s with an hmm of 10 states, through the loader.
mimic::Attempt reproduce_one(const std::string& encoder_config, const std::string& controller_id,
                             const mimic::DemoSet& demos, const mimic::ReproductionStart& start) {
  mimic::EncoderHandle encoder(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "hmm"),
                               "num_states = 10\n" + encoder_config);
  mimic::ControllerHandle controller(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, controller_id),
                                     "");
  mimic::RobotHandle robot(mimic::test::find_plugin(MIMIC_KIND_ROBOT, "point_mass"), "");
  encoder.fit(demos);
  mimic::ReproductionOptions o;
  o.dt = 0.01;
  o.steps = 400;
  o.duration = demos.mean_duration();  // as the host gives it to the controller
  o.sample_interval = o.dt;
  o.starts.push_back(start);
  return mimic::reproduce(encoder, controller, robot, o).front();
}

std::vector<Eigen::MatrixXd> positions_of(const mimic::DemoSet& demos) {
  std::vector<Eigen::MatrixXd> positions;
  for (const auto& d : demos.demos) positions.push_back(d.position);
  return positions;
}

struct Outcome {
  double m2 = 0;
  double min_x = 0, max_x = 0;
};

Outcome reproduce_eight(const std::string& weights, const mimic::DemoSet& demos) {
  const auto attempt =
      reproduce_one("weights = \"" + weights + "\"", "adaptive_pd", demos,
                    {demos.demos[0].position.col(0), demos.demos[0].velocity.col(0), 0});
  Outcome out;
  out.m2 = mimic::metric_m2(attempt.position, positions_of(demos));
  out.min_x = attempt.position.row(0).minCoeff();
  out.max_x = attempt.position.row(0).maxCoeff();
  return out;
}

double demos_spread_m2(const mimic::DemoSet& demos) {
  double s = 0;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    std::vector<Eigen::MatrixXd> others;
    for (std::size_t j = 0; j < demos.size(); ++j)
      if (j != i) others.push_back(demos.demos[j].position);
    s += mimic::metric_m2(demos.demos[i].position, others);
  }
  return s / static_cast<double>(demos.size());
}

}  // namespace

TEST(HmmCrossing, ForwardWeightsReproduceTheWholeFigureEight) {
  const auto demos = figure_eight();
  const Outcome forward = reproduce_eight("forward", demos);
  // Both lobes are visited (the demonstrations reach |x| = 1 on each side)...
  EXPECT_LT(forward.min_x, -0.8);
  EXPECT_GT(forward.max_x, 0.8);
  // ...along the demonstrated path: the DTW-aligned error stays within five times the
  // demonstrations' own spread (how far one demonstration is from the others, same metric).
  // Averaging the two branches at the crossing, as spatial weights do, costs about 50 times it.
  const double spread = demos_spread_m2(demos);
  EXPECT_LT(forward.m2, 5.0 * spread) << "spread " << spread;
  // Spatial weights are allowed to fail here; they must still run and stay finite.
  const Outcome spatial = reproduce_eight("spatial", demos);
  EXPECT_TRUE(std::isfinite(spatial.m2));
  std::printf("figure eight, K = 10: M2 forward %.4f, spatial %.4f, demonstrations %.4f\n",
              forward.m2, spatial.m2, spread);
}

namespace {

struct FromStart {
  double m2 = 0;
  double end_distance = 0;  ///< from the last sample to the nearest demonstrated sample
};

FromStart from_start(const std::string& controller_id, const mimic::DemoSet& demos,
                     const Eigen::Vector2d& start) {
  const auto attempt = reproduce_one("", controller_id, demos, {start, Eigen::VectorXd(), -1});
  double nearest = INFINITY;
  for (const auto& d : demos.demos)
    nearest =
        std::min(nearest, (d.position.colwise() - attempt.position.col(attempt.position.cols() - 1))
                              .colwise()
                              .norm()
                              .minCoeff());
  return {mimic::metric_m2(attempt.position, positions_of(demos)), nearest};
}

}  // namespace

// Figs. 1-2: from a start the demonstrations did not cover (above the figure, outside W), the
// extended model (adaptive PD, Eq. 3-4) comes back to the demonstrated path; the basic model
// (velocity controller, Eq. 1) is only asked to run.
TEST(HmmExtendedModel, ReturnsToTheDemonstrationsFromAnUncoveredStart) {
  const auto demos = figure_eight();
  const Eigen::Vector2d start(0.0, 0.9);
  const FromStart extended = from_start("adaptive_pd", demos, start);
  const FromStart basic = from_start("velocity", demos, start);
  std::printf(
      "uncovered start: M2 extended %.3f (ends %.3f from the path), basic %.3f (ends %.3f)\n",
      extended.m2, extended.end_distance, basic.m2, basic.end_distance);
  // It ends on the path (within a tenth of the figure's half-height of 0.5)...
  EXPECT_LT(extended.end_distance, 0.05);
  // ...and follows it better than the basic model does from the same start.
  EXPECT_LT(extended.m2, basic.m2);
  EXPECT_TRUE(std::isfinite(basic.m2));
}
