// Swept error area (see swept_area.hpp).
#include "core/eval/swept_area.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/common/error.hpp"

namespace mimic {
namespace {

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

/// Half the norm of u x v in any dimension: sqrt(|u|²|v|² - (u·v)²) / 2 (never negative).
double triangle_area(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
  const Eigen::VectorXd u = b - a, v = c - a;
  const double uv = u.dot(v);
  return 0.5 * std::sqrt(std::max(0.0, u.squaredNorm() * v.squaredNorm() - uv * uv));
}

/// Where the segments p0 p1 and q0 q1 cross strictly inside both (none when they are parallel,
/// or meet at an end: then the quadrilateral is not a bow tie).
std::optional<Eigen::Vector2d> crossing(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                        const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
  const Eigen::Vector2d r = p1 - p0, s = q1 - q0;
  const double denominator = cross(r, s);
  if (denominator == 0.0) return std::nullopt;
  const double u = cross(q0 - p0, s) / denominator;  // along p
  const double w = cross(q0 - p0, r) / denominator;  // along q
  if (!(u > 0.0 && u < 1.0 && w > 0.0 && w < 1.0)) return std::nullopt;
  return Eigen::Vector2d(p0 + u * r);
}

double planar_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  // Edges a b and c d cross: the bow tie's triangles are (p, b, c) and (p, d, a).
  if (const auto p = crossing(a, b, c, d))
    return 0.5 * (std::abs(cross(b - *p, c - *p)) + std::abs(cross(d - *p, a - *p)));
  // Edges b c and d a cross: (a, b, p) and (p, c, d).
  if (const auto p = crossing(b, c, d, a))
    return 0.5 * (std::abs(cross(b - a, *p - a)) + std::abs(cross(c - *p, d - *p)));
  // A simple quadrilateral: the shoelace formula.
  return 0.5 * std::abs(cross(a, b) + cross(b, c) + cross(c, d) + cross(d, a));
}

}  // namespace

double quadrilateral_area(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& c, const Eigen::VectorXd& d) {
  if (a.size() == 2) return planar_area(a, b, c, d);
  return std::min(triangle_area(a, b, c) + triangle_area(a, c, d),
                  triangle_area(a, b, d) + triangle_area(b, c, d));
}

double swept_error_area(const Eigen::MatrixXd& reproduction, const Eigen::MatrixXd& demo) {
  if (reproduction.rows() != demo.rows() || reproduction.cols() != demo.cols() ||
      reproduction.rows() < 1 || reproduction.cols() < 1) {
    std::ostringstream s;
    s << "SEA: the reproduction is " << reproduction.rows() << " x " << reproduction.cols()
      << " and the demonstration " << demo.rows() << " x " << demo.cols()
      << " (expected both D x T, sampled at the same times)";
    throw Error(s.str());
  }
  double area = 0.0;
  for (Eigen::Index k = 0; k + 1 < demo.cols(); ++k)  // Eq. 14: x'_k → x'_{k+1} → x_{k+1} → x_k
    area += quadrilateral_area(reproduction.col(k), reproduction.col(k + 1), demo.col(k + 1),
                               demo.col(k));
  return area;
}

}  // namespace mimic
