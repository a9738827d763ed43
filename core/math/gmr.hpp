// Gaussian Mixture Regression for any split of the dimensions into inputs (i) and outputs (o),
// Eq. (1), (2) and Appendix A. For each component, precomputed once:
//
//   N(μ_k^i, Σ_k^ii)                   input marginal, through its Cholesky factor
//   A_k = Σ_k^oi (Σ_k^ii)⁻¹             solved through that factor, never inverted
//   b_k = μ_k^o - A_k μ_k^i
//   Σ_k^cond = Σ_k^oo - Σ_k^oi (Σ_k^ii)⁻¹ Σ_k^io
//
// so a prediction is K matrix-vector products (stacked into one for the step,
// gmr_kernels.hpp): Eq. (2), the mixture of linear systems
//   ô = Σ_k h_k (A_k in + b_k),
// which equals Eq. (1), Σ_k h_k [μ_k^o + Σ_k^oi (Σ_k^ii)⁻¹ (in - μ_k^i)]. The weights h come from
// the caller (spatial_weights or the forward variable, forward_variable.hpp, fed with
// input_log_densities). The velocity target ẋ̂(x) uses inputs = x dims, outputs = ẋ dims; the
// position target of Appendix A, x̂(ẋ) = Σ_k h_k (M'_k ẋ + v'_k), is the same class with the
// split swapped.
//
// Covariance of the prediction: Σ̂ = Σ_k h_k Σ_k^cond (the notes' reading, Sec. 3), optionally
// plus the spread of the conditional means Σ_k h_k (m_k - ô)(m_k - ô)ᵀ (GmrOptions), which
// makes Σ̂ the exact covariance of the conditional mixture.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/math/gaussian.hpp"
#include "core/math/gmr_kernels.hpp"
#include "core/math/stacked_densities.hpp"

namespace mimic::math {

struct GmrOptions {
  bool include_mean_spread = false;
  /// The step's kernels at compile-time size where one exists (gmr_kernels.hpp); false: the
  /// dynamic-size ones everywhere (the reference the fixed-size ones are tested against).
  bool fixed_size_kernels = true;
  /// The instruction set of the step's kernels: the best this CPU has, or the baseline.
  GmrIsa isa = GmrIsa::best;
};

/// The linear systems of the step's kernels (gmr_kernels.hpp), stacked.
struct GmrSystems {
  Eigen::MatrixXd gains;    ///< (K · output_dim) x input_dim, A_k stacked
  Eigen::VectorXd offsets;  ///< K · output_dim, b_k
};

/// Scratch space for Gmr's real-time methods; get one from Gmr::make_workspace().
struct GmrWorkspace {
  Eigen::VectorXd input;              ///< input_dim
  Eigen::VectorXd output;             ///< output_dim
  Eigen::MatrixXd conditional_means;  ///< output_dim x K, m_k = A_k in + b_k of the last predict
  Eigen::VectorXd whitened;           ///< K · input_dim, W_k in + c_k (gmr_kernels.hpp)
};

class Gmr {
 public:
  /// components: K Gaussians over d dimensions; input_dims, output_dims: indices in [0, d),
  /// non-empty, without repeats, disjoint (outputs need not be the complement of inputs).
  /// Throws mimic::Error (argument) for bad indices, (numeric) if an input marginal Σ_k^ii is
  /// not positive definite.
  Gmr(const std::vector<Gaussian>& components, std::vector<int> input_dims,
      std::vector<int> output_dims, GmrOptions options = {});

  /// A workspace sized for this model (allocates; call outside the real-time loop).
  GmrWorkspace make_workspace() const;

  /// log N(input; μ_k^i, Σ_k^ii) for every component. input: input_dim, log_b: K.
  /// Real-time safe: no allocation.
  void input_log_densities(const Eigen::Ref<const Eigen::VectorXd>& input,
                           Eigen::Ref<Eigen::VectorXd> log_b, GmrWorkspace& ws) const noexcept;

  /// Eq. (1)/(2): out_mean = Σ_k h_k (A_k input + b_k). input: input_dim, weights: K (used as
  /// given; they should sum to 1), out_mean: output_dim. If out_cov is not null it receives
  /// Σ_k h_k Σ_k^cond (+ the mean spread if enabled), output_dim x output_dim; pass a matrix
  /// of that size to stay allocation-free (a wrong size is resized, which allocates).
  /// Components with zero weight are skipped. No allocation otherwise.
  void predict(const Eigen::Ref<const Eigen::VectorXd>& input,
               const Eigen::Ref<const Eigen::VectorXd>& weights,
               Eigen::Ref<Eigen::VectorXd> out_mean, Eigen::MatrixXd* out_cov,
               GmrWorkspace& ws) const;

  /// Replaces component k's linear system by out = gain · input + offset (gain: output_dim x
  /// input_dim, offset: output_dim, finite) in Eq. (2)'s mixture; its input density and
  /// conditional covariance stay. For a state whose regression is overridden by a known one (the
  /// hmm encoder's terminal states: x = g + A*⁻¹ ẋ), at no cost per step. Allocates. Throws
  /// mimic::Error (argument) on a bad k, size or value.
  void set_system(int k, const Eigen::MatrixXd& gain, const Eigen::VectorXd& offset);

  int num_components() const noexcept { return static_cast<int>(A_.size()); }
  int input_dim() const noexcept { return static_cast<int>(input_dims_.size()); }
  int output_dim() const noexcept { return static_cast<int>(output_dims_.size()); }
  const std::vector<int>& input_dims() const noexcept { return input_dims_; }
  const std::vector<int>& output_dims() const noexcept { return output_dims_; }
  const GmrOptions& options() const noexcept { return options_; }
  /// The input dimension of the step's fixed-size kernels, 0 when they are the dynamic ones.
  int kernel_dim() const noexcept { return kernels_.fixed_dim; }
  /// The instruction set of the step's kernels: "baseline" or "avx2+fma".
  const char* kernel_isa() const noexcept { return kernels_.isa; }

  /// A_k = Σ_k^oi (Σ_k^ii)⁻¹: output_dim x input_dim.
  const Eigen::MatrixXd& A(int k) const { return A_.at(static_cast<size_t>(k)); }
  /// b_k = μ_k^o - A_k μ_k^i: output_dim.
  const Eigen::VectorXd& b(int k) const { return b_.at(static_cast<size_t>(k)); }
  /// Σ_k^oo - Σ_k^oi (Σ_k^ii)⁻¹ Σ_k^io: output_dim x output_dim.
  const Eigen::MatrixXd& conditional_covariance(int k) const {
    return conditional_covariance_.at(static_cast<size_t>(k));
  }
  /// N(μ_k^i, Σ_k^ii), the input marginal of component k.
  const GaussianDensity& input_density(int k) const {
    return input_density_.at(static_cast<size_t>(k));
  }

 private:
  void stack_factors();
  void stack_systems();
  GmrFactorView view() const noexcept;

  std::vector<int> input_dims_;
  std::vector<int> output_dims_;
  GmrOptions options_;
  std::vector<GaussianDensity> input_density_;
  std::vector<Eigen::MatrixXd> A_;
  std::vector<Eigen::VectorXd> b_;
  std::vector<Eigen::MatrixXd> conditional_covariance_;
  StackedDensities stacked_densities_;  ///< the input marginals, stacked for the step's kernels
  GmrSystems systems_;                  ///< A_k and b_k, stacked likewise
  GmrKernels kernels_;
};

}  // namespace mimic::math
