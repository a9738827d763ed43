#include "core/math/product_of_gaussians.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::math {

GaussianProduct::GaussianProduct(int dim)
    : llt_(dim),
      precision_(Eigen::MatrixXd::Zero(dim, dim)),
      information_(Eigen::VectorXd::Zero(dim)),
      scratch_matrix_(dim, dim),
      scratch_vector_(dim) {
  if (dim < 1) throw Error("GaussianProduct: dim = " + std::to_string(dim) + " (need >= 1)");
}

void GaussianProduct::clear() noexcept {
  precision_.setZero();
  information_.setZero();
  num_factors_ = 0;
}

// Sec. VI: accumulate Σ_n⁻¹ and Σ_n⁻¹ μ_n.
bool GaussianProduct::add(const Eigen::Ref<const Eigen::VectorXd>& mean,
                          const Eigen::Ref<const Eigen::MatrixXd>& covariance) noexcept {
  if (!covariance.allFinite() || !mean.allFinite()) return false;
  llt_.compute(covariance);
  if (llt_.info() != Eigen::Success) return false;
  scratch_matrix_.setIdentity();
  llt_.solveInPlace(scratch_matrix_);  // Σ_n⁻¹
  precision_ += scratch_matrix_;
  scratch_vector_ = mean;
  llt_.solveInPlace(scratch_vector_);  // Σ_n⁻¹ μ_n
  information_ += scratch_vector_;
  ++num_factors_;
  return true;
}

// Σ = (Σ_n Σ_n⁻¹)⁻¹, μ = Σ Σ_n Σ_n⁻¹ μ_n.
bool GaussianProduct::finish(Eigen::Ref<Eigen::VectorXd> mean,
                             Eigen::Ref<Eigen::MatrixXd> covariance) noexcept {
  if (num_factors_ == 0) return false;
  llt_.compute(precision_);
  if (llt_.info() != Eigen::Success) return false;
  scratch_matrix_.setIdentity();
  llt_.solveInPlace(scratch_matrix_);
  scratch_vector_ = information_;
  llt_.solveInPlace(scratch_vector_);
  // Symmetrise: the two triangular solves leave rounding asymmetry.
  covariance = 0.5 * (scratch_matrix_ + scratch_matrix_.transpose());
  mean = scratch_vector_;
  return true;
}

Gaussian product_of_gaussians(const std::vector<Gaussian>& factors) {
  if (factors.empty()) throw Error("product_of_gaussians: no factors");
  const auto d = static_cast<int>(factors.front().mean.size());
  if (d == 0) throw Error("product_of_gaussians: factor 0 is 0-dimensional");
  GaussianProduct product(d);
  for (size_t n = 0; n < factors.size(); ++n) {
    const auto& f = factors[n];
    if (f.mean.size() != d || f.covariance.rows() != d || f.covariance.cols() != d) {
      throw Error("product_of_gaussians: factor " + std::to_string(n) + " is not " +
                  std::to_string(d) + "-dimensional");
    }
    if (!product.add(f.mean, f.covariance)) {
      throw Error("product_of_gaussians: factor " + std::to_string(n) +
                      ": covariance is not positive definite",
                  ErrorKind::numeric);
    }
  }
  Gaussian out{Eigen::VectorXd(d), Eigen::MatrixXd(d, d)};
  if (!product.finish(out.mean, out.covariance)) {
    throw Error("product_of_gaussians: summed precision is not positive definite",
                ErrorKind::numeric);
  }
  return out;
}

}  // namespace mimic::math
