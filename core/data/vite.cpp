// VITE synthetic data generator, Sec. III-A (see vite.hpp).
#include "core/data/vite.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/data/random.hpp"
#include "core/data/validate.hpp"

namespace mimic {
namespace {

std::string describe(const ViteOptions& o) {
  std::ostringstream s;
  s << "vite(dims=" << o.dims << ", demos=" << o.demos << ", keypoints=" << o.keypoints
    << ", seed=" << o.seed << ", noise=" << o.noise << ")";
  return s.str();
}

// Integrates one demonstration through the keypoints (columns of `kp_points`, D x K).
Demonstration integrate(const ViteOptions& o, const Eigen::MatrixXd& kp_points) {
  const Eigen::Index D = kp_points.rows();
  const Eigen::Index K = kp_points.cols();
  const Eigen::Index T = vite_sample_count(o);
  const double kv = o.kv;
  const double kp = kv * kv / 4.0;  // critical damping
  Demonstration demo;
  demo.t.resize(T);
  demo.position.resize(D, T);
  demo.velocity.resize(D, T);
  Eigen::VectorXd x = kp_points.col(0);
  Eigen::VectorXd v = Eigen::VectorXd::Zero(D);
  demo.t(0) = 0.0;
  demo.position.col(0) = x;
  demo.velocity.col(0) = v;
  for (Eigen::Index k = 1; k < T; ++k) {
    // Iteration k targets keypoint 1 + ceil(k / n) (0-based), the last one once reached.
    const Eigen::Index target = std::min<Eigen::Index>(1 + (k - 1) / o.steps_per_keypoint, K - 1);
    const Eigen::VectorXd a = (kp_points.col(target) - x) * kp - v * kv;
    v += a * o.dt;
    x += v * o.dt;
    demo.t(k) = static_cast<double>(k) * o.dt;
    demo.position.col(k) = x;
    demo.velocity.col(k) = v;
  }
  return demo;
}

}  // namespace

void validate_vite_options(const ViteOptions& o) {
  std::ostringstream s;
  s << "vite: ";
  if (o.dims < 1) {
    s << "dims = " << o.dims << " (expected >= 1)";
  } else if (o.demos < 1) {
    s << "demos = " << o.demos << " (expected >= 1)";
  } else if (o.keypoints < 2) {
    s << "keypoints = " << o.keypoints << " (expected >= 2: a start and a target)";
  } else if (!(o.dt > 0.0) || !std::isfinite(o.dt)) {
    s << "dt = " << o.dt << " (expected a finite dt > 0)";
  } else if (!(o.kv > 0.0) || !std::isfinite(o.kv)) {
    s << "kv = " << o.kv << " (expected a finite kv > 0)";
  } else if (!(o.noise >= 0.0) || !std::isfinite(o.noise)) {
    s << "noise = " << o.noise << " (expected a finite noise >= 0)";
  } else if (o.steps_per_keypoint < 1) {
    s << "steps_per_keypoint = " << o.steps_per_keypoint << " (expected >= 1)";
  } else if (o.settle_steps < 0) {
    s << "settle_steps = " << o.settle_steps << " (expected >= 0)";
  } else {
    return;
  }
  throw Error(s.str());
}

std::int64_t vite_sample_count(const ViteOptions& o) {
  validate_vite_options(o);
  return 1 + static_cast<std::int64_t>(o.keypoints - 1) * o.steps_per_keypoint + o.settle_steps;
}

ViteDataset generate_vite_dataset(const ViteOptions& o) {
  validate_vite_options(o);
  std::mt19937_64 rng(o.seed);
  ViteDataset out;
  // Keypoints X_k ~ U(0, 1)^D.
  out.keypoints.resize(o.dims, o.keypoints);
  for (int k = 0; k < o.keypoints; ++k) {
    for (int d = 0; d < o.dims; ++d) out.keypoints(d, k) = uniform01(rng);
  }
  out.set.source = describe(o);
  for (int m = 0; m < o.demos; ++m) {
    // Each demonstration: every keypoint coordinate plus N(0, noise^2).
    Eigen::MatrixXd perturbed = out.keypoints;
    for (int k = 0; k < o.keypoints; ++k) {
      for (int d = 0; d < o.dims; ++d) perturbed(d, k) += o.noise * standard_normal(rng);
    }
    Demonstration demo = integrate(o, perturbed);
    demo.label = "vite demo " + std::to_string(m + 1);
    out.set.demos.push_back(std::move(demo));
    out.demo_keypoints.push_back(std::move(perturbed));
  }
  validate_demo_set(out.set, out.set.source);
  return out;
}

DemoSet generate_vite(const ViteOptions& options) {
  return std::move(generate_vite_dataset(options).set);
}

std::vector<Eigen::MatrixXd> vite_keypoints(const ViteOptions& options) {
  return std::move(generate_vite_dataset(options).demo_keypoints);
}

}  // namespace mimic
