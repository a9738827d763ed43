// A serial chain of a robot from a base frame to a tip frame (RobotDescription::chain): forward
// kinematics and the geometric Jacobian of the tip, through Orocos KDL's recursive solvers.
//
// Conventions: q is the vector of the chain's movable joints from base to tip (rad or m). The
// pose is the tip frame in the base frame. The Jacobian is 6 x n, rows [v; ω]: the linear
// velocity of the tip's origin and the angular velocity, both in base-frame axes, so that
// [ṗ; ω] = J(q) q̇.
//
// Real-time use: forward() and jacobian() copy q into scratch space held by the chain and do
// not allocate; a chain is therefore not safe to use from two threads at once (make one per
// thread: copies are independent).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace mimic::kinematics {

/// One movable joint's limits, as its URDF <limit> says; a continuous joint has infinite
/// position limits, and a missing velocity or effort is infinite.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();  ///< rad (m for prismatic)
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();  ///< rad/s (m/s)
  double effort = std::numeric_limits<double>::infinity();    ///< N m (N)
};

struct JointInfo {
  std::string name;
  JointLimits limits;
  std::string child;  ///< the link it moves, whose origin lies on the joint's axis
};

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

class KinematicChain {
 public:
  KinematicChain(const KinematicChain&);
  KinematicChain& operator=(const KinematicChain&);
  KinematicChain(KinematicChain&&) noexcept;
  KinematicChain& operator=(KinematicChain&&) noexcept;
  ~KinematicChain();

  const std::string& base() const noexcept;
  const std::string& tip() const noexcept;
  int num_joints() const noexcept;
  /// The chain's movable joints, base to tip.
  const std::vector<JointInfo>& joints() const noexcept;
  /// For each of the chain's joints, its index in RobotDescription::joints().
  const std::vector<int>& joint_indices() const noexcept;
  Eigen::VectorXd lower_limits() const;
  Eigen::VectorXd upper_limits() const;

  /// The tip's pose in the base frame. q: num_joints(). Throws mimic::Error (argument) on a
  /// wrong size. No allocation.
  Eigen::Isometry3d forward(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// The 6 x n Jacobian at q into `out` (resized if it is not 6 x n, which allocates). Throws
  /// like forward(). No allocation otherwise.
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& out) const;
  Jacobian jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// J̇ q̇ at (q, q̇): the tip's acceleration [a; α] when the joints do not accelerate, the term
  /// acceleration-level control removes, ẍ = J q̈ + J̇ q̇ (KDL's ChainJntToJacDotSolver, in
  /// the Jacobian's representation). Throws like forward(). No allocation.
  Eigen::Matrix<double, 6, 1> jacobian_dot_qdot(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                const Eigen::Ref<const Eigen::VectorXd>& qd) const;
  /// The pose of every frame along the chain (the base, then each segment's tip), for drawing
  /// the robot's posture. Allocates.
  std::vector<Eigen::Isometry3d> frame_poses(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  friend class RobotDescription;
  struct Impl;
  explicit KinematicChain(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace mimic::kinematics
