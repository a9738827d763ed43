// Velocity RMSE and direction error ė (see velocity_error.hpp).
#include "core/eval/velocity_error.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/common/error.hpp"

namespace mimic {

VelocityError velocity_error(const Eigen::MatrixXd& field, const Eigen::MatrixXd& demonstrated) {
  if (field.rows() != demonstrated.rows() || field.cols() != demonstrated.cols() ||
      field.rows() < 1 || field.cols() < 1 || !field.allFinite() || !demonstrated.allFinite()) {
    std::ostringstream s;
    s << "velocity error: the field is " << field.rows() << " x " << field.cols()
      << " and the demonstrated velocities " << demonstrated.rows() << " x " << demonstrated.cols()
      << " (expected both D x T, T >= 1, finite)";
    throw Error(s.str());
  }
  const double D = static_cast<double>(field.rows());
  double rmse = 0.0, direction = 0.0;
  Eigen::Index directed = 0;
  for (Eigen::Index k = 0; k < field.cols(); ++k) {
    rmse += std::sqrt((field.col(k) - demonstrated.col(k)).squaredNorm() / D);
    const double norms = field.col(k).norm() * demonstrated.col(k).norm();
    if (norms > 0.0) {
      direction += std::abs(1.0 - field.col(k).dot(demonstrated.col(k)) / norms);
      ++directed;
    }
  }
  VelocityError e;
  e.rmse = rmse / static_cast<double>(field.cols());
  e.direction_samples = directed;
  e.direction_error = directed > 0 ? direction / static_cast<double>(directed)
                                   : std::numeric_limits<double>::quiet_NaN();
  return e;
}

}  // namespace mimic
