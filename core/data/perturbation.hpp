// Random perturbation forces for the robustness study (Sec. III-C, Fig. 6): "a set of
// keypoints along the motion (with random time of occurrence and amplitude), interpolating
// between these keypoints through a third-order spline fit", added to the acceleration of
// Eq. (3). Similar to Perlin noise.
//
// Choices where the paper is silent (all seeded, so a seed gives one force):
// - Time runs over the steps 0..steps-1 of the reproduction (step s is at time s * dt).
// - The keypoint instants are `keypoints` distinct integer steps drawn uniformly inside the
//   motion, i.e. in 1..steps-2, then sorted; the same instants serve every dimension.
// - The amplitudes are drawn per keypoint and per dimension, uniform with standard deviation
//   sigma: U(-sigma*sqrt(3), sigma*sqrt(3)). sigma = 0 gives the zero force.
// - The force is anchored at zero at the first and the last step (so a reproduction starts
//   and ends unperturbed), and a natural cubic spline runs through the anchors and the
//   keypoints (core/signal/cubic_spline.hpp), one spline per dimension.
// - Draw order: the keypoint steps, then the amplitudes keypoint by keypoint, dimension by
//   dimension, from std::mt19937_64(seed) with the portable mappings of random.hpp.
// The splines are fitted in the constructor and evaluated step by step: memory does not grow
// with the steps (a 10⁷-step run), and at() is real-time safe.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "core/signal/cubic_spline.hpp"

namespace mimic {

class PerturbationForce {
 public:
  /// dim >= 1; steps >= keypoints + 2 (the keypoints are distinct inner steps); dt > 0;
  /// sigma >= 0 (std of the amplitudes, in the units of an acceleration); keypoints >= 1.
  /// Throws mimic::Error (argument) otherwise.
  PerturbationForce(int dim, std::int64_t steps, double dt, double sigma, std::uint64_t seed,
                    int keypoints = 4);

  /// The force at `step` into `out` (dim doubles); zeros for a step outside 0..steps-1 and
  /// exactly zero at both ends. Real-time safe: no allocation, no lock.
  void at(std::int64_t step, double* out) const noexcept;

  /// dim x steps, column s = at(s): every step at once (O(dim · steps) memory; for tests and
  /// figures, not for the loop).
  Eigen::MatrixXd samples() const;

  /// The sorted keypoint steps (1..steps-2) and their amplitudes (dim x keypoints).
  const std::vector<std::int64_t>& keypoint_steps() const noexcept { return keypoint_steps_; }
  const Eigen::MatrixXd& keypoint_amplitudes() const noexcept { return amplitudes_; }

  int dim() const noexcept { return static_cast<int>(splines_.size()); }
  std::int64_t steps() const noexcept { return steps_; }
  double dt() const noexcept { return dt_; }

 private:
  double dt_;
  std::int64_t steps_;
  std::vector<std::int64_t> keypoint_steps_;
  Eigen::MatrixXd amplitudes_;
  std::vector<NaturalCubicSpline> splines_;  ///< one per dimension, over the step index
};

}  // namespace mimic
