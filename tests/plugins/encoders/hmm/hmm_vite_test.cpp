// Sec. III on VITE data (D = 2 and D = 7, K = 4): reproductions from the demonstrations'
// starts, with the extended control model (adaptive PD, Eq. 3-4) and every other setting at
// its default, stay near the demonstrations and come to rest at their end, on eight datasets
// (seeds 1-8) so that one lucky dataset proves nothing.
//
// Thresholds, relative to the demonstrations' own spread (the same metric for one
// demonstration against the other two; 1 = "as close as another demonstration"):
// - the median attempt scores at most 1.5 and no attempt above 2.5 (issue 10). An attempt that
//   leaves the demonstrations (a state whose linear system diverges, or a forward variable that
//   stalls in a state) scores tens to thousands.
// Measured (seeds 1-8): D = 2 median 0.76 (M1) / 0.65 (M2), worst 1.05 / 1.04; D = 7 median 0.74
// / 0.67, worst 0.97 / 0.95 (with observation_outside = "read", the default before: worst
// 1.21 / 1.24 and 0.93 / 0.91). With duration = "demonstrated" (a_ii times the durations' survival,
// the default until the semi-Markov durations): D = 2 0.95 / 0.78, worst 1.76 / 1.14; D = 7
// 0.79 / 0.69, worst 1.04 / 0.80. With the ridge of 10⁻² of the data's variance and no bound on
// the states' expansion (the defaults until the per-state ridge): D = 2 1.08 / 0.79, worst
// 2.18 / 1.46; D = 7 0.92 / 0.79, worst 1.44 / 0.96. Before issue 10 (ergodic topology, the
// paper's forward variable, no convergence) D = 2 scored 2.2 / 2.1, worst 4.3 / 6.0, and D = 7
// 1.1 / 0.9, worst 3.4 / 3.4.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "demo_path.hpp"
#include "vite_evaluation.hpp"

namespace {

void expect_near_demonstrations(int dims) {
  mimic::test::ViteCase c;
  c.encoder = "hmm";
  c.encoder_config = "num_states = 4";
  c.dims = dims;
  mimic::test::expect_vite_thresholds(c, 1.5, 2.5);
}

// Run for three times the demonstrations' duration, every reproduction comes to rest at their
// mean end point (convergence = "terminal"): within 5 % of the extent, at a speed below 10⁻³
// extents per second. Measured (seeds 1-8): at most 5·10⁻⁵ of the extent away, at most 4·10⁻⁴
// extents/s, in D = 2, 3, 7 and 14.
void expect_rest_at_the_end(int dims) {
  mimic::test::ViteCase c;
  c.encoder = "hmm";
  c.encoder_config = "num_states = 4";
  c.dims = dims;
  c.duration_factor = 3.0;
  const auto s = mimic::test::evaluate_on_vite(c, 1, mimic::test::kViteSeeds);
  ASSERT_EQ(s.end_distance.size(), 3u * mimic::test::kViteSeeds);
  std::printf("D = %d: end distance / extent at most %.2g, end speed / extent at most %.2g /s\n",
              dims, mimic::test::ViteScores::max(s.end_distance),
              mimic::test::ViteScores::max(s.end_speed));
  for (std::size_t a = 0; a < s.end_distance.size(); ++a) {
    EXPECT_LT(s.end_distance[a], 0.05) << "attempt " << a;
    EXPECT_LT(s.end_speed[a], 1e-3) << "attempt " << a;
  }
}

// Issue 10: the median M1 is within 1.2 times DMP's, with DMP as the paper pairs it (4 kernels,
// fixed critically damped gains). Measured: D = 2 hmm 0.76, dmp 0.66 (1.16 times); D = 7 hmm
// 0.74, dmp 0.67 (1.11 times). With duration = "demonstrated" 1.43 and 1.18 times: a_ii leaked
// weight into the next state from the first step, and GMR's blend of the velocities ahead of
// the robot cut the motion's corners.
void expect_median_m1_within_1_2_times_dmps(int dims) {
  if (mimic::test::kViteSeeds != 8) GTEST_SKIP() << "needs the eight datasets";
  mimic::test::ViteCase hmm;
  hmm.encoder = "hmm";
  hmm.encoder_config = "num_states = 4";
  hmm.dims = dims;
  mimic::test::ViteCase dmp;
  dmp.encoder = "dmp";
  dmp.encoder_config = "num_basis = 4\nkv = 25.0";
  dmp.controller_config = "gain = \"fixed\"\nkv = 25.0\nkp = 156.25";
  dmp.dims = dims;
  const double h = mimic::test::ViteScores::median(mimic::test::evaluate_on_vite(hmm, 1, 8).m1);
  const double d = mimic::test::ViteScores::median(mimic::test::evaluate_on_vite(dmp, 1, 8).m1);
  std::printf("D = %d: median M1 / spread hmm %.3f, dmp %.3f (%.2f times)\n", dims, h, d, h / d);
  EXPECT_LE(h, 1.2 * d);
}

}  // namespace

TEST(HmmVite, In2DTheMedianM1IsWithin1Point2TimesDmps) {
  expect_median_m1_within_1_2_times_dmps(2);
}

TEST(HmmVite, In7DTheMedianM1IsWithin1Point2TimesDmps) {
  expect_median_m1_within_1_2_times_dmps(7);
}

TEST(HmmVite, ReproductionsFollowTheDemonstrationsIn2D) { expect_near_demonstrations(2); }

TEST(HmmVite, ReproductionsFollowTheDemonstrationsIn7D) { expect_near_demonstrations(7); }

TEST(HmmVite, ReproductionsComeToRestAtTheEndIn2D) { expect_rest_at_the_end(2); }

TEST(HmmVite, ReproductionsComeToRestAtTheEndIn7D) { expect_rest_at_the_end(7); }

// In 14-D the log-density gap between states is seven times the 2-D one: with β = K / T̄ not
// scaled by 2 / D, seed 8's second attempt strays, the position evidence holds the forward
// variable in state 1 and the rollout ends 1.2 extents from the goal, still moving.
TEST(HmmVite, ReproductionsComeToRestAtTheEndIn14D) { expect_rest_at_the_end(14); }

namespace {

struct Uncovered {
  double m2 = 0;   ///< against the demonstrations
  double end = 0;  ///< distance from the last sample to the nearest demonstrated sample
};

/// From below-left of the demonstrations, 30 % of their extent outside their bounding box (so
/// outside W, whose margin is 25 %), with the basic or the extended model.
Uncovered from_outside(const mimic::DemoSet& demos, const std::string& controller_id,
                       const std::string& encoder_config = "num_states = 4",
                       const std::string& controller_config = "", double duration_factor = 1.0) {
  const Eigen::MatrixXd all = demos.all_positions();
  const Eigen::VectorXd lo = all.rowwise().minCoeff(), hi = all.rowwise().maxCoeff();
  const Eigen::VectorXd start = lo - 0.3 * (hi - lo);
  mimic::EncoderHandle encoder(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "hmm"), encoder_config);
  mimic::ControllerHandle controller(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, controller_id),
                                     controller_config);
  mimic::RobotHandle robot(mimic::test::find_plugin(MIMIC_KIND_ROBOT, "point_mass"), "");
  encoder.fit(demos);
  mimic::ReproductionOptions o;
  o.dt = demos.demos[0].t(1) - demos.demos[0].t(0);
  o.duration = demos.mean_duration();  // as the host gives it to the controller
  o.sample_interval = o.dt;
  o.starts.push_back({start, Eigen::VectorXd(), -1});
  o.steps = static_cast<int>(duration_factor * static_cast<double>(demos.demos[0].length()));
  const auto a = mimic::reproduce(encoder, controller, robot, o).front();
  std::vector<Eigen::MatrixXd> positions;
  for (const auto& d : demos.demos) positions.push_back(d.position);
  return {mimic::metric_m2(a.position, positions),
          mimic::test::distance_to_demonstrations(demos, a.position.col(a.position.cols() - 1))};
}

mimic::DemoSet vite(int dims, int seed) {
  mimic::ViteOptions vo;
  vo.dims = dims;
  vo.seed = static_cast<std::uint64_t>(seed);
  return mimic::generate_vite_dataset(vo).set;
}

// Figs. 1-2 on VITE data, with every setting at its default (kp_max = "auto", the paper's 2000 on
// these data): from a start the demonstrations did not cover, 30 % of their extent outside their
// box, the extended model (adaptive PD, Eq. 3-4) ends on the demonstrated path (closer to it than
// the path's own width) on every one of eight datasets, and follows it more closely than the basic
// model (the velocity controller, Eq. 1): its median M2 over the seeds is lower. Measured (seeds
// 1-8): the extended model ends 0.008-0.083 from the path in D = 2 (widths 0.11-0.21) and
// 0.069-0.17 in D = 7 (widths 0.31-0.42); its M2 is below the basic model's on 14 of the 16
// datasets (median 0.32 against 0.40 in D = 2, 0.66 against 0.79 in D = 7; on all 16 with
// duration = "demonstrated"). Before issue 10 the defaults
// ended 0.002-0.82 and 0.44-1.4 from the path, and only kp_max = 50000 with the weighted-centre
// target brought them onto it: the forward variable now gives way to the transitions where the
// robot has stayed in a state too long (duration, forward_likelihood_scale), and the last
// state's linear system ends at the goal (convergence).
void expect_back_on_the_path(int dims) {
  std::vector<double> extended_m2, basic_m2;
  for (int seed = 1; seed <= 8; ++seed) {
    const auto demos = vite(dims, seed);
    const double width = mimic::test::path_width(demos);
    const Uncovered extended = from_outside(demos, "adaptive_pd");
    const Uncovered basic = from_outside(demos, "velocity");
    std::printf(
        "D = %d seed %d: path width %.3f; extended M2 %.3f end %.3f; basic M2 %.3f end %.3f\n",
        dims, seed, width, extended.m2, extended.end, basic.m2, basic.end);
    EXPECT_LT(extended.end, width) << "seed " << seed;
    extended_m2.push_back(extended.m2);
    basic_m2.push_back(basic.m2);
  }
  EXPECT_LT(mimic::test::ViteScores::median(extended_m2),
            mimic::test::ViteScores::median(basic_m2));
}

}  // namespace

TEST(HmmVite, ExtendedModelComesBackOntoThePathFromAnUncoveredStartIn2D) {
  expect_back_on_the_path(2);
}

TEST(HmmVite, ExtendedModelComesBackOntoThePathFromAnUncoveredStartIn7D) {
  expect_back_on_the_path(7);
}

// A development aid, not a check: the uncovered start of the two tests above, for the hmm
// configuration "num_states = 4" + MIMIC_EVAL_ENCODER_CONFIG, over one and two demonstration
// durations (run with --gtest_also_run_disabled_tests).
TEST(HmmVite, DISABLED_PrintUncovered) {
  const char* config = std::getenv("MIMIC_EVAL_ENCODER_CONFIG");
  const std::string encoder_config = std::string("num_states = 4\n") + (config ? config : "");
  for (const int dims : {2, 7}) {
    std::vector<double> m2, m2_twice, end_twice;
    for (int seed = 1; seed <= 8; ++seed) {
      const auto demos = vite(dims, seed);
      const double width = mimic::test::path_width(demos);
      const Uncovered once = from_outside(demos, "adaptive_pd", encoder_config);
      const Uncovered twice = from_outside(demos, "adaptive_pd", encoder_config, "", 2.0);
      std::printf("D = %d seed %d: width %.3f; M2 %.3f end %.3f; at 2x M2 %.3f end %.3f\n", dims,
                  seed, width, once.m2, once.end, twice.m2, twice.end);
      m2.push_back(once.m2);
      m2_twice.push_back(twice.m2);
      end_twice.push_back(twice.end / width);
    }
    std::printf("D = %d: median M2 %.3f, at 2x %.3f; worst end at 2x %.2f widths\n", dims,
                mimic::test::ViteScores::median(m2), mimic::test::ViteScores::median(m2_twice),
                mimic::test::ViteScores::max(end_twice));
  }
}

// A development aid, not a check: median and worst M1 / M2 over the spread, seeds 1-8, for the
// hmm configuration in MIMIC_EVAL_ENCODER_CONFIG (another encoder named in MIMIC_EVAL_ENCODER,
// whose configuration is then all of MIMIC_EVAL_ENCODER_CONFIG; a TOML body, and the adaptive_pd
// one in MIMIC_EVAL_CONTROLLER_CONFIG) in D = 2, 3, 7 and 14 (or the dimensions listed in
// MIMIC_EVAL_DIMS), and the end distance after three durations (run with
// --gtest_also_run_disabled_tests).
TEST(HmmVite, DISABLED_PrintScores) {
  const char* config = std::getenv("MIMIC_EVAL_ENCODER_CONFIG");
  const char* controller_config = std::getenv("MIMIC_EVAL_CONTROLLER_CONFIG");
  const char* dims_list = std::getenv("MIMIC_EVAL_DIMS");
  const char* encoder = std::getenv("MIMIC_EVAL_ENCODER");
  std::vector<int> dims;
  for (const char* p = dims_list ? dims_list : "2,3,7,14"; *p;) {
    char* end = nullptr;
    dims.push_back(static_cast<int>(std::strtol(p, &end, 10)));
    p = *end ? end + 1 : end;
  }
  for (const int d : dims) {
    mimic::test::ViteCase c;
    c.encoder = encoder ? encoder : "hmm";
    c.encoder_config =
        (encoder ? std::string() : std::string("num_states = 4\n")) + (config ? config : "");
    c.controller_config = controller_config ? controller_config : "";
    c.dims = d;
    const auto s = mimic::test::evaluate_on_vite(c, 1, 8);
    c.duration_factor = 3.0;
    const auto rest = mimic::test::evaluate_on_vite(c, 1, 8);
    std::printf("D = %2d: M1 median %.3f worst %.2f; M2 median %.3f worst %.2f; end at 3x: %.2g\n",
                d, mimic::test::ViteScores::median(s.m1), mimic::test::ViteScores::max(s.m1),
                mimic::test::ViteScores::median(s.m2), mimic::test::ViteScores::max(s.m2),
                mimic::test::ViteScores::max(rest.end_distance));
  }
}
