#include <gtest/gtest.h>
#include <cstdlib>
#include "core/eval/metrics.hpp"
#include "demo_path.hpp"
#include "vite_evaluation.hpp"
using namespace mimic::test;
namespace {
mimic::DemoSet vite(int dims, int seed) {
  mimic::ViteOptions vo;
  vo.dims = dims;
  vo.seed = seed;
  return mimic::generate_vite_dataset(vo).set;
}
}  // namespace
TEST(Tmp, Measure) {
  const std::string e = std::getenv("ENC") ? std::getenv("ENC") : "";
  for (int dims : {2, 7}) {
    std::vector<double> m2s, ends, rel;
    for (int seed = 1; seed <= 8; ++seed) {
      auto demos = vite(dims, seed);
      const Eigen::MatrixXd all = demos.all_positions();
      const Eigen::VectorXd lo = all.rowwise().minCoeff(), hi = all.rowwise().maxCoeff();
      mimic::EncoderHandle enc(find_plugin(MIMIC_KIND_ENCODER, "hmm"), "num_states = 4\n" + e);
      mimic::ControllerHandle ctl(find_plugin(MIMIC_KIND_CONTROLLER, "adaptive_pd"), "");
      mimic::RobotHandle rob(find_plugin(MIMIC_KIND_ROBOT, "point_mass"), "");
      enc.fit(demos);
      mimic::ReproductionOptions o;
      o.dt = 0.003;
      o.steps = 2 * demos.demos[0].length();
      o.starts.push_back({Eigen::VectorXd(lo - 0.3 * (hi - lo)), Eigen::VectorXd(), -1});
      auto a = mimic::reproduce(enc, ctl, rob, o).front();
      std::vector<Eigen::MatrixXd> pos;
      for (auto& d : demos.demos) pos.push_back(d.position);
      m2s.push_back(mimic::metric_m2(a.position, pos));
      ends.push_back(distance_to_demonstrations(demos, a.position.col(a.position.cols() - 1)));
      const double w = path_width(demos);
      int cov = 0;
      for (int t = 0; t < pos[0].cols(); ++t)
        if ((a.position.colwise() - pos[0].col(t)).colwise().norm().minCoeff() < w) ++cov;
      rel.push_back(double(cov) / pos[0].cols());
    }
    std::printf(
        "D=%d uncovered: M2 med %.3f max %.3f; end max %.3f; path covered med %.2f min %.2f\n",
        dims, ViteScores::median(m2s), ViteScores::max(m2s), ViteScores::max(ends),
        ViteScores::median(rel), *std::min_element(rel.begin(), rel.end()));
  }
  int bad = 0;
  for (int seed = 1; seed <= 8; ++seed) {
    ViteCase h;
    h.encoder = "hmm";
    h.encoder_config = "num_states = 4\n" + e;
    h.dims = 14;
    h.duration_factor = 3;
    auto s = evaluate_on_vite(h, seed, seed);
    bad += ViteScores::max(s.end_distance) > 0.05;
  }
  std::printf("D=14 seeds not at the end: %d of 8\n", bad);
  ViteCase h;
  h.encoder = "hmm";
  h.encoder_config = "num_states = 4\n" + e;
  h.dims = 2;
  auto s = evaluate_on_vite(h, 1, 8);
  std::printf("D=2 f=1: M1 med %.2f max %.2f M2 med %.2f max %.2f\n", ViteScores::median(s.m1),
              ViteScores::max(s.m1), ViteScores::median(s.m2), ViteScores::max(s.m2));
  h.dims = 7;
  s = evaluate_on_vite(h, 1, 8);
  std::printf("D=7 f=1: M1 med %.2f max %.2f M2 med %.2f max %.2f\n", ViteScores::median(s.m1),
              ViteScores::max(s.m1), ViteScores::median(s.m2), ViteScores::max(s.m2));
}
