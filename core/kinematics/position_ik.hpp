// Position inverse kinematics: the joint angles that put a chain's tip at a target position
// (and, if given, orientation), by iterating the damped least squares step of
// damped_least_squares.hpp from a start posture and clamping to the joint limits after each
// step (the closed-loop inverse kinematics of Sciavicco & Siciliano, with DLS):
//
//   e = [p* - p(q); w θ(R* R(q)ᵀ)],   q <- clamp(q + J_w# e, lower, upper)
//
// θ(·) is the rotation vector (axis times angle, in base-frame axes, so it matches the
// Jacobian's ω rows) and w the orientation weight (m per rad), which makes a 6-D error one
// unit. A local iteration can stop in a branch of the joint space that does not reach the
// target (a local minimum within the limits); the solver then starts again from up to
// `restarts` postures spread over the limits (a Halton sequence: deterministic) and keeps the
// best. ik_refinement.hpp polishes the result with Ceres under the same bounds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/kinematics/damped_least_squares.hpp"
#include "core/kinematics/kinematic_chain.hpp"

namespace mimic::kinematics {

struct IkTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::optional<Eigen::Quaterniond> orientation;  ///< none: position only (3-D task)
  double orientation_weight = 0.1;                ///< w, m per rad
};

struct IkOptions {
  int max_iterations = 500;             ///< per start
  int restarts = 16;                    ///< further starts tried while not converged
  double position_tolerance = 1e-7;     ///< m
  double orientation_tolerance = 1e-6;  ///< rad
  DlsOptions dls{0.01, 0.02};           ///< a position task's singular values are in m
};

struct IkResult {
  Eigen::VectorXd q;
  double position_error = 0;     ///< ||p* - p(q)||, m
  double orientation_error = 0;  ///< the angle of R* R(q)ᵀ, rad (0 without an orientation)
  int iterations = 0;
  bool converged = false;  ///< both errors within tolerance
  std::string status;      ///< what stopped it, in words
};

/// The weighted task error e of the header (3 or 6 entries) at q.
Eigen::VectorXd ik_error(const KinematicChain& chain, const IkTarget& target,
                         const Eigen::VectorXd& q);

/// Solves from q0 (n entries, clamped into the limits first). Throws mimic::Error (argument)
/// on a wrong size or a non-finite target; never throws for an unreachable target (the result
/// says it did not converge, and how far it is).
IkResult solve_position_ik(const KinematicChain& chain, const IkTarget& target,
                           const Eigen::VectorXd& q0, const IkOptions& options = {});

}  // namespace mimic::kinematics
