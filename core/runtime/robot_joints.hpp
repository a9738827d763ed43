// The host's reading of a robot's mimic.robot.kinematics/1 (ext/robot_kinematics.h): its joints
// with their limits and its named frames, for `mimic describe`, the joints' record of a
// reproduction (joints.csv) and the joints-against-limits plot.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/runtime/handles.hpp"

namespace mimic {

struct RobotJoint {
  std::string name;
  double position_min, position_max;  ///< rad or m; -inf / +inf where unbounded
  double velocity_max, effort_max;    ///< +inf where unbounded
};

struct RobotJoints {
  std::vector<RobotJoint> joints;
  std::vector<std::string> frames;
};

/// The robot's joints and frames, or nothing when it offers no kinematics. Throws mimic::Error
/// naming the robot if the extension answers badly.
std::optional<RobotJoints> robot_joints(const RobotHandle& robot);

/// A table of the joints and frames for `mimic describe`.
std::string describe_robot_joints(const RobotJoints& joints);

}  // namespace mimic
