// Parameters of the robot arms `icub`, `wam` and `hoap3` (`mimic describe wam`): one table for
// the three, so that each default holds for every robot ("" picks the robot's own value).
#pragma once

#include <string>
#include <vector>

#include "core/params/param_table.hpp"

namespace mimic::arms {

enum class Backend { kinematic, mujoco };
enum class Space { joint, task };
/// The null-space task of task-space control (Sec. V): toward the rest posture, away from the
/// joint limits, or none.
enum class NullSpace { rest_posture, joint_limits, none };
/// How task-space commands become joint motion: at velocity or at acceleration level.
enum class Resolution { velocity, acceleration };

struct ArmSettings {
  std::string urdf;  ///< "" = the robot's shipped description (configs/robots, embedded)
  Backend backend{};
  Space space{};
  std::string frame;  ///< task space: the commanded frame; "" = the robot's end effector
  bool orientation{};
  Resolution resolution{};
  std::vector<double> rest_posture;  ///< one per joint; empty = the middle of every range
  NullSpace null_space{};
  double null_space_gain{};
  double max_damping{};
  double singular_region{};
};

const ParamTable<ArmSettings>& table();

}  // namespace mimic::arms
