// A rollout against its demonstration over the demonstration's duration (demo_comparison.hpp).
#include "core/eval/demo_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "core/common/error.hpp"
#include "core/eval/metrics.hpp"
#include "core/eval/swept_area.hpp"
#include "core/math/dtw.hpp"

namespace mimic {
namespace {

/// The median of the demonstration's sample intervals (s); 0 for one sample.
double median_interval(const Eigen::VectorXd& t) {
  if (t.size() < 2) return 0.0;
  std::vector<double> dt(static_cast<std::size_t>(t.size() - 1));
  for (Eigen::Index k = 1; k < t.size(); ++k) dt[static_cast<std::size_t>(k - 1)] = t(k) - t(k - 1);
  std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
  return dt[dt.size() / 2];
}

}  // namespace

Eigen::MatrixXd sample_at(const Eigen::VectorXd& t, const Eigen::MatrixXd& x,
                          const Eigen::VectorXd& times) {
  Eigen::MatrixXd out(x.rows(), times.size());
  Eigen::Index k = 0;  // times are visited in order when increasing; any order works
  for (Eigen::Index i = 0; i < times.size(); ++i) {
    const double tau = times(i);
    if (tau <= t(0)) {
      out.col(i) = x.col(0);
      continue;
    }
    if (tau >= t(t.size() - 1)) {
      out.col(i) = x.col(t.size() - 1);
      continue;
    }
    if (k >= t.size() - 1 || t(k) > tau) k = 0;
    while (t(k + 1) < tau) ++k;  // t(k) <= tau <= t(k + 1)
    const double u = (tau - t(k)) / (t(k + 1) - t(k));
    out.col(i) = (1.0 - u) * x.col(k) + u * x.col(k + 1);
  }
  return out;
}

Eigen::Index motion_end(const Eigen::MatrixXd& velocity, double rest_speed) {
  Eigen::Index end = velocity.cols();
  while (end > 0 && velocity.col(end - 1).norm() < rest_speed) --end;
  return end;
}

DemoComparison compare_with_demonstration(const RolloutTrack& r, const Demonstration& demo,
                                          double rest_speed) {
  const Eigen::Index T = r.t.size();
  if (T < 1 || r.position.cols() != T || r.velocity.cols() != T || demo.length() < 1 ||
      r.position.rows() != demo.dim() || r.velocity.rows() != demo.dim()) {
    std::ostringstream s;
    s << "comparison with " << (demo.label.empty() ? "a demonstration" : demo.label)
      << ": the rollout is " << r.position.rows() << " x " << r.position.cols() << " (" << T
      << " times) and the demonstration " << demo.dim() << " x " << demo.length()
      << " (expected the same D and at least one sample each)";
    throw Error(s.str());
  }
  if (!(rest_speed >= 0.0) || !std::isfinite(rest_speed))
    throw Error("comparison with a demonstration: rest speed " + std::to_string(rest_speed) +
                " (expected a finite speed >= 0)");

  DemoComparison c;
  const double duration = demo.t(demo.length() - 1) - demo.t(0);
  const double end = r.t(T - 1);
  // The demonstration's samples whose time the rollout reached (a little slack for rounding
  // of k · Δt against t_k - t_0).
  const double slack = 1e-9 * std::max(1.0, duration);
  Eigen::Index n = 0;
  while (n < demo.length() && demo.t(n) - demo.t(0) <= end + slack) ++n;
  c.compared_samples = n;
  c.covers_duration = n == demo.length();
  const Eigen::VectorXd times = demo.t.head(n).array() - demo.t(0);
  const Eigen::MatrixXd on_demo_times = sample_at(r.t, r.position, times);
  const Eigen::MatrixXd demo_part = demo.position.leftCols(n);

  c.m1 = (on_demo_times - demo_part).colwise().norm().mean();
  const DtwDistance aligned = dtw_distance(on_demo_times, demo_part);
  c.m2 = aligned.cost / static_cast<double>(aligned.path_length);
  Eigen::Index within = 0;  // the rollout's own samples in [0, duration]
  while (within < T && r.t(within) <= duration + slack) ++within;
  c.m3 = within >= 4 && T >= 2 ? metric_m3(r.position.leftCols(within), r.t(1) - r.t(0))
                               : std::numeric_limits<double>::quiet_NaN();
  c.sea = swept_error_area(on_demo_times, demo_part);

  // DTWD: the motion until it rests, at the demonstration's sample interval.
  const Eigen::Index moving = std::max<Eigen::Index>(1, motion_end(r.velocity, rest_speed));
  const double interval = median_interval(demo.t);
  const double until = r.t(std::min(moving, T - 1));
  const Eigen::Index samples =
      interval > 0.0 ? static_cast<Eigen::Index>(std::floor(until / interval + 1e-9)) + 1 : 1;
  const Eigen::VectorXd resampled_times =
      Eigen::VectorXd::LinSpaced(samples, 0.0, interval * static_cast<double>(samples - 1));
  c.dtwd = dtw_distance(sample_at(r.t, r.position, resampled_times), demo.position).cost;
  return c;
}

}  // namespace mimic
