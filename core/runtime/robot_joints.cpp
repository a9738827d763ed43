#include "core/runtime/robot_joints.hpp"

#include <cmath>
#include <cstdio>

#include "core/common/error.hpp"
#include "mimic/ext/robot_kinematics.h"

namespace mimic {

std::optional<RobotJoints> robot_joints(const RobotHandle& robot) {
  const auto* k =
      static_cast<const mimic_robot_kinematics*>(robot.extension(MIMIC_EXT_ROBOT_KINEMATICS));
  if (k == nullptr) return std::nullopt;
  if (k->struct_size < sizeof(mimic_robot_kinematics))
    throw Error("robot '" + robot.id() +
                "': " MIMIC_EXT_ROBOT_KINEMATICS " table is smaller than this host's");
  void* self = const_cast<void*>(robot.instance());
  RobotJoints out;
  const int dof = k->num_joints(self);
  for (int j = 0; j < dof; ++j) {
    mimic_joint joint{};
    joint.struct_size = sizeof joint;
    mimic_error err{};
    robot.check(k->joint(self, j, &joint, &err), err, "joint");
    out.joints.push_back({joint.name ? joint.name : "joint " + std::to_string(j + 1),
                          joint.position_min, joint.position_max, joint.velocity_max,
                          joint.effort_max});
  }
  const int frames = k->num_frames(self);
  for (int f = 0; f < frames; ++f) {
    const char* name = k->frame_name(self, f);
    out.frames.push_back(name ? name : "frame " + std::to_string(f + 1));
  }
  return out;
}

std::string describe_robot_joints(const RobotJoints& r) {
  std::string s = "joints (" + std::to_string(r.joints.size()) +
                  ", the order of a joint-space state; angles in rad, velocities in rad/s, "
                  "efforts in N m):\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %3s  %-20s %12s %12s %10s %10s\n", "#", "name", "min", "max",
                "velocity", "effort");
  s += line;
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const RobotJoint& J = r.joints[j];
    std::snprintf(line, sizeof line, "  %3zu  %-20s %12.7g %12.7g %10.4g %10.4g\n", j + 1,
                  J.name.c_str(), J.position_min, J.position_max, J.velocity_max, J.effort_max);
    s += line;
  }
  s += "frames:";
  for (const auto& f : r.frames) s += " " + f;
  return s + "\n";
}

}  // namespace mimic
