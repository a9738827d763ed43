// Orientation for learning (Sec. V): "a quaternion representation of the orientation is used,
// where three of the four quaternion components are used (the fourth quaternion component is
// reconstructed afterwards)". A unit quaternion q = (w, v) and -q are the same rotation; the
// three-component form keeps the hemisphere w >= 0 and stores v = (x, y, z):
//
//   v = sign(w) (x, y, z),      w = sqrt(1 - ||v||²)     (the reconstruction)
//
// which is continuous and one-to-one for rotations of less than 180° (w > 0) and folds at
// 180° (w = 0), where the sign flips. Its rate follows from q̇ = ½ (0, ω) ⊗ q, ω the angular
// velocity in base-frame axes:
//
//   v̇ = E(q) ω,   E(q) = ½ (w I - [v]×),   det E = w / 8
//
// so E is invertible wherever w > 0, and ω = E⁻¹ v̇ turns a learned rate back into the angular
// velocity a robot's Jacobian takes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mimic::math {

/// (x, y, z) of q, or of -q when q's w < 0 (q need not be normalised; it is).
Eigen::Vector3d quaternion_vector(const Eigen::Quaterniond& q);

/// The unit quaternion with w = sqrt(1 - ||v||²) >= 0 and vector part v; a v longer than 1 (a
/// learned value slightly off the sphere) is scaled back to length 1 (w = 0).
Eigen::Quaterniond quaternion_from_vector(const Eigen::Vector3d& v);

/// E(q) = ½ (w I - [v]×) for q in the w >= 0 hemisphere (q is moved there first).
Eigen::Matrix3d quaternion_vector_rate(const Eigen::Quaterniond& q);

/// Ė(q, ω) = ½ (ẇ I - [v̇]×) with ẇ = -½ vᵀ ω and v̇ = E(q) ω: the term of the vector's
/// acceleration v̈ = E ω̇ + Ė ω that acceleration-level control removes, ω̇ = E⁻¹ (v̈ - Ė ω).
Eigen::Matrix3d quaternion_vector_rate_dot(const Eigen::Quaterniond& q,
                                           const Eigen::Vector3d& omega);

}  // namespace mimic::math
