#include "core/math/orientation.hpp"

#include <algorithm>
#include <cmath>

namespace mimic::math {

namespace {

Eigen::Quaterniond upper_hemisphere(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond u = q.normalized();
  if (u.w() < 0) u.coeffs() = -u.coeffs();
  return u;
}

}  // namespace

Eigen::Vector3d quaternion_vector(const Eigen::Quaterniond& q) { return upper_hemisphere(q).vec(); }

Eigen::Quaterniond quaternion_from_vector(const Eigen::Vector3d& v) {
  const double n2 = v.squaredNorm();
  if (n2 >= 1.0) {
    const Eigen::Vector3d u = n2 > 0 ? Eigen::Vector3d(v / std::sqrt(n2)) : v;
    return Eigen::Quaterniond(0.0, u.x(), u.y(), u.z());
  }
  return Eigen::Quaterniond(std::sqrt(1.0 - n2), v.x(), v.y(), v.z());
}

Eigen::Matrix3d quaternion_vector_rate(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond u = upper_hemisphere(q);
  const Eigen::Vector3d v = u.vec();
  Eigen::Matrix3d cross;  // [v]×
  cross << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return 0.5 * (u.w() * Eigen::Matrix3d::Identity() - cross);
}

Eigen::Matrix3d quaternion_vector_rate_dot(const Eigen::Quaterniond& q,
                                           const Eigen::Vector3d& omega) {
  const Eigen::Quaterniond u = upper_hemisphere(q);
  const double w_dot = -0.5 * u.vec().dot(omega);                   // ẇ = -½ vᵀ ω
  const Eigen::Vector3d v_dot = quaternion_vector_rate(u) * omega;  // v̇ = E ω
  Eigen::Matrix3d cross;                                            // [v̇]×
  cross << 0, -v_dot.z(), v_dot.y(), v_dot.z(), 0, -v_dot.x(), -v_dot.y(), v_dot.x(), 0;
  return 0.5 * (w_dot * Eigen::Matrix3d::Identity() - cross);
}

}  // namespace mimic::math
