// Final distance, final speed and whether the goal was reached (goal_reaching.hpp).
#include "core/eval/goal_reaching.hpp"

#include <sstream>

#include "core/common/error.hpp"

namespace mimic {

double demonstrations_extent(const DemoSet& demos) {
  if (demos.empty()) return 0.0;
  const Eigen::MatrixXd x = demos.all_positions();
  if (x.cols() == 0) return 0.0;
  return (x.rowwise().maxCoeff() - x.rowwise().minCoeff()).norm();
}

double mean_peak_speed(const DemoSet& demos) {
  if (demos.empty()) return 0.0;
  double sum = 0.0;
  for (const Demonstration& d : demos.demos)
    sum += d.length() > 0 ? d.velocity.colwise().norm().maxCoeff() : 0.0;
  return sum / static_cast<double>(demos.size());
}

GoalTolerances GoalTolerances::relative_to(const DemoSet& demos, double distance_fraction,
                                           double speed_fraction) {
  return {distance_fraction * demonstrations_extent(demos),
          speed_fraction * mean_peak_speed(demos)};
}

GoalReaching goal_reaching(const Eigen::MatrixXd& position, const Eigen::MatrixXd& velocity,
                           const Eigen::VectorXd& goal, const GoalTolerances& tolerances) {
  if (position.cols() < 1 || velocity.cols() != position.cols() ||
      velocity.rows() != position.rows() || goal.size() != position.rows()) {
    std::ostringstream s;
    s << "goal reaching: positions " << position.rows() << " x " << position.cols()
      << ", velocities " << velocity.rows() << " x " << velocity.cols() << ", goal of "
      << goal.size() << " (expected D x T, D x T and D, T >= 1)";
    throw Error(s.str());
  }
  GoalReaching g;
  g.final_distance = (position.rightCols(1) - goal).norm();
  g.final_speed = velocity.rightCols(1).norm();
  g.reached = g.final_distance <= tolerances.distance && g.final_speed <= tolerances.speed;
  return g;
}

}  // namespace mimic
