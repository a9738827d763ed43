// Spline-interpolated random perturbation forces, Sec. III-C (see perturbation.hpp).
#include "core/data/perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "core/common/error.hpp"
#include "core/data/random.hpp"

namespace mimic {
namespace {

void check_options(int dim, std::int64_t steps, double dt, double sigma, int keypoints) {
  std::ostringstream s;
  s << "perturbation: ";
  if (dim < 1) {
    s << "dim = " << dim << " (expected >= 1)";
  } else if (keypoints < 1) {
    s << "keypoints = " << keypoints << " (expected >= 1)";
  } else if (steps < static_cast<std::int64_t>(keypoints) + 2) {
    s << "steps = " << steps << " is too short for " << keypoints
      << " keypoints (expected steps >= keypoints + 2: distinct inner steps plus both ends)";
  } else if (!(dt > 0.0) || !std::isfinite(dt)) {
    s << "dt = " << dt << " (expected a finite dt > 0)";
  } else if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
    s << "sigma = " << sigma << " (expected a finite sigma >= 0)";
  } else {
    return;
  }
  throw Error(s.str());
}

// `count` distinct integers drawn uniformly from [lo, hi], returned sorted.
std::vector<std::int64_t> distinct_steps(std::mt19937_64& rng, std::int64_t lo, std::int64_t hi,
                                         int count) {
  std::vector<std::int64_t> chosen;
  chosen.reserve(static_cast<std::size_t>(count));
  const auto n = static_cast<std::uint64_t>(hi - lo + 1);
  while (static_cast<int>(chosen.size()) < count) {
    const std::int64_t s = lo + static_cast<std::int64_t>(uniform_index(rng, n));
    if (std::find(chosen.begin(), chosen.end(), s) == chosen.end()) chosen.push_back(s);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

}  // namespace

PerturbationForce::PerturbationForce(int dim, std::int64_t steps, double dt, double sigma,
                                     std::uint64_t seed, int keypoints)
    : dt_(dt), steps_(steps) {
  check_options(dim, steps, dt, sigma, keypoints);
  std::mt19937_64 rng(seed);
  keypoint_steps_ = distinct_steps(rng, 1, steps - 2, keypoints);

  // Uniform with standard deviation sigma: half-width sigma * sqrt(3).
  const double half_width = sigma * std::sqrt(3.0);
  amplitudes_.resize(dim, keypoints);
  for (int j = 0; j < keypoints; ++j) {
    for (int d = 0; d < dim; ++d) amplitudes_(d, j) = uniform(rng, -half_width, half_width);
  }

  // Knots: the zero anchors at both ends and the keypoints between them.
  std::vector<double> knots;
  knots.reserve(static_cast<std::size_t>(keypoints) + 2);
  knots.push_back(0.0);
  for (std::int64_t s : keypoint_steps_) knots.push_back(static_cast<double>(s));
  knots.push_back(static_cast<double>(steps - 1));

  splines_.reserve(static_cast<std::size_t>(dim));
  for (int d = 0; d < dim; ++d) {
    std::vector<double> values;
    values.reserve(knots.size());
    values.push_back(0.0);
    for (int j = 0; j < keypoints; ++j) values.push_back(amplitudes_(d, j));
    values.push_back(0.0);
    splines_.emplace_back(knots, std::move(values));
  }
}

void PerturbationForce::at(std::int64_t step, double* out) const noexcept {
  // The anchors exactly, whatever the rounding of the spline formula.
  const bool zero = step <= 0 || step >= steps_ - 1;
  for (std::size_t d = 0; d < splines_.size(); ++d)
    out[d] = zero ? 0.0 : splines_[d](static_cast<double>(step));
}

Eigen::MatrixXd PerturbationForce::samples() const {
  Eigen::MatrixXd s(dim(), steps_);
  for (std::int64_t k = 0; k < steps_; ++k) at(k, s.col(k).data());
  return s;
}

}  // namespace mimic
