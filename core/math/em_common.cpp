#include "core/math/em_common.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/math/scatter_kernel.hpp"

namespace mimic::math::detail {

void validate_em_options(const EmOptions& o, const std::string& who) {
  auto fail = [&](const std::string& what) {
    throw Error(who + ": option " + what, ErrorKind::argument);
  };
  if (o.num_states < 1) fail("num_states = " + std::to_string(o.num_states) + " (need >= 1)");
  if (o.max_iterations < 1) {
    fail("max_iterations = " + std::to_string(o.max_iterations) + " (need >= 1)");
  }
  if (o.min_iterations < 0) {
    fail("min_iterations = " + std::to_string(o.min_iterations) + " (need >= 0)");
  }
  if (!(o.tolerance >= 0.0)) fail("tolerance = " + std::to_string(o.tolerance) + " (need >= 0)");
  if (!(o.regularization >= 0.0) || !std::isfinite(o.regularization)) {
    fail("regularization = " + std::to_string(o.regularization) + " (need finite >= 0)");
  }
  if (!(o.state_regularization >= 0.0) || !std::isfinite(o.state_regularization)) {
    fail("state_regularization = " + std::to_string(o.state_regularization) +
         " (need finite >= 0)");
  }
  if (!(o.regularization_floor >= 0.0) || !std::isfinite(o.regularization_floor)) {
    fail("regularization_floor = " + std::to_string(o.regularization_floor) +
         " (need finite >= 0)");
  }
}

void check_finite_data(const Eigen::MatrixXd& data, const std::string& who,
                       const std::string& what) {
  if (data.rows() == 0 || data.cols() == 0) {
    throw Error(who + ": " + what + " is empty (" + std::to_string(data.rows()) + " x " +
                    std::to_string(data.cols()) + ")",
                ErrorKind::argument);
  }
  if (data.allFinite()) return;
  for (Eigen::Index n = 0; n < data.cols(); ++n) {
    for (Eigen::Index r = 0; r < data.rows(); ++r) {
      if (!std::isfinite(data(r, n))) {
        throw Error(who + ": " + what + ": sample " + std::to_string(n) + ", dimension " +
                        std::to_string(r) + " is " + (std::isnan(data(r, n)) ? "NaN" : "inf"),
                    ErrorKind::numeric);
      }
    }
  }
}

Gaussian weighted_gaussian(const Eigen::MatrixXd& data,
                           const Eigen::Ref<const Eigen::VectorXd>& weights, double weight_sum,
                           const Eigen::VectorXd& ridge) {
  Gaussian g;
  g.mean = data * weights / weight_sum;
  // Σ_n w_n (x_n - μ)(x_n - μ)ᵀ over blocks of columns: two d x N temporaries per state and
  // iteration were 11 MB each at N = 10⁵, allocated and faulted in anew every time (issue 13:
  // 70 % of a fit). A set of up to kBlock samples is one block, its rows padded for the scatter
  // kernel (scatter_kernel.hpp: the lower triangle only, AVX2 + FMA where present, about 1.8x
  // Eigen's baseline product at d = 14).
  constexpr Eigen::Index kBlock = 4096;
  static const ScatterKernel scatter_kernel = weighted_scatter_kernel();
  const Eigen::Index N = data.cols(), d = data.rows(), stride = scatter_stride(d);
  Eigen::MatrixXd scatter = Eigen::MatrixXd::Zero(d, d);
  Eigen::MatrixXd centered = Eigen::MatrixXd::Zero(stride, std::min(kBlock, N));  // padded rows
  for (Eigen::Index n = 0; n < N; n += kBlock) {
    const Eigen::Index m = std::min(kBlock, N - n);
    centered.topLeftCorner(d, m) = data.middleCols(n, m).colwise() - g.mean;
    scatter_kernel(centered.data(), stride, d, m, weights.data() + n, scatter.data());
  }
  scatter.triangularView<Eigen::StrictlyUpper>() = scatter.transpose();
  g.covariance = regularized(scatter / weight_sum, ridge);
  return g;
}

void shrink_to_diagonal(Gaussian& g, double amount) { g.covariance.diagonal() *= 1.0 + amount; }

std::vector<Gaussian> gaussians_from_labels(const Eigen::MatrixXd& data,
                                            const std::vector<int>& labels, int K,
                                            const Gaussian& pooled, const Eigen::VectorXd& ridge) {
  std::vector<Gaussian> out;
  out.reserve(static_cast<size_t>(K));
  for (int k = 0; k < K; ++k) {
    std::vector<Eigen::Index> members;
    for (size_t n = 0; n < labels.size(); ++n) {
      if (labels[n] == k) members.push_back(static_cast<Eigen::Index>(n));
    }
    if (members.empty()) {
      out.push_back(pooled);
    } else if (members.size() < 2) {
      out.push_back(Gaussian{data.col(members.front()), pooled.covariance});
    } else {
      out.push_back(sample_gaussian(data(Eigen::all, members), ridge));
    }
  }
  return out;
}

double relative_gain(double previous, double current) noexcept {
  const double gain = current - previous;
  return previous != 0.0 ? gain / std::abs(previous) : gain;
}

std::vector<GaussianDensity> make_densities(const std::vector<Gaussian>& gaussians,
                                            const std::string& who) {
  std::vector<GaussianDensity> out;
  out.reserve(gaussians.size());
  for (size_t k = 0; k < gaussians.size(); ++k) {
    try {
      out.emplace_back(gaussians[k]);
    } catch (const Error& e) {
      throw Error(who + ": state " + std::to_string(k) + ": " + e.what(), e.kind());
    }
  }
  return out;
}

void check_finite_gaussian(const Gaussian& g, const std::string& who, int state) {
  if (!g.mean.allFinite() || !g.covariance.allFinite()) {
    throw Error(who + ": state " + std::to_string(state) +
                    ": parameters became non-finite (NaN/inf) in the M-step",
                ErrorKind::numeric);
  }
}

}  // namespace mimic::math::detail
