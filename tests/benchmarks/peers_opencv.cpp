#include "peers_opencv.hpp"

#include <chrono>
#include <cmath>

#ifdef MIMIC_HAVE_OPENCV_ML
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>
#endif

namespace mimic::bench {

#ifdef MIMIC_HAVE_OPENCV_ML

OpenCvEm opencv_em() { return {true, CV_VERSION, ""}; }

double opencv_em_seconds(const Eigen::MatrixXd& data, int K, int iterations) {
  cv::setNumThreads(1);  // as mimic's fit
  cv::Mat samples(static_cast<int>(data.cols()), static_cast<int>(data.rows()), CV_64F);
  for (int n = 0; n < samples.rows; ++n)
    for (int r = 0; r < samples.cols; ++r) samples.at<double>(n, r) = data(r, n);
  const auto t0 = std::chrono::steady_clock::now();
  cv::Ptr<cv::ml::EM> em = cv::ml::EM::create();
  em->setClustersNumber(K);
  em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
  em->setTermCriteria(cv::TermCriteria(cv::TermCriteria::COUNT, iterations, 0.0));
  em->trainEM(samples);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

#else

OpenCvEm opencv_em() {
  return {false, "", "libopencv-ml-dev was not found when the build was configured"};
}

double opencv_em_seconds(const Eigen::MatrixXd&, int, int) { return NAN; }

#endif

}  // namespace mimic::bench
