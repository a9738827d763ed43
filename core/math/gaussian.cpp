#include "core/math/gaussian.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/common/error.hpp"

namespace mimic::math {

GaussianDensity::GaussianDensity(const Eigen::VectorXd& mean, const Eigen::MatrixXd& covariance) {
  const Eigen::Index d = mean.size();
  if (covariance.rows() != d || covariance.cols() != d) {
    throw Error("GaussianDensity: covariance is " + shape(covariance.rows(), covariance.cols()) +
                    " but the mean has " + std::to_string(d) + " entries",
                ErrorKind::argument);
  }
  if (!mean.allFinite()) {
    throw Error("GaussianDensity: mean has a non-finite entry", ErrorKind::numeric);
  }
  if (!covariance.allFinite()) {
    throw Error("GaussianDensity: covariance has a non-finite entry", ErrorKind::numeric);
  }
  const double scale = std::max(1.0, covariance.cwiseAbs().maxCoeff());
  const double asymmetry = d > 0 ? (covariance - covariance.transpose()).cwiseAbs().maxCoeff() : 0;
  if (asymmetry > 1e-8 * scale) {
    throw Error("GaussianDensity: covariance is not symmetric (max |S - S^T| = " +
                    std::to_string(asymmetry) + ")",
                ErrorKind::argument);
  }
  mean_ = mean;
  llt_.compute(covariance);
  bool ok = llt_.info() == Eigen::Success;
  double log_det = 0.0;
  if (ok) {
    const Eigen::MatrixXd& packed = llt_.matrixLLT();
    for (Eigen::Index k = 0; k < d; ++k) {
      const double l = packed(k, k);
      if (!(l > 0.0) || !std::isfinite(l)) {
        ok = false;
        break;
      }
      log_det += 2.0 * std::log(l);
    }
  }
  if (!ok || !std::isfinite(log_det)) {
    // Error path only: name the smallest eigenvalue so the user sees how far from PD it is.
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance, Eigen::EigenvaluesOnly);
    throw Error("GaussianDensity: covariance (" + shape(d, d) +
                    ") is not positive definite (smallest eigenvalue " +
                    std::to_string(eig.eigenvalues().minCoeff()) + ")",
                ErrorKind::numeric);
  }
  log_determinant_ = log_det;
  whitening_ = llt_.matrixL().solve(Eigen::MatrixXd::Identity(d, d));  // L⁻¹
  log_normalizer_ = -0.5 * (static_cast<double>(d) * std::log(2.0 * std::numbers::pi) + log_det);
}

double GaussianDensity::mahalanobis_squared(const Eigen::Ref<const Eigen::VectorXd>& x,
                                            Eigen::Ref<Eigen::VectorXd> workspace) const noexcept {
  workspace = x - mean_;
  llt_.matrixL().solveInPlace(workspace);  // workspace = L⁻¹ (x - μ)
  return workspace.squaredNorm();
}

double GaussianDensity::log_density(const Eigen::Ref<const Eigen::VectorXd>& x,
                                    Eigen::Ref<Eigen::VectorXd> workspace) const noexcept {
  return log_normalizer_ - 0.5 * mahalanobis_squared(x, workspace);
}

double GaussianDensity::log_density(const Eigen::VectorXd& x) const {
  if (x.size() != mean_.size()) {
    throw Error("GaussianDensity::log_density: x has " + std::to_string(x.size()) +
                    " entries, expected " + std::to_string(mean_.size()),
                ErrorKind::argument);
  }
  Eigen::VectorXd workspace(mean_.size());
  return log_density(x, workspace);
}

void GaussianDensity::log_density_columns(const Eigen::MatrixXd& data,
                                          Eigen::Ref<Eigen::VectorXd> out) const {
  if (data.rows() != mean_.size() || out.size() != data.cols()) {
    throw Error("GaussianDensity::log_density_columns: data is " + shape(data.rows(), data.cols()) +
                    ", output has " + std::to_string(out.size()) +
                    " entries, density has dimension " + std::to_string(mean_.size()),
                ErrorKind::argument);
  }
  // L⁻¹ (x_n - μ) as a product with the precomputed L⁻¹: a matrix product runs about 1.8x
  // faster than the triangular solve over many columns, to the same accuracy (issue 13: the
  // E-step's densities). Blocks of columns bound the temporaries for long recordings.
  constexpr Eigen::Index kBlock = 4096;
  Eigen::MatrixXd diff, whitened;
  for (Eigen::Index n = 0; n < data.cols(); n += kBlock) {
    const Eigen::Index m = std::min(kBlock, data.cols() - n);
    diff = data.middleCols(n, m).colwise() - mean_;
    whitened.noalias() = whitening_ * diff;
    out.segment(n, m) =
        (log_normalizer_ - 0.5 * whitened.colwise().squaredNorm().array()).transpose();
  }
}

double log_sum_exp(const Eigen::Ref<const Eigen::VectorXd>& v) noexcept {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double max = -kInf;
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    if (std::isnan(v[k])) return std::numeric_limits<double>::quiet_NaN();
    max = std::max(max, v[k]);
  }
  if (!std::isfinite(max)) return max;  // empty / all -inf -> -inf; any +inf -> +inf
  double sum = 0.0;
  for (Eigen::Index k = 0; k < v.size(); ++k) sum += std::exp(v[k] - max);
  return max + std::log(sum);
}

Eigen::MatrixXd regularized(const Eigen::MatrixXd& cov, const Eigen::VectorXd& ridge) {
  if (cov.rows() != cov.cols() || ridge.size() != cov.rows()) {
    throw Error("regularized: covariance is " + shape(cov.rows(), cov.cols()) + " and the ridge " +
                    std::to_string(ridge.size()) + " long (need square, one ridge per row)",
                ErrorKind::argument);
  }
  Eigen::MatrixXd out = 0.5 * (cov + cov.transpose());
  out.diagonal() += ridge;
  return out;
}

Eigen::MatrixXd regularized(const Eigen::MatrixXd& cov, double ridge) {
  return regularized(cov, Eigen::VectorXd::Constant(cov.rows(), ridge));
}

double covariance_ridge(const Eigen::MatrixXd& data, double relative, double absolute_floor) {
  if (data.rows() == 0 || data.cols() == 0) {
    throw Error("covariance_ridge: data is empty (" + shape(data.rows(), data.cols()) + ")",
                ErrorKind::argument);
  }
  if (!(relative >= 0.0) || !(absolute_floor >= 0.0)) {
    throw Error("covariance_ridge: relative (" + std::to_string(relative) + ") and floor (" +
                    std::to_string(absolute_floor) + ") must be >= 0",
                ErrorKind::argument);
  }
  const Eigen::VectorXd mean = data.rowwise().mean();
  // trace(S) / d with S = (1/N) Σ (x - m)(x - m)ᵀ
  const double mean_variance =
      (data.colwise() - mean).squaredNorm() / static_cast<double>(data.cols() * data.rows());
  return relative * mean_variance + absolute_floor;
}

Eigen::VectorXd covariance_ridges(const Eigen::MatrixXd& data, double relative,
                                  double absolute_floor, RidgeScale scale) {
  const double mean_ridge = covariance_ridge(data, relative, absolute_floor);  // validates
  if (scale == RidgeScale::mean_variance) return Eigen::VectorXd::Constant(data.rows(), mean_ridge);
  const Eigen::VectorXd mean = data.rowwise().mean();
  const Eigen::VectorXd variance =
      (data.colwise() - mean).rowwise().squaredNorm() / static_cast<double>(data.cols());
  return (relative * variance).array() + absolute_floor;  // S_dd, the diagonal of S
}

Gaussian marginal(const Gaussian& g, const std::vector<int>& dims) {
  const auto d = g.mean.size();
  for (const int k : dims) {
    if (k < 0 || k >= d) {
      throw Error("marginal: index " + std::to_string(k) + " is out of range for a " +
                      std::to_string(d) + "-dimensional Gaussian",
                  ErrorKind::argument);
    }
  }
  return Gaussian{g.mean(dims), g.covariance(dims, dims)};
}

Gaussian sample_gaussian(const Eigen::MatrixXd& data, const Eigen::VectorXd& ridge) {
  if (data.cols() == 0) throw Error("sample_gaussian: no samples", ErrorKind::argument);
  Gaussian g;
  g.mean = data.rowwise().mean();
  const Eigen::MatrixXd centered = data.colwise() - g.mean;
  g.covariance =
      regularized(centered * centered.transpose() / static_cast<double>(data.cols()), ridge);
  return g;
}

}  // namespace mimic::math
