#include "core/eval/time_alignment.hpp"

#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/math/dtw.hpp"
#include "core/signal/differentiation.hpp"

namespace mimic {

namespace {

/// x (D x T at times t) at time tau, linearly; tau is clamped to [t_0, t_{T-1}].
Eigen::VectorXd interpolate(const Eigen::MatrixXd& x, const Eigen::VectorXd& t, double tau) {
  const Eigen::Index T = t.size();
  if (tau <= t(0)) return x.col(0);
  if (tau >= t(T - 1)) return x.col(T - 1);
  Eigen::Index lo = 0, hi = T - 1;  // t(lo) <= tau < t(hi)
  while (hi - lo > 1) {
    const Eigen::Index mid = (lo + hi) / 2;
    (t(mid) <= tau ? lo : hi) = mid;
  }
  const double a = (tau - t(lo)) / (t(hi) - t(lo));
  return (1.0 - a) * x.col(lo) + a * x.col(hi);
}

/// τ_k for every reference sample k: the mean time of the demonstration's samples paired with
/// k, smoothed by a centred moving average of `window` samples, the two ends kept.
Eigen::VectorXd warp(const DtwResult& path, Eigen::Index reference_length,
                     const Eigen::VectorXd& t_demo, int window) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(reference_length);
  Eigen::VectorXd count = Eigen::VectorXd::Zero(reference_length);
  for (const auto& [k, j] : path.path) {
    sum(k) += t_demo(j);
    count(k) += 1.0;
  }
  const Eigen::VectorXd tau = sum.cwiseQuotient(count);  // every k is on the path
  Eigen::VectorXd smooth = tau;
  const Eigen::Index h = window / 2;
  for (Eigen::Index k = 1; k + 1 < reference_length; ++k) {
    const Eigen::Index a = std::max<Eigen::Index>(0, k - h);
    const Eigen::Index b = std::min<Eigen::Index>(reference_length - 1, k + h);
    smooth(k) = tau.segment(a, b - a + 1).mean();
  }
  return smooth;
}

}  // namespace

int medoid_demonstration(const DemoSet& demos) {
  const std::size_t M = demos.size();
  int best = 0;
  double best_cost = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < M; ++m) {
    double cost = 0;
    for (std::size_t n = 0; n < M; ++n)
      if (n != m) cost += dtw_distance(demos.demos[m].position, demos.demos[n].position).cost;
    if (cost < best_cost) {
      best_cost = cost;
      best = static_cast<int>(m);
    }
  }
  return best;
}

Alignment align_demonstrations(const DemoSet& demos, const AlignmentOptions& options) {
  if (demos.empty()) throw Error("align_demonstrations: no demonstrations", ErrorKind::argument);
  if (options.iterations < 1 || options.smoothing < 1)
    throw Error("align_demonstrations: iterations and smoothing must be >= 1", ErrorKind::argument);
  for (std::size_t m = 0; m < demos.size(); ++m)
    if (demos.demos[m].length() < 2)
      throw Error("align_demonstrations: demonstration " + std::to_string(m + 1) + " has " +
                      std::to_string(demos.demos[m].length()) + " sample(s), need >= 2",
                  ErrorKind::argument);

  Alignment out;
  out.reference = medoid_demonstration(demos);
  const Demonstration& medoid = demos.demos[static_cast<std::size_t>(out.reference)];
  const Eigen::Index T = medoid.length();
  Eigen::MatrixXd reference = medoid.position;
  std::vector<Eigen::MatrixXd> aligned(demos.size());
  for (int it = 0; it < options.iterations; ++it) {
    for (std::size_t m = 0; m < demos.size(); ++m) {
      const Demonstration& d = demos.demos[m];
      const Eigen::VectorXd tau = warp(dtw(reference, d.position), T, d.t, options.smoothing);
      aligned[m].resize(d.dim(), T);
      for (Eigen::Index k = 0; k < T; ++k) aligned[m].col(k) = interpolate(d.position, d.t, tau(k));
    }
    reference.setZero();  // the DTW barycentre of this iteration
    for (const auto& a : aligned) reference += a;
    reference /= static_cast<double>(aligned.size());
  }
  out.aligned.source = demos.source + " (DTW-aligned)";
  for (std::size_t m = 0; m < demos.size(); ++m) {
    Demonstration a;
    a.t = medoid.t;
    a.position = aligned[m];
    a.velocity = central_differences(a.position, a.t);
    a.label = demos.demos[m].label;
    out.aligned.demos.push_back(std::move(a));
  }
  return out;
}

}  // namespace mimic
