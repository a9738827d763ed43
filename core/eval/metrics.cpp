// Metrics M1, M2, M3 of Sec. III-C (see metrics.hpp).
#include "core/eval/metrics.hpp"

#include <cmath>
#include <sstream>

#include "core/common/error.hpp"
#include "core/math/dtw.hpp"
#include "core/signal/resample.hpp"

namespace mimic {
namespace {

void check_inputs(const char* metric, const Eigen::MatrixXd& reproduction,
                  const std::vector<Eigen::MatrixXd>& demos) {
  std::ostringstream s;
  s << metric << ": ";
  if (reproduction.cols() < 1 || reproduction.rows() < 1) {
    s << "the reproduction is " << reproduction.rows() << " x " << reproduction.cols()
      << " (expected D x T with D, T >= 1)";
    throw Error(s.str());
  }
  if (demos.empty()) {
    s << "no demonstrations to compare with (expected M >= 1)";
    throw Error(s.str());
  }
  for (std::size_t m = 0; m < demos.size(); ++m) {
    if (demos[m].rows() != reproduction.rows() || demos[m].cols() < 1) {
      s << "demo " << m + 1 << " is " << demos[m].rows() << " x " << demos[m].cols()
        << " but the reproduction has D = " << reproduction.rows()
        << " (expected D x T_m with T_m >= 1)";
      throw Error(s.str());
    }
  }
}

}  // namespace

double metric_m1(const Eigen::MatrixXd& reproduction, const std::vector<Eigen::MatrixXd>& demos) {
  check_inputs("M1", reproduction, demos);
  const Eigen::Index T = reproduction.cols();
  double sum = 0.0;
  for (const Eigen::MatrixXd& demo : demos) {
    // Demos of another length are compared at the same normalised time.
    const Eigen::MatrixXd aligned = demo.cols() == T ? demo : resample_linear(demo, T);
    sum += (reproduction - aligned).colwise().norm().sum();
  }
  return sum / (static_cast<double>(demos.size()) * static_cast<double>(T));
}

double metric_m2(const Eigen::MatrixXd& reproduction, const std::vector<Eigen::MatrixXd>& demos) {
  check_inputs("M2", reproduction, demos);
  double sum = 0.0;
  for (const Eigen::MatrixXd& demo : demos) {
    const DtwDistance aligned = dtw_distance(reproduction, demo);  // O(T) memory
    sum += aligned.cost / static_cast<double>(aligned.path_length);
  }
  return sum / static_cast<double>(demos.size());
}

double metric_m3(const Eigen::MatrixXd& reproduction, double dt) {
  const Eigen::Index T = reproduction.cols();
  if (T < 4 || reproduction.rows() < 1) {
    std::ostringstream s;
    s << "M3: the trajectory is " << reproduction.rows() << " x " << T
      << " (expected D >= 1 and T >= 4 samples for a third difference)";
    throw Error(s.str());
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    std::ostringstream s;
    s << "M3: dt = " << dt << " (expected a finite dt > 0)";
    throw Error(s.str());
  }
  const double scale = 1.0 / (dt * dt * dt);
  double sum = 0.0;
  for (Eigen::Index t = 0; t + 3 < T; ++t) {
    sum += ((reproduction.col(t + 3) - 3.0 * reproduction.col(t + 2) +
             3.0 * reproduction.col(t + 1) - reproduction.col(t)) *
            scale)
               .norm();
  }
  return sum / static_cast<double>(T - 3);
}

double mean_demo_jerk(const std::vector<Eigen::MatrixXd>& demos, double dt) {
  if (demos.empty()) throw Error("mean_demo_jerk: no demonstrations (expected M >= 1)");
  double sum = 0.0;
  for (const Eigen::MatrixXd& demo : demos) sum += metric_m3(demo, dt);
  return sum / static_cast<double>(demos.size());
}

}  // namespace mimic
