#include "lwr_regression.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace mimic::lwr {

namespace {
// w < 1e-12 beyond d² - d²_min = -2 ln 1e-12: those samples are skipped before exp.
constexpr double kFar = 55.262;
// Added to the normal matrix's diagonal, relative to the total weight, so it is never singular.
constexpr double kJitter = 1e-12;
}  // namespace

LocalRegression::LocalRegression(const LwrModel& m, double ridge)
    : D_(m.dim),
      N_(m.num_samples()),
      ridge_(ridge),
      positions_(&m.positions),
      velocities_(&m.velocities),
      weight_(N_),
      query_(D_),
      d2_(N_),
      v_(D_ + 1),
      a_(D_ + 1),
      ridge_term_(D_),
      residual_(D_),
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
  scaled_rows_ = scaled_.transpose();
  log_peak_ = -0.5 * D_ * std::log(2.0 * std::numbers::pi) - h.array().log().sum();
}

LocalRegression::Result LocalRegression::predict(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                 Eigen::Ref<Eigen::VectorXd> v_hat,
                                                 Eigen::Ref<Eigen::VectorXd> x_hat,
                                                 Eigen::Index exclude_first,
                                                 Eigen::Index exclude_last) noexcept {
  query_ = x.cwiseProduct(inv_h_);
  if (!query_.allFinite()) return {-INFINITY, false};
  // Squared scaled distances, one dimension at a time over contiguous rows (vectorised); the
  // excluded samples at +inf, so their weight is 0.
  d2_ = (scaled_rows_.col(0).array() - query_(0)).square().matrix();
  for (int d = 1; d < D_; ++d) d2_.array() += (scaled_rows_.col(d).array() - query_(d)).square();
  if (exclude_last > exclude_first)
    d2_.segment(exclude_first, exclude_last - exclude_first)
        .setConstant(std::numeric_limits<double>::infinity());
  const double d2_min = d2_.minCoeff();
  if (!std::isfinite(d2_min)) return {-INFINITY, false};
  A_.setZero();
  b_.setZero();
  x_hat.setZero();
  double total = 0.0;
  const double* vel = velocities_->data();
  const double* pos = positions_->data();
  for (Eigen::Index n = 0; n < N_; ++n) {
    const double rel = d2_(n) - d2_min;
    weight_(n) = 0.0;
    if (rel > kFar) continue;               // also the excluded samples (+inf)
    const double w = std::exp(-0.5 * rel);  // relative to the closest sample
    weight_(n) = w;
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
  for (int i = 1; i <= D_; ++i) A_(i, i) += (ridge_ + kJitter) * total;  // ridge on slopes
  A_(0, 0) += kJitter * total;
  llt_.compute(A_);  // reads the lower triangle
  if (llt_.info() != Eigen::Success) return {log_peak_ - 0.5 * d2_min, false};
  beta_ = b_;
  llt_.solveInPlace(beta_);
  v_hat = beta_.row(0).transpose();  // the intercept: ẋ̂ at the query
  return {log_peak_ - 0.5 * d2_min, true};
}

void LocalRegression::velocity_width_gradient(Eigen::Ref<Eigen::MatrixXd> dv_dlogh) noexcept {
  a_.setZero();
  a_(0) = 1.0;
  llt_.solveInPlace(a_);  // a = M⁻¹ e₀ (M symmetric: row 0 of M⁻¹)
  // θᵀ Λ' a: the ridge and the jitter grow with the total weight.
  ridge_term_ = kJitter * a_(0) * beta_.row(0).transpose();
  for (int i = 1; i <= D_; ++i)
    ridge_term_ += (ridge_ + kJitter) * a_(i) * beta_.row(i).transpose();
  dv_dlogh.setZero();
  const double* vel = velocities_->data();
  for (Eigen::Index n = 0; n < N_; ++n) {
    const double w = weight_(n);  // predict's kernel weight
    if (w == 0.0) continue;
    v_(0) = 1.0;
    v_.tail(D_) = scaled_.col(n) - query_;
    const double c = a_.dot(v_);
    // (aᵀ v_n) e_n - θᵀ Λ' a, with e_n = ẋ_n - θᵀ v_n (plain loops: D is small and dynamic)
    for (int j = 0; j < D_; ++j) {
      double e = vel[n * D_ + j];
      for (int i = 0; i <= D_; ++i) e -= beta_(i, j) * v_(i);
      residual_(j) = c * e - ridge_term_(j);
    }
    for (int d = 0; d < D_; ++d) {
      const double s = w * v_(1 + d) * v_(1 + d);
      double* column = &dv_dlogh(0, d);
      for (int j = 0; j < D_; ++j) column[j] += s * residual_(j);
    }
  }
}

}  // namespace mimic::lwr
