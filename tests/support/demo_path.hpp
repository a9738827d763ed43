// How far a point is from the demonstrated path, and how wide that path is: the measure of
// "back on the path" for the uncovered-start tests (Figs. 1-2).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/signal/demonstration.hpp"

namespace mimic::test {

/// Distance from x to the nearest sample of the demonstrations other than `skip`.
inline double distance_to_demonstrations(const DemoSet& demos, const Eigen::VectorXd& x,
                                         std::size_t skip = static_cast<std::size_t>(-1)) {
  double nearest = INFINITY;
  for (std::size_t m = 0; m < demos.size(); ++m)
    if (m != skip)
      nearest =
          std::min(nearest, (demos.demos[m].position.colwise() - x).colwise().norm().minCoeff());
  return nearest;
}

/// The largest side of the demonstrations' bounding box: the scale of "near the end".
inline double extent(const DemoSet& demos) {
  const Eigen::MatrixXd all = demos.all_positions();
  return (all.rowwise().maxCoeff() - all.rowwise().minCoeff()).maxCoeff();
}

/// The width of the demonstrated path: the largest distance from a sample of one demonstration
/// to the nearest sample of another. A point closer than this to some demonstrated sample is
/// as much "on the path" as the demonstrations are on each other's.
inline double path_width(const DemoSet& demos) {
  double width = 0;
  for (std::size_t m = 0; m < demos.size(); ++m)
    for (Eigen::Index t = 0; t < demos.demos[m].length(); ++t)
      width = std::max(width, distance_to_demonstrations(demos, demos.demos[m].position.col(t), m));
  return width;
}

}  // namespace mimic::test
