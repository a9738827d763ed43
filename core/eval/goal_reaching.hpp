// Whether a rollout ended at the goal, at rest (issue 10, issue 11): the distance from its last
// sample to the goal (the training demonstrations' mean end point, where the model is to come
// to rest), its last speed, and both within tolerance.
//
// The tolerances scale with the data by default (GoalTolerances::relative_to): a fraction of
// the demonstrations' extent, the diagonal of their bounding box, for the distance, and of
// their mean peak speed for the speed, so that one default serves millimetres and metres,
// 0.6 s and 3 s motions.
#pragma once

#include <Eigen/Core>

#include "core/signal/demonstration.hpp"

namespace mimic {

struct GoalTolerances {
  double distance = 0.0;  ///< in the data's units
  double speed = 0.0;     ///< in the data's units per second

  /// distance_fraction of the demonstrations' extent, speed_fraction of their mean peak speed.
  static GoalTolerances relative_to(const DemoSet& demos, double distance_fraction,
                                    double speed_fraction);
};

/// The diagonal of the demonstrations' bounding box (0 for none).
double demonstrations_extent(const DemoSet& demos);
/// The mean over the demonstrations of each one's largest speed ||ẋ_k|| (0 for none).
double mean_peak_speed(const DemoSet& demos);

struct GoalReaching {
  double final_distance = 0.0;  ///< ||x'_T - g||
  double final_speed = 0.0;     ///< ||ẋ'_T||
  bool reached = false;         ///< both within their tolerances
};

/// position, velocity: D x T (T >= 1); goal: D. Throws mimic::Error (argument) otherwise.
GoalReaching goal_reaching(const Eigen::MatrixXd& position, const Eigen::MatrixXd& velocity,
                           const Eigen::VectorXd& goal, const GoalTolerances& tolerances);

}  // namespace mimic
