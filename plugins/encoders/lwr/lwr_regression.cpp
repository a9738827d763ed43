#include "lwr_regression.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace mimic::lwr {

LocalRegression::LocalRegression(const LwrModel& m, double ridge)
    : D_(m.dim),
      N_(m.num_samples()),
      ridge_(ridge),
      positions_(&m.positions),
      velocities_(&m.velocities),
      query_(D_),
      d2_(N_),
      v_(D_ + 1),
      A_(D_ + 1, D_ + 1),
      b_(D_ + 1, D_),
      beta_(D_ + 1, D_),
      llt_(D_ + 1) {
  set_bandwidth(m.bandwidth);
}

void LocalRegression::set_bandwidth(const Eigen::VectorXd& h) {
  h_ = h;
  inv_h_ = h.cwiseInverse();
  scaled_ = inv_h_.asDiagonal() * (*positions_);
  log_peak_ = -0.5 * D_ * std::log(2.0 * std::numbers::pi) - h.array().log().sum();
}

LocalRegression::Result LocalRegression::predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                 Eigen::Ref<Eigen::VectorXd> v_hat,
                                                 Eigen::Ref<Eigen::VectorXd> x_hat,
                                                 Eigen::Index exclude_first,
                                                 Eigen::Index exclude_last) noexcept {
  query_ = x.cwiseProduct(inv_h_);
  double d2_min = std::numeric_limits<double>::infinity();
  for (Eigen::Index n = 0; n < N_; ++n) {
    if (n >= exclude_first && n < exclude_last) continue;
    d2_(n) = (scaled_.col(n) - query_).squaredNorm();
    d2_min = std::min(d2_min, d2_(n));
  }
  if (!std::isfinite(d2_min)) return {-INFINITY, false};
  A_.setZero();
  b_.setZero();
  x_hat.setZero();
  double total = 0.0;
  // w < 1e-12 beyond d² - d²_min = -2 ln 1e-12: those samples are skipped before exp.
  constexpr double kFar = 55.262;
  const double* vel = velocities_->data();
  const double* pos = positions_->data();
  for (Eigen::Index n = 0; n < N_; ++n) {
    if (n >= exclude_first && n < exclude_last) continue;
    const double rel = d2_(n) - d2_min;
    if (rel > kFar) continue;
    const double w = std::exp(-0.5 * rel);  // relative to the closest sample
    v_(0) = 1.0;
    v_.tail(D_) = scaled_.col(n) - query_;  // z_n = (x_n - x) ./ h
    for (int j = 0; j <= D_; ++j) {
      const double wv = w * v_(j);
      for (int i = j; i <= D_; ++i) A_(i, j) += wv * v_(i);           // lower triangle
      for (int d = 0; d < D_; ++d) b_(j, d) += wv * vel[n * D_ + d];  // Σ w z_n ẋ_nᵀ
    }
    for (int d = 0; d < D_; ++d) x_hat(d) += w * pos[n * D_ + d];
    total += w;
  }
  x_hat /= total;
  for (int i = 1; i <= D_; ++i) A_(i, i) += ridge_ * total + 1e-12 * total;  // ridge on slopes
  A_(0, 0) += 1e-12 * total;
  llt_.compute(A_);  // reads the lower triangle
  if (llt_.info() != Eigen::Success) return {log_peak_ - 0.5 * d2_min, false};
  beta_ = b_;
  llt_.solveInPlace(beta_);
  v_hat = beta_.row(0).transpose();  // the intercept: ẋ̂ at the query
  return {log_peak_ - 0.5 * d2_min, true};
}

}  // namespace mimic::lwr
