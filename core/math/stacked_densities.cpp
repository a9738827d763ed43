#include "core/math/stacked_densities.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::math {

StackedDensities::StackedDensities(const std::vector<GaussianDensity>& densities,
                                   bool fixed_size_kernels, GmrIsa isa) {
  if (densities.empty()) throw Error("StackedDensities: no densities", ErrorKind::argument);
  const auto K = static_cast<Eigen::Index>(densities.size());
  const Eigen::Index d = densities.front().dim();
  whitening_.resize(K * d, d);
  whitened_means_.resize(K * d);
  log_normalizers_.resize(K);
  for (Eigen::Index k = 0; k < K; ++k) {
    const auto& g = densities[static_cast<std::size_t>(k)];
    if (g.dim() != d)
      throw Error("StackedDensities: density " + std::to_string(k) + " has dimension " +
                      std::to_string(g.dim()) + ", the first " + std::to_string(d),
                  ErrorKind::argument);
    whitening_.middleRows(k * d, d) = g.whitening();
    whitened_means_.segment(k * d, d) = -g.whitening() * g.mean();
    log_normalizers_(k) = g.log_normalizer();
  }
  kernels_ = gmr_kernels(d, d, fixed_size_kernels, isa);
}

GmrFactorView StackedDensities::view() const noexcept {
  return {num_components(),        dim(),   0,      whitening_.data(), whitened_means_.data(),
          log_normalizers_.data(), nullptr, nullptr};
}

void StackedDensities::log_densities(const Eigen::MatrixXd& data, Eigen::MatrixXd& out) const {
  if (data.rows() != dim())
    throw Error("StackedDensities: data has " + std::to_string(data.rows()) +
                    " rows, the densities dimension " + std::to_string(dim()),
                ErrorKind::argument);
  out.resize(num_components(), data.cols());
  Eigen::VectorXd whitened(whitening_.rows());
  const GmrFactorView f = view();
  for (Eigen::Index n = 0; n < data.cols(); ++n)
    kernels_.log_densities(f, data.col(n).data(), out.col(n).data(), whitened.data());
}

}  // namespace mimic::math
