// exp over a vector, as exact as libm's: Eigen's vectorised exp (two or more lanes at once) where
// it is accurate, std::exp where Eigen clamps. Eigen clamps its argument to about [-709.4, 709.8],
// so it would give exp(-inf) = exp(-1000) ≈ 1e-308 where the true value is 0 (or a subnormal):
// structural zeros of the forward variable would become tiny masses. Below kScalarExpBelow
// elements libm's exp is called per element: the vectorised loop's setup costs more than it
// saves there (a forward step of K = 4 states). Real-time safe.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace mimic::math {

/// Vectors shorter than this take libm's exp element by element.
inline constexpr Eigen::Index kScalarExpBelow = 8;

/// out = exp(in), elementwise. in, out: the same size; they may not alias.
inline void exp_into(const Eigen::Ref<const Eigen::ArrayXd>& in,
                     Eigen::Ref<Eigen::ArrayXd> out) noexcept {
  if (in.size() < kScalarExpBelow) {
    for (Eigen::Index i = 0; i < in.size(); ++i) out[i] = std::exp(in[i]);
    return;
  }
  constexpr double kLow = -708.0, kHigh = 709.0;  // inside Eigen's clamp, with a margin
  out = in.exp();
  for (Eigen::Index i = 0; i < in.size(); ++i)
    if (!(in[i] >= kLow && in[i] <= kHigh)) out[i] = std::exp(in[i]);  // and NaN stays NaN
}

}  // namespace mimic::math
