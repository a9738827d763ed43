// Sec. III on VITE data (D = 2 and D = 7, K = 4): reproductions from the demonstrations'
// starts, with the extended control model (adaptive PD, Eq. 3-4), stay near the
// demonstrations, on eight datasets (seeds 1-8) so that one lucky dataset proves nothing.
//
// Thresholds, relative to the demonstrations' own spread (the same metric for one
// demonstration against the other two; 1 = "as close as another demonstration"):
// - the median attempt scores at most 3: K = 4 states are a coarse model of a 3-segment
//   VITE path, and the paper's Fig. 5 shows every method's M1 and M2 of the order of the
//   demonstrations' variation;
// - no attempt scores above 8: an attempt that leaves the demonstrations (a state whose
//   linear system diverges, which is what the covariance ridge guards against in high D)
//   scores tens to thousands.
// Measured (seeds 1-8, mean-variance ridge 1e-2): D = 2 median 2.2 (M1) / 2.1 (M2), worst 4.3
// / 6.0; D = 7 median 1.1 / 0.9, worst 3.4 / 3.4. With the ridge of 1e-6 D = 7 diverged: the
// worst attempt scored 145.
#include <gtest/gtest.h>

#include <cstdio>

#include "demo_path.hpp"
#include "vite_evaluation.hpp"

namespace {

void expect_near_demonstrations(int dims) {
  mimic::test::ViteCase c;
  c.encoder = "hmm";
  c.encoder_config = "num_states = 4";
  c.dims = dims;
  mimic::test::expect_vite_thresholds(c, 3.0, 8.0);
}

}  // namespace

TEST(HmmVite, ReproductionsFollowTheDemonstrationsIn2D) { expect_near_demonstrations(2); }

TEST(HmmVite, ReproductionsFollowTheDemonstrationsIn7D) { expect_near_demonstrations(7); }

// The stiff settings of the uncovered-start test below keep the covered reproductions within the
// same thresholds. Measured: D = 2 median 1.5 (M1) / 1.8 (M2), worst 4.2 / 5.6; D = 7 median
// 0.93 / 0.71, worst 1.9 / 1.9.
TEST(HmmVite, StiffSettingsFollowTheDemonstrations) {
  for (int dims : {2, 7}) {
    mimic::test::ViteCase c;
    c.encoder = "hmm";
    c.encoder_config = "num_states = 4\ntarget_position = \"weighted_centers\"";
    c.controller_config = "kp_max = 50000.0";
    c.dims = dims;
    mimic::test::expect_vite_thresholds(c, 3.0, 8.0);
  }
}

namespace {

struct Uncovered {
  double m2 = 0;   ///< against the demonstrations
  double end = 0;  ///< distance from the last sample to the nearest demonstrated sample
};

/// From below-left of the demonstrations, 30 % of their extent outside their bounding box (so
/// outside W, whose margin is 25 %), with the basic or the extended model.
Uncovered from_outside(const mimic::DemoSet& demos, const std::string& controller_id,
                       const std::string& encoder_config = "num_states = 4",
                       const std::string& controller_config = "") {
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
  o.steps = demos.demos[0].length();
  o.starts.push_back({start, Eigen::VectorXd(), -1});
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

// Figs. 1-2 on VITE data, with the paper's gains (κP_max = 2000) and the default target: from a
// start the demonstrations did not cover, the extended model (adaptive PD, Eq. 3-4) comes back
// towards them, and closer than the basic model (the velocity controller, Eq. 1) does, on every
// one of eight datasets. Measured (seeds 1-8): the extended model ends 0.002-0.82 (D = 2) and
// 0.44-1.37 (D = 7) from the nearest demonstrated sample, the basic one 0.009-3.2 and 0.97-6.2:
// at κP_max Δt = 6 /s the pull is slower than VITE's own dynamics (poles at -12.5 /s), so it is
// not always back *on* the path by the end (see the next test and the README).
void expect_extended_closer(int dims) {
  for (int seed = 1; seed <= 8; ++seed) {
    const auto demos = vite(dims, seed);
    const Uncovered extended = from_outside(demos, "adaptive_pd");
    const Uncovered basic = from_outside(demos, "velocity");
    std::printf("D = %d seed %d: extended M2 %.3f end %.3f; basic M2 %.3f end %.3f\n", dims, seed,
                extended.m2, extended.end, basic.m2, basic.end);
    EXPECT_LT(extended.m2, basic.m2) << "seed " << seed;
    EXPECT_LT(extended.end, basic.end) << "seed " << seed;
  }
}

// The same claim, *onto* the path: with a stiffness matched to VITE's time scale the extended
// model ends on the demonstrated path (closer to it than the path's own width) on all eight
// datasets, in 2-D and 7-D (the basic model is printed for comparison). The settings, both named
// options:
// - kp_max = 50000: κP_max Δt = 150 /s at Δt = 0.003 s, well above the data's poles at
//   -12.5 /s (the paper's 2000 gives 6 /s), and κP_max Δt² = 0.45, inside the Euler step's
//   stability limit of 2;
// - target_position = "weighted_centers": x̂ = Σ h_i μ_i^x stays put while the robot moves,
//   where the default GMR target moves with it along each state's position-velocity
//   correlation and weakens the pull (7-D seeds 7 and 8 end 0.62 and 0.47 with it).
// Measured (seeds 1-8): the extended model ends 0.02-0.09 (D = 2, widths 0.11-0.21) and
// 0.10-0.24 (D = 7, widths 0.31-0.42) from the path. These are not the defaults: on the slower
// human demonstrations (LASA, Δt = 0.00245 s) so stiff a pull stalls the robot behind the state
// it is in, which is the paper's warning about too high a κP (Sec. II-B).
void expect_extended_back_on_the_path(int dims) {
  for (int seed = 1; seed <= 8; ++seed) {
    const auto demos = vite(dims, seed);
    const double width = mimic::test::path_width(demos);
    const Uncovered extended =
        from_outside(demos, "adaptive_pd", "num_states = 4\ntarget_position = \"weighted_centers\"",
                     "kp_max = 50000.0");
    const Uncovered basic = from_outside(demos, "velocity");
    std::printf("D = %d seed %d: path width %.3f; extended ends %.3f, basic %.3f\n", dims, seed,
                width, extended.end, basic.end);
    EXPECT_LT(extended.end, width) << "seed " << seed;  // the basic model "may not": no claim
  }
}

}  // namespace

TEST(HmmVite, ExtendedModelComesBackFromAnUncoveredStartIn2D) { expect_extended_closer(2); }

TEST(HmmVite, ExtendedModelComesBackFromAnUncoveredStartIn7D) { expect_extended_closer(7); }

TEST(HmmVite, StiffExtendedModelEndsOnThePathFromAnUncoveredStartIn2D) {
  expect_extended_back_on_the_path(2);
}

TEST(HmmVite, StiffExtendedModelEndsOnThePathFromAnUncoveredStartIn7D) {
  expect_extended_back_on_the_path(7);
}
