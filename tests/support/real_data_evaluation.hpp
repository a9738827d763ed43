// Held-out rollouts on the real human demonstrations of ../shared/data (LASA handwriting, the
// pbdlib letters), for encoder tests: fit on some demonstrations of a file, roll out from the
// starts of the others for a multiple of their duration, and measure what a user sees at the
// end: how far from the demonstrations' end point the robot comes to rest, how fast it still
// moves, and how far along the demonstrated path it got. Everything goes through the loader,
// as the host does.
//
// Protocol (lasa-reference.md, issue 10): LASA demos 1-4 train, 5-7 test, positions
// sub-sampled by 2; letters 1-3 train, 4-5 test. The rollout runs at the training data's median
// sample interval for `duration_factor` times the longest test demonstration, starting at the
// test demonstration's first sample with its velocity.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/data/mat_loader.hpp"
#include "core/math/dtw.hpp"
#include "core/runtime/data_source.hpp"
#include "core/runtime/reproduction.hpp"
#include "demo_path.hpp"
#include "plugins.hpp"

namespace mimic::test {

struct RealDataCase {
  std::string encoder = "hmm";
  std::string encoder_config;
  std::string controller = "adaptive_pd";
  std::string controller_config;
  double duration_factor = 3.0;
};

/// One held-out rollout.
struct Rollout {
  std::string shape;        ///< file stem
  int test_demo = 0;        ///< 1-based index in the file
  double extent = 0;        ///< largest side of the training demonstrations' bounding box
  int num_components = 0;   ///< K of the fitted model
  double end_distance = 0;  ///< ||x_T - goal||, goal = mean of the training end points
  double end_speed = 0;     ///< ||ẋ_T||
  double dtwd = 0;          ///< DTW distance (sum along the path) to its test demonstration
  /// How far along the test demonstration the rollout got: the largest index of the
  /// demonstration that DTW pairs with a rollout sample closer to it than 5 % of the extent,
  /// over the demonstration's length (1 = reached its end).
  double progress = 0;
  /// When the rollout first came within 5 % of the extent of the goal, in test-demonstration
  /// durations (infinity if it never did). A rollout that stalls on the way arrives late or never.
  double arrival = 0;
};

/// Fits `c` on `train` and rolls out from every demonstration of `test`.
inline std::vector<Rollout> held_out_rollouts(const RealDataCase& c, const DemoSet& train,
                                              const DemoSet& test, const std::string& shape,
                                              const std::vector<int>& test_indices) {
  EncoderHandle encoder(find_plugin(MIMIC_KIND_ENCODER, c.encoder), c.encoder_config);
  ControllerHandle controller(find_plugin(MIMIC_KIND_CONTROLLER, c.controller),
                              c.controller_config);
  RobotHandle robot(find_plugin(MIMIC_KIND_ROBOT, "point_mass"), "");
  encoder.fit(train);
  const int K = encoder.info().num_components;

  const Eigen::VectorXd goal = train.mean_end();
  const double scale = extent(train);

  ReproductionOptions o;
  o.dt = median_sample_interval(train);  // the host's reproduction.dt = "data"
  o.duration = train.mean_duration();    // as the host gives it to the controller
  o.sample_interval = o.dt;
  Eigen::Index longest = 0;
  for (const auto& d : test.demos) longest = std::max(longest, d.length());
  o.steps = static_cast<int64_t>(c.duration_factor * static_cast<double>(longest));
  for (const auto& d : test.demos) o.starts.push_back({d.position.col(0), d.velocity.col(0), -1});

  std::vector<Rollout> out;
  const auto attempts = reproduce(encoder, controller, robot, o);
  for (std::size_t a = 0; a < attempts.size(); ++a) {
    const Eigen::MatrixXd& x = attempts[a].position;
    const Eigen::MatrixXd& demo = test.demos[a].position;
    Rollout r;
    r.shape = shape;
    r.test_demo = test_indices[a];
    r.extent = scale;
    r.num_components = K;
    r.end_distance = (x.rightCols(1) - goal).norm();
    r.end_speed = attempts[a].velocity.rightCols(1).norm();
    const DtwResult w = dtw(x, demo);
    r.dtwd = w.cost;
    Eigen::Index reached = 0;
    for (const auto& [i, j] : w.path)
      if ((x.col(i) - demo.col(j)).norm() < 0.05 * scale) reached = std::max(reached, j);
    r.progress = static_cast<double>(reached + 1) / static_cast<double>(demo.cols());
    r.arrival = INFINITY;
    for (Eigen::Index k = 0; k < x.cols(); ++k)
      if ((x.col(k) - goal).norm() < 0.05 * scale) {
        r.arrival = static_cast<double>(k) / static_cast<double>(demo.cols());
        break;
      }
    out.push_back(r);
  }
  return out;
}

/// The .mat files of ../shared/data/<folder>, sorted; empty when the folder is absent.
inline std::vector<std::filesystem::path> shared_mat_files(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  const auto root = shared_data_dir();
  if (root.empty() || !std::filesystem::is_directory(root / folder)) return files;
  for (const auto& e : std::filesystem::directory_iterator(root / folder))
    if (e.path().extension() == ".mat") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// Every LASA shape: demos 1-4 train, 5-7 test, sub-sampled by 2.
inline std::vector<Rollout> lasa_rollouts(const RealDataCase& c) {
  std::vector<Rollout> all;
  for (const auto& f : shared_mat_files("lasa")) {
    MatOptions train_o, test_o;
    train_o.demos = {1, 2, 3, 4};
    test_o.demos = {5, 6, 7};
    train_o.subsample = test_o.subsample = 2;
    const auto r = held_out_rollouts(c, load_lasa(f, train_o), load_lasa(f, test_o),
                                     f.stem().string(), test_o.demos);
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

/// Every letter: demos 1-3 train, 4-5 test.
inline std::vector<Rollout> letters_rollouts(const RealDataCase& c) {
  std::vector<Rollout> all;
  for (const auto& f : shared_mat_files("letters")) {
    MatOptions train_o, test_o;
    train_o.demos = {1, 2, 3};
    test_o.demos = {4, 5};
    const auto r = held_out_rollouts(c, load_letters(f, train_o), load_letters(f, test_o),
                                     f.stem().string(), test_o.demos);
    all.insert(all.end(), r.begin(), r.end());
  }
  return all;
}

inline void print_rollouts(const char* title, const std::vector<Rollout>& rollouts) {
  std::printf("%s\n%-18s %4s %10s %10s %10s %8s %8s %3s %7s\n", title, "shape", "demo", "end_dist",
              "end_speed", "dtwd", "progress", "extent", "K", "arrival");
  for (const auto& r : rollouts)
    std::printf("%-18s %4d %10.4g %10.4g %10.4g %8.2f %8.3g %3d %7.2f\n", r.shape.c_str(),
                r.test_demo, r.end_distance, r.end_speed, r.dtwd, r.progress, r.extent,
                r.num_components, r.arrival);
}

}  // namespace mimic::test
