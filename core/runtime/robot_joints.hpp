// The host's reading of a robot's mimic.robot.kinematics/1 (ext/robot_kinematics.h): its joints
// with their limits, its named frames and the tree they hang in, the mode it will run in, and
// its kinematics called through the table: for `mimic describe`, demonstrations in robot terms
// (robot_terms.hpp), the joints' record of a reproduction (joints.csv) and its plots.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/runtime/handles.hpp"
#include "core/runtime/reproduction.hpp"
#include "mimic/ext/robot_kinematics.h"

namespace mimic {

struct RobotJoint {
  std::string name;
  double position_min, position_max;  ///< rad or m; -inf / +inf where unbounded
  double velocity_max, effort_max;    ///< +inf where unbounded
};

struct RobotFrame {
  std::string name;
  int parent = -1;  ///< the frame it hangs from, -1 the base (or unknown: an ABI 2.0 robot)
};

struct RobotJoints {
  std::vector<RobotJoint> joints;
  std::vector<RobotFrame> frames;
  bool has_tree = false;  ///< the robot told the frames' parents (ABI 2.1)
  /// The mode of the next reproduction, where the robot tells it (ABI 2.1): task space, and
  /// the frame it commands there.
  std::optional<bool> task_space;
  int task_frame = -1;

  int dof() const { return static_cast<int>(joints.size()); }
  /// The index of frame `name`, -1 if it has none.
  int frame_index(const std::string& name) const;
  /// "a, b, c": the frames' names, for messages.
  std::string frame_names() const;
};

/// The robot's joints and frames, or nothing when it offers no kinematics. Throws mimic::Error
/// naming the robot if the extension answers badly.
std::optional<RobotJoints> robot_joints(const RobotHandle& robot);

/// The robot's clamp_counts (mimic.robot.kinematics/1, ABI 2.1), or null when it does not count
/// its clamps. Called with the instance (RobotHandle::instance()) and dof-sized arrays.
using ClampCountsFn = mimic_status (*)(void* self, int64_t* position, int64_t* velocity,
                                       int64_t* effort, int32_t dof, mimic_error* err);
ClampCountsFn clamp_counter(const RobotHandle& robot);

/// The clamps of the robot's current reproduction, or nothing when it does not count them.
/// Throws mimic::Error naming the robot if it reports an error.
std::optional<JointClamps> robot_clamps(const RobotHandle& robot);

/// "elbow held at a position limit in 12 steps, ..." (empty: no clamp).
std::string describe_clamps(const JointClamps& clamps, const RobotJoints& joints);

/// A table of the joints and frames for `mimic describe`.
std::string describe_robot_joints(const RobotJoints& joints);

/// The robot's kinematics called through its table (main thread; these allocate). Each call
/// throws mimic::Error naming the robot and the call when the plugin reports an error.
class RobotKinematicsView {
 public:
  /// Throws if the robot offers no mimic.robot.kinematics/1.
  explicit RobotKinematicsView(const RobotHandle& robot);

  int dof() const { return dof_; }
  /// The pose of `frame` at joint positions q: position (m) and unit quaternion.
  Eigen::Vector3d position(const Eigen::VectorXd& q, int frame) const;
  Eigen::Vector4d orientation(const Eigen::VectorXd& q, int frame) const;  ///< w, x, y, z
  /// The frame's 6 x dof Jacobian [v; ω] at q.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q, int frame) const;
  /// Joint positions putting `frame` at (position, orientation w x y z; all zero: position
  /// only), from `seed`; result says how well.
  Eigen::VectorXd inverse(int frame, const Eigen::Vector3d& position,
                          const Eigen::Vector4d& orientation, const Eigen::VectorXd& seed,
                          mimic_ik_result& result) const;
  /// Where the robot's joints are now.
  Eigen::VectorXd joint_positions() const;

 private:
  mimic_pose pose(const Eigen::VectorXd& q, int frame) const;
  const RobotHandle& robot_;
  const mimic_robot_kinematics* table_;
  void* self_;
  int dof_;
};

}  // namespace mimic
