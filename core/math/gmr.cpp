#include "core/math/gmr.hpp"

#include <string>
#include <utility>

#include "core/common/error.hpp"

namespace mimic::math {
namespace {

void check_dims(const std::vector<int>& dims, Eigen::Index d, const char* what,
                std::vector<bool>& used) {
  if (dims.empty()) throw Error(std::string("Gmr: no ") + what + " dimensions");
  for (const int k : dims) {
    if (k < 0 || k >= d) {
      throw Error(std::string("Gmr: ") + what + " index " + std::to_string(k) +
                  " is out of range for " + std::to_string(d) + " dimensions");
    }
    if (used[k]) {
      throw Error(std::string("Gmr: dimension ") + std::to_string(k) +
                  " is listed twice (inputs and outputs must be disjoint, without repeats)");
    }
    used[k] = true;
  }
}

}  // namespace

Gmr::Gmr(const std::vector<Gaussian>& components, std::vector<int> input_dims,
         std::vector<int> output_dims, GmrOptions options)
    : input_dims_(std::move(input_dims)), output_dims_(std::move(output_dims)), options_(options) {
  if (components.empty()) throw Error("Gmr: no components");
  const Eigen::Index d = components.front().mean.size();
  std::vector<bool> used(static_cast<size_t>(d), false);
  check_dims(input_dims_, d, "input", used);
  check_dims(output_dims_, d, "output", used);
  const size_t K = components.size();
  input_density_.reserve(K);
  A_.reserve(K);
  b_.reserve(K);
  conditional_covariance_.reserve(K);
  for (size_t k = 0; k < K; ++k) {
    const auto& g = components[k];
    if (g.mean.size() != d || g.covariance.rows() != d || g.covariance.cols() != d) {
      throw Error("Gmr: component " + std::to_string(k) + " is not " + std::to_string(d) +
                  "-dimensional");
    }
    const Eigen::VectorXd mu_i = g.mean(input_dims_);
    const Eigen::VectorXd mu_o = g.mean(output_dims_);
    const Eigen::MatrixXd s_ii = g.covariance(input_dims_, input_dims_);
    const Eigen::MatrixXd s_io = g.covariance(input_dims_, output_dims_);
    const Eigen::MatrixXd s_oo = g.covariance(output_dims_, output_dims_);
    try {
      input_density_.emplace_back(mu_i, s_ii);
    } catch (const Error& e) {
      throw Error("Gmr: component " + std::to_string(k) + ": input marginal: " + e.what(),
                  e.kind());
    }
    // A_k = Σ^oi (Σ^ii)⁻¹  <=>  A_kᵀ = (Σ^ii)⁻¹ Σ^io, solved through the Cholesky factor.
    const Eigen::MatrixXd a = input_density_.back().llt().solve(s_io).transpose();
    b_.push_back(mu_o - a * mu_i);
    Eigen::MatrixXd cond = s_oo - a * s_io;
    conditional_covariance_.push_back(0.5 * (cond + cond.transpose()));
    A_.push_back(a);
  }
  stack_factors();
}

// The step's factors, stacked (gmr_kernels.hpp): the input marginals' W_k = L_k⁻¹,
// c_k = -W_k μ_k^i and n_k (StackedDensities), and A_k, b_k.
void Gmr::stack_factors() {
  // The kernels' sizes: the input and output dimensions (fixed-size where they are equal).
  stacked_densities_ = StackedDensities(input_density_, options_.fixed_size_kernels, options_.isa);
  stack_systems();
  if (output_dim() != input_dim())  // the mixture's kernel then runs at dynamic size
    kernels_ = gmr_kernels(input_dim(), output_dim(), options_.fixed_size_kernels, options_.isa);
  else
    kernels_ = stacked_densities_.kernels();
}

void Gmr::stack_systems() {
  const auto K = static_cast<Eigen::Index>(A_.size());
  const Eigen::Index dout = output_dim();
  systems_.gains.resize(K * dout, input_dim());
  systems_.offsets.resize(K * dout);
  for (Eigen::Index k = 0; k < K; ++k) {
    systems_.gains.middleRows(k * dout, dout) = A_[static_cast<size_t>(k)];
    systems_.offsets.segment(k * dout, dout) = b_[static_cast<size_t>(k)];
  }
}

void Gmr::set_system(int k, const Eigen::MatrixXd& gain, const Eigen::VectorXd& offset) {
  if (k < 0 || k >= num_components())
    throw Error("Gmr::set_system: component " + std::to_string(k) + " of " +
                    std::to_string(num_components()),
                ErrorKind::argument);
  if (gain.rows() != output_dim() || gain.cols() != input_dim() || offset.size() != output_dim())
    throw Error("Gmr::set_system: expected a " + std::to_string(output_dim()) + " x " +
                    std::to_string(input_dim()) + " gain and an offset of " +
                    std::to_string(output_dim()) + ", got " + std::to_string(gain.rows()) + " x " +
                    std::to_string(gain.cols()) + " and " + std::to_string(offset.size()),
                ErrorKind::argument);
  if (!gain.allFinite() || !offset.allFinite())
    throw Error("Gmr::set_system: component " + std::to_string(k) + ": non-finite system",
                ErrorKind::argument);
  A_[static_cast<size_t>(k)] = gain;
  b_[static_cast<size_t>(k)] = offset;
  stack_systems();
}

GmrFactorView Gmr::view() const noexcept {
  GmrFactorView f = stacked_densities_.view();
  f.output_dim = output_dim();
  f.gains = systems_.gains.data();
  f.offsets = systems_.offsets.data();
  return f;
}

GmrWorkspace Gmr::make_workspace() const {
  GmrWorkspace ws;
  ws.input.resize(input_dim());
  ws.output.resize(output_dim());
  ws.conditional_means.resize(output_dim(), num_components());
  ws.whitened.resize(num_components() * input_dim());
  return ws;
}

void Gmr::input_log_densities(const Eigen::Ref<const Eigen::VectorXd>& input,
                              Eigen::Ref<Eigen::VectorXd> log_b, GmrWorkspace& ws) const noexcept {
  kernels_.log_densities(view(), input.data(), log_b.data(), ws.whitened.data());
}

// Eq. (2): ô = Σ_k h_k (A_k in + b_k), identical to Eq. (1).
void Gmr::predict(const Eigen::Ref<const Eigen::VectorXd>& input,
                  const Eigen::Ref<const Eigen::VectorXd>& weights,
                  Eigen::Ref<Eigen::VectorXd> out_mean, Eigen::MatrixXd* out_cov,
                  GmrWorkspace& ws) const {
  const auto K = static_cast<Eigen::Index>(A_.size());
  const Eigen::Index n_out = output_dim();
  kernels_.mix(view(), input.data(), weights.data(), out_mean.data(), ws.conditional_means.data());
  if (out_cov == nullptr) return;
  if (out_cov->rows() != n_out || out_cov->cols() != n_out) out_cov->resize(n_out, n_out);
  out_cov->setZero();
  for (Eigen::Index k = 0; k < K; ++k) {
    const double h = weights[k];
    if (h == 0.0) continue;
    *out_cov += h * conditional_covariance_[k];
    if (options_.include_mean_spread) {
      ws.output = ws.conditional_means.col(k) - out_mean;
      for (Eigen::Index c = 0; c < n_out; ++c) {
        for (Eigen::Index r = 0; r < n_out; ++r)
          (*out_cov)(r, c) += h * ws.output[r] * ws.output[c];
      }
    }
  }
}

}  // namespace mimic::math
