// Reproduction with the `tgmr` encoder: time is the input. reset() sets t = 0; every step
// retrieves, by GMR on the GMM over [t; x; ẋ] (Sec. III-B, "estimating P(x, ẋ | t)"),
//   h_k(t)  ∝ π_k N(t; μ_k^t, Σ_k^t)                               spatial weights in t
//   [x̂; ẋ̂] = Σ_k h_k [μ_k^xẋ + Σ_k^(xẋ)t (Σ_k^t)⁻¹ (t - μ_k^t)]    Eq. (1) with t as input
//   Σ̂       = Σ_k h_k (Σ_k^(xẋ) - Σ_k^(xẋ)t (Σ_k^t)⁻¹ Σ_k^t(xẋ))
// and then advances t by the step's dt. With hold_at_end (after_end = "hold"), t stops at the
// reference's duration T and the target is then the demonstrations' mean end point g with
// ẋ̂ = -(terminal_rate / T)(x - g): a frozen time has no velocity of its own, and the first-order
// approach brings the robot to rest at the end even where the adaptive stiffness of Eq. (4) is
// near zero. (x̂(T) itself, GMR at the edge of the trained range, lies up to 7 % of the extent
// from the demonstrations' end on 7-D VITE data.) L(x) is then read against g with the
// conditional covariance at T, so κP too vanishes at the goal.
//
// Log-likelihood for the adaptive stiffness of Eq. (4) (documented choice; the paper only says
// TGMR uses the same controller): the conditional Gaussian of x given t,
//   L(x, t) = log N(x; x̂(t), Σ̂^x(t)),   L_max(t) = its peak,
//   L_min(t) = min over the vertices of W of log N(x; x̂(t), Σ̂^x(t))  (Eq. 4 with one Gaussian),
// L_min precomputed on 101 times over the reference's duration and interpolated linearly (held
// constant beyond it). The bounds therefore move with t; the target carries them every step.
#pragma once

#include <Eigen/Cholesky>

#include "core/math/gmr.hpp"
#include "mimic/encoder.h"
#include "tgmr_model.hpp"

namespace mimic::tgmr {

class Retrieval {
 public:
  Retrieval(const TgmrModel& model, bool hold_at_end, double terminal_rate);

  void reset() noexcept { t_ = 0.0; }
  /// Real-time: no allocation, no lock, no I/O.
  mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                    mimic_error* err) noexcept;

  /// L_min(t) from the table (t clamped to the table's range).
  double likelihood_min_at(double t) const noexcept;
  const Eigen::VectorXd& table_times() const { return table_t_; }
  const Eigen::VectorXd& table_likelihood_min() const { return table_min_; }

 private:
  /// x̂, ẋ̂ (in out_) and Σ̂ (in cov_) at time t.
  void retrieve(double t) noexcept;

  int D_, K_;
  math::Gmr gmr_;  ///< input t, outputs [x; ẋ]
  Eigen::VectorXd log_pi_;
  Eigen::VectorXd table_t_, table_min_;
  // Real-time buffers, sized here.
  math::GmrWorkspace ws_;
  Eigen::VectorXd in_, log_b_, h_, out_, diff_;
  Eigen::MatrixXd cov_, cov_x_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  double t_ = 0.0;
  double duration_;
  bool hold_at_end_;
  double approach_rate_;  ///< terminal_rate / T (1/s)
  Eigen::VectorXd goal_;  ///< D
};

}  // namespace mimic::tgmr
