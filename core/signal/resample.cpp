// Linear resampling on normalised time (see resample.hpp).
#include "core/signal/resample.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace mimic {

Eigen::MatrixXd resample_linear(const Eigen::MatrixXd& x, Eigen::Index new_length) {
  const Eigen::Index T = x.cols();
  if (T < 1) throw Error("resample_linear: the trajectory has no samples");
  if (new_length < 1) {
    throw Error("resample_linear: new length is " + std::to_string(new_length) +
                " (expected >= 1)");
  }
  Eigen::MatrixXd out(x.rows(), new_length);
  if (T == 1) {
    out.colwise() = x.col(0);
    return out;
  }
  if (new_length == 1) {
    out.col(0) = x.col(0);
    return out;
  }
  const double scale = static_cast<double>(T - 1) / static_cast<double>(new_length - 1);
  for (Eigen::Index j = 0; j < new_length; ++j) {
    // Position of target sample j on the source grid, in source sample units.
    const double s = static_cast<double>(j) * scale;
    const Eigen::Index k = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(s)), T - 2);
    const double w = s - static_cast<double>(k);
    out.col(j) = (1.0 - w) * x.col(k) + w * x.col(k + 1);
  }
  out.col(new_length - 1) = x.col(T - 1);  // exact, whatever the rounding of s
  return out;
}

}  // namespace mimic
