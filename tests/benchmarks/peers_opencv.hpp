// OpenCV's cv::ml::EM as a peer of mimic's GMM EM (peers_benchmark.cpp), where the build found
// libopencv-ml-dev; kept in its own file so that OpenCV's headers stay out of the rest.
#pragma once

#include <Eigen/Core>
#include <string>

namespace mimic::bench {

struct OpenCvEm {
  bool available = false;
  std::string version;  ///< CV_VERSION
  std::string why_not;  ///< when not available
};

/// Whether OpenCV's EM is in this build, and its version.
OpenCvEm opencv_em();

/// Seconds of one cv::ml::EM::trainEM of K full-covariance components on data (d x N), for
/// exactly `iterations` EM iterations (k-means initialisation included), on one thread.
double opencv_em_seconds(const Eigen::MatrixXd& data, int K, int iterations);

}  // namespace mimic::bench
