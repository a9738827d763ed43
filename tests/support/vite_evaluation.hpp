// The systematic evaluation of Sec. III on synthetic VITE data, for encoder tests: fit an
// encoder on M = 3 demonstrations, reproduce from every demonstration's start with a
// controller and the point-mass robot (all through the loader), and score each attempt by M1
// and M2 *relative to the demonstrations' own spread*, the same metric computed for one
// demonstration against the others. A reproduction that is as close to the demonstrations
// as they are to each other scores 1.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "core/data/vite.hpp"
#include "core/eval/metrics.hpp"
#include "core/runtime/reproduction.hpp"
#include "demo_path.hpp"
#include "plugins.hpp"

namespace mimic::test {

struct ViteScores {
  std::vector<double> m1;  ///< M1 of each attempt / the demonstrations' M1 spread
  std::vector<double> m2;  ///< M2 of each attempt / the demonstrations' M2 spread
  std::vector<double> m3;  ///< M3 of each attempt / the demonstrations' mean jerk
  /// ||x_T - mean end of the demonstrations|| / the demonstrations' extent (largest box side)
  std::vector<double> end_distance;
  std::vector<double> end_speed;  ///< ||ẋ_T|| / extent (1/s)

  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
  }
  static double max(const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  }
};

struct ViteCase {
  std::string encoder;  ///< plugin id
  std::string encoder_config;
  std::string controller = "adaptive_pd";
  std::string controller_config;
  int dims = 2;
  double duration_factor = 1.0;  ///< the rollout lasts this many demonstration lengths
};

/// The demonstrations' spread under `metric`: each against the others, averaged.
template <class Metric>
double demos_spread(const std::vector<Eigen::MatrixXd>& positions, Metric metric) {
  double s = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    std::vector<Eigen::MatrixXd> others;
    for (std::size_t j = 0; j < positions.size(); ++j)
      if (j != i) others.push_back(positions[j]);
    s += metric(positions[i], others);
  }
  return s / static_cast<double>(positions.size());
}

/// Every attempt of every seed in [first_seed, last_seed], at the data's dt and length.
inline ViteScores evaluate_on_vite(const ViteCase& c, int first_seed, int last_seed) {
  ViteScores scores;
  for (int seed = first_seed; seed <= last_seed; ++seed) {
    ViteOptions vo;
    vo.dims = c.dims;
    vo.seed = static_cast<std::uint64_t>(seed);
    const DemoSet demos = generate_vite_dataset(vo).set;
    std::vector<Eigen::MatrixXd> positions;
    for (const auto& d : demos.demos) positions.push_back(d.position);

    EncoderHandle encoder(find_plugin(MIMIC_KIND_ENCODER, c.encoder), c.encoder_config);
    ControllerHandle controller(find_plugin(MIMIC_KIND_CONTROLLER, c.controller),
                                c.controller_config);
    RobotHandle robot(find_plugin(MIMIC_KIND_ROBOT, "point_mass"), "");
    encoder.fit(demos);
    ReproductionOptions o;
    o.dt = vo.dt;
    o.duration = demos.mean_duration();  // as the host gives it to the controller
    o.sample_interval = o.dt;
    o.steps =
        static_cast<int64_t>(c.duration_factor * static_cast<double>(positions.front().cols()));
    for (int m = 0; m < static_cast<int>(demos.size()); ++m)
      o.starts.push_back({demos.demos[static_cast<std::size_t>(m)].position.col(0),
                          demos.demos[static_cast<std::size_t>(m)].velocity.col(0), m});
    const double spread1 = demos_spread(positions, metric_m1);
    const double spread2 = demos_spread(positions, metric_m2);
    const double jerk = mean_demo_jerk(positions, vo.dt);
    const double scale = extent(demos);
    const Eigen::VectorXd end = demos.mean_end();
    for (const auto& a : reproduce(encoder, controller, robot, o)) {
      scores.end_distance.push_back((a.position.rightCols(1) - end).norm() / scale);
      scores.end_speed.push_back(a.velocity.rightCols(1).norm() / scale);
      scores.m1.push_back(metric_m1(a.position, positions) / spread1);
      scores.m2.push_back(metric_m2(a.position, positions) / spread2);
      scores.m3.push_back(metric_m3(a.position, vo.dt) / jerk);
    }
  }
  return scores;
}

/// How many seeds the quality evaluations run: 8, and 1 in the sanitizer build (a Debug build
/// with Eigen's assertions, 10-50 times slower: lwpr's 7-D fits took 234 s of CI's sanitizer
/// suite with 2), where the same code paths run under ASan and UBSan while the Release build
/// asserts the figures over all eight.
#ifdef MIMIC_SANITIZE_BUILD
inline constexpr int kViteSeeds = 1;
#else
inline constexpr int kViteSeeds = 8;
#endif

/// Evaluates seeds 1-8 and asserts the median and the worst attempt of M1 and M2 (relative to
/// the demonstrations' spread) against the thresholds; prints the figures. Returns the scores.
/// With kViteSeeds = 1 only the worst is asserted (the worst of one seed is at most the worst
/// of eight; its median is not the median of eight).
inline ViteScores expect_vite_thresholds(const ViteCase& c, double median_at_most,
                                         double worst_at_most) {
  const ViteScores s = evaluate_on_vite(c, 1, kViteSeeds);
  std::printf(
      "%s D = %d: M1 / spread median %.2f max %.2f; M2 median %.2f max %.2f; M3 / demos "
      "median %.2f\n",
      c.encoder.c_str(), c.dims, ViteScores::median(s.m1), ViteScores::max(s.m1),
      ViteScores::median(s.m2), ViteScores::max(s.m2), ViteScores::median(s.m3));
  EXPECT_EQ(s.m1.size(), 3u * kViteSeeds);
  if (kViteSeeds == 8) {
    EXPECT_LE(ViteScores::median(s.m1), median_at_most);
    EXPECT_LE(ViteScores::median(s.m2), median_at_most);
  }
  EXPECT_LE(ViteScores::max(s.m1), worst_at_most);
  EXPECT_LE(ViteScores::max(s.m2), worst_at_most);
  return s;
}

}  // namespace mimic::test
