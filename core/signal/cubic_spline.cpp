// Natural cubic spline with a hand-written tridiagonal solve (see cubic_spline.hpp).
#include "core/signal/cubic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.hpp"

namespace mimic {

NaturalCubicSpline::NaturalCubicSpline(std::vector<double> x, std::vector<double> y)
    : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) {
    throw Error("NaturalCubicSpline: need n >= 2 knots and as many values, got " +
                std::to_string(n) + " knots and " + std::to_string(y_.size()) + " values");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x_[i]) || !std::isfinite(y_[i])) {
      throw Error("NaturalCubicSpline: knot " + std::to_string(i + 1) + " is not finite");
    }
    if (i > 0 && !(x_[i] > x_[i - 1])) {
      throw Error("NaturalCubicSpline: knot " + std::to_string(i + 1) +
                  " is not greater than the previous one (expected strictly increasing knots)");
    }
  }
  m_.assign(n, 0.0);
  if (n == 2) return;
  // Unknowns M_1..M_{n-2}; row r (0-based) is knot i = r + 1.
  const std::size_t k = n - 2;
  std::vector<double> sub(k), diag(k), sup(k), rhs(k);
  for (std::size_t r = 0; r < k; ++r) {
    const std::size_t i = r + 1;
    const double h0 = x_[i] - x_[i - 1];
    const double h1 = x_[i + 1] - x_[i];
    sub[r] = h0;
    diag[r] = 2.0 * (h0 + h1);
    sup[r] = h1;
    rhs[r] = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
  }
  // Thomas algorithm: forward elimination, then back substitution.
  for (std::size_t r = 1; r < k; ++r) {
    const double w = sub[r] / diag[r - 1];
    diag[r] -= w * sup[r - 1];
    rhs[r] -= w * rhs[r - 1];
  }
  m_[k] = rhs[k - 1] / diag[k - 1];
  for (std::size_t r = k - 1; r-- > 0;) {
    m_[r + 1] = (rhs[r] - sup[r] * m_[r + 2]) / diag[r];
  }
}

double NaturalCubicSpline::operator()(double x) const noexcept {
  // Interval i with x_i <= x < x_{i+1}, clamped to the first and last intervals.
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  std::size_t i = it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  i = std::min(i, x_.size() - 2);
  const double h = x_[i + 1] - x_[i];
  const double a = x_[i + 1] - x;
  const double b = x - x_[i];
  return m_[i] * a * a * a / (6.0 * h) + m_[i + 1] * b * b * b / (6.0 * h) +
         (y_[i] - m_[i] * h * h / 6.0) * a / h + (y_[i + 1] - m_[i + 1] * h * h / 6.0) * b / h;
}

}  // namespace mimic
