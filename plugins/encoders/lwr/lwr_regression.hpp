// Locally weighted linear regression at a query point (Atkeson, Moore & Schaal [25]), the
// LWR baseline of Sec. III-B: every training sample n weighted by a Gaussian kernel with a
// fixed diagonal metric centred on the query x,
//   w_n = exp(-½ Σ_d ((x_n,d - x_d) / h_d)²),
// the desired velocity by weighted linear least squares on z_n = (x_n - x) ./ h,
//   [β₀; B] = argmin Σ_n w_n ||ẋ_n - β₀ - Bᵀ z_n||² + λ (Σ_n w_n) ||B||²,   ẋ̂ = β₀,
// and the desired position from the same weights, x̂ = Σ_n w_n x_n / Σ_n w_n ("x̂ from the same
// weights"). L(x) for the adaptive stiffness is the log-density of the closest kernel,
// max_n log N(x; x_n, diag(h²)) (the closest-Gaussian reading of Eq. 4, as for hmm).
//
// The weights are computed relative to the closest sample, exp(-½ (d²_n - d²_min)), so they
// never all underflow: far from the data the regression degrades to the nearest samples.
// Cost O(N D²) per query, as the paper reports for LWR. The training data sit scaled by 1/h,
// contiguous and column-major, so a distance is one pass over D doubles. No allocation after
// construction.
#pragma once

#include <Eigen/Cholesky>

#include "lwr_model.hpp"

namespace mimic::lwr {

class LocalRegression {
 public:
  LocalRegression(const LwrModel& model, double ridge);

  /// Replaces the kernel widths (the Ceres fit moves them); rescales the stored data.
  void set_bandwidth(const Eigen::VectorXd& h);

  struct Result {
    double log_likelihood;  ///< max_n log N(x; x_n, diag(h²))
    bool ok;                ///< false if the local system could not be solved
  };
  /// ẋ̂ and x̂ at x, using every sample outside [exclude_first, exclude_last) (pass an empty
  /// range to use all). x, v_hat, x_hat: D. No allocation.
  Result predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> v_hat,
                 Eigen::Ref<Eigen::VectorXd> x_hat, Eigen::Index exclude_first = 0,
                 Eigen::Index exclude_last = 0) noexcept;

  /// ∂ẋ̂/∂log h_d at the query of the last successful predict() (its weights), column d
  /// of dv_dlogh (D x D), for the bandwidth fit's Jacobian. The intercept of the weighted fit is
  /// invariant to a rescaling of z, so h acts through the weights alone:
  ///   ∂w_n/∂log h_d = w_n z_n,d²,   ∂θ/∂w_n = M⁻¹ (v_n e_nᵀ - Λ' θ),
  /// with M the normal matrix, v_n = [1; z_n], e_n = ẋ_n - θᵀ v_n the local fit's residual and
  /// Λ' = ∂M/∂(Σ w) the ridge's growth with the total weight; so
  ///   ∂ẋ̂/∂log h_d = Σ_n w_n z_n,d² ((aᵀ v_n) e_n - θᵀ (Λ' a)),   a = M⁻¹ e₀.
  /// Neglected: the ridge on slopes is applied in z, so h also rescales it (a relative effect of
  /// the order of `ridge`, 1e-6 by default). One more pass over the near samples. No allocation.
  void velocity_width_gradient(Eigen::Ref<Eigen::MatrixXd> dv_dlogh) noexcept;

  const Eigen::VectorXd& bandwidth() const { return h_; }

 private:
  int D_;
  Eigen::Index N_;
  double ridge_;
  double log_peak_ = 0.0;
  Eigen::VectorXd h_, inv_h_;
  const Eigen::MatrixXd* positions_;
  const Eigen::MatrixXd* velocities_;
  Eigen::MatrixXd scaled_;       ///< D x N, x_n ./ h
  Eigen::MatrixXd scaled_rows_;  ///< N x D, the same, each dimension contiguous
  Eigen::VectorXd weight_;       ///< N, the last predict()'s kernel weights (0: excluded)
  // Buffers.
  Eigen::VectorXd query_, d2_, v_, a_, ridge_term_, residual_;
  Eigen::MatrixXd A_, b_, beta_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

}  // namespace mimic::lwr
