#include "core/math/kmeans.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>

#include "core/common/error.hpp"
#include "test_support.hpp"

namespace mimic::math {
namespace {

Eigen::MatrixXd three_blobs(std::mt19937_64& rng, std::vector<int>* truth) {
  const std::vector<Eigen::Vector2d> centers = {{0, 0}, {5, 5}, {-5, 5}};
  Eigen::MatrixXd data(2, 150);
  for (int n = 0; n < 150; ++n) {
    const int k = n % 3;
    data.col(n) = centers[k] + 0.1 * testing::random_matrix(2, 1, rng);
    truth->push_back(k);
  }
  return data;
}

TEST(KMeans, RecoversWellSeparatedClusters) {
  std::mt19937_64 rng(1);
  std::vector<int> truth;
  const Eigen::MatrixXd data = three_blobs(rng, &truth);
  const KMeansResult r = kmeans(data, 3, 42);
  // Every true cluster maps to exactly one label, and the three labels differ.
  std::vector<int> label_of(3, -1);
  for (size_t n = 0; n < truth.size(); ++n) {
    if (label_of[truth[n]] < 0) label_of[truth[n]] = r.labels[n];
    EXPECT_EQ(r.labels[n], label_of[truth[n]]) << "sample " << n;
  }
  EXPECT_EQ(std::set<int>(label_of.begin(), label_of.end()).size(), 3u);
  EXPECT_GE(r.iterations, 1);
}

TEST(KMeans, CentersAreTheMeansOfTheirLabelsAndTheSeedDeterminesTheResult) {
  std::mt19937_64 rng(2);
  const Eigen::MatrixXd data = testing::random_matrix(3, 200, rng);
  const KMeansResult a = kmeans(data, 5, 9);
  const KMeansResult b = kmeans(data, 5, 9);
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.centers, b.centers);
  for (int k = 0; k < 5; ++k) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    int count = 0;
    for (int n = 0; n < 200; ++n) {
      if (a.labels[n] == k) {
        sum += data.col(n);
        ++count;
      }
    }
    ASSERT_GT(count, 0);
    EXPECT_TRUE(a.centers.col(k).isApprox(sum / count, 1e-12)) << "cluster " << k;
  }
}

TEST(KMeans, AnEmptyClusterIsReseededWithTheFarthestSample) {
  // Two identical initial centers: the tie sends every nearby sample to cluster 0, leaving
  // cluster 1 empty. Distances to the own center are 0.01, 0, 0.04, 0: sample 2 (x = 0.3) is
  // the farthest and must seed cluster 1.
  Eigen::MatrixXd data(1, 4);
  data << 0.0, 0.1, 0.3, 10.0;
  Eigen::MatrixXd centers(1, 3);
  centers << 0.1, 0.1, 10.0;
  const KMeansResult r = kmeans(data, centers);
  EXPECT_EQ(r.labels, (std::vector<int>{0, 0, 1, 2}));
  EXPECT_NEAR(r.centers(0, 0), 0.05, 1e-15);
  EXPECT_NEAR(r.centers(0, 1), 0.3, 1e-15);
  EXPECT_NEAR(r.centers(0, 2), 10.0, 1e-15);
}

TEST(KMeans, MoreClustersThanSamplesIsAnErrorNamingBothNumbers) {
  const Eigen::MatrixXd data = Eigen::MatrixXd::Random(2, 3);
  try {
    kmeans(data, 5, 1);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("K = 5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("3 samples"), std::string::npos) << msg;
  }
}

TEST(KMeans, NaNDataIsANumericError) {
  Eigen::MatrixXd data = Eigen::MatrixXd::Random(2, 10);
  data(1, 4) = std::numeric_limits<double>::quiet_NaN();
  try {
    kmeans(data, 2, 1);
    FAIL() << "expected mimic::Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::numeric);
    EXPECT_NE(std::string(e.what()).find("sample 4"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mimic::math
