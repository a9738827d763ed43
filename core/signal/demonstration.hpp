// Demonstrations: what a person showed, as positions and velocities over time (Sec. II).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

namespace mimic {

/// One demonstration of T samples in D dimensions.
struct Demonstration {
  Eigen::VectorXd t;         ///< T times (s), strictly increasing
  Eigen::MatrixXd position;  ///< D x T, column k is sample k
  Eigen::MatrixXd velocity;  ///< D x T
  std::string label;         ///< where it came from, for messages: "GShape.mat demo 3"

  int dim() const { return static_cast<int>(position.rows()); }
  Eigen::Index length() const { return position.cols(); }
};

/// A set of demonstrations of one skill, all of the same dimension.
struct DemoSet {
  std::vector<Demonstration> demos;
  std::string source;  ///< file or generator, for messages

  int dim() const { return demos.empty() ? 0 : demos.front().dim(); }
  std::size_t size() const { return demos.size(); }
  bool empty() const { return demos.empty(); }
  /// N, the number of samples of all demonstrations together.
  Eigen::Index total_length() const {
    Eigen::Index n = 0;
    for (const auto& d : demos) n += d.length();
    return n;
  }
  /// The demonstrations' mean end point (D): where the motion is to come to rest.
  Eigen::VectorXd mean_end() const {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(dim());
    for (const auto& d : demos) g += d.position.rightCols(1);
    return empty() ? g : Eigen::VectorXd(g / static_cast<double>(size()));
  }
  /// The demonstrations' mean duration t_T - t_1 (s).
  double mean_duration() const {
    double T = 0.0;
    for (const auto& d : demos) T += d.t(d.t.size() - 1) - d.t(0);
    return empty() ? 0.0 : T / static_cast<double>(size());
  }
  /// The median of every sample interval t_k - t_{k-1} (s), what the host's reproduction.dt =
  /// "data" runs at; 0 when no demonstration has two samples.
  double median_sample_interval() const {
    std::vector<double> dts;
    for (const auto& d : demos)
      for (Eigen::Index k = 1; k < d.length(); ++k) dts.push_back(d.t(k) - d.t(k - 1));
    if (dts.empty()) return 0.0;
    const auto middle = dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2);
    std::nth_element(dts.begin(), middle, dts.end());
    return *middle;
  }
  /// Every demonstrated position side by side, D x N, demonstration after demonstration.
  Eigen::MatrixXd all_positions() const { return stacked(&Demonstration::position); }
  /// Every demonstrated velocity side by side, D x N.
  Eigen::MatrixXd all_velocities() const { return stacked(&Demonstration::velocity); }

 private:
  Eigen::MatrixXd stacked(Eigen::MatrixXd Demonstration::*member) const {
    Eigen::MatrixXd out(dim(), total_length());
    Eigen::Index c = 0;
    for (const auto& d : demos) {
      out.middleCols(c, d.length()) = d.*member;
      c += d.length();
    }
    return out;
  }
};

}  // namespace mimic
