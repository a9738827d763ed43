// Demonstrations in robot terms (issue 12, item 5): joint angles, or a frame's pose, turned into
// the space the robot is commanded in, through the robot's own kinematics
// (mimic.robot.kinematics/1), so that a skill shown in joint space can be learned in task
// space and the reverse (Sec. V: the paper learns the hand's path and maps it to the joints).
//
//   joint data, joint robot: the columns put in the robot's joint order;
//   joint data, task robot:  y = [p(q); v(q)] of the commanded frame (v the three-component
//                            quaternion of core/math/orientation.hpp, when the robot commands
//                            orientation too), ẏ = [J_v q̇; E(q) J_ω q̇] (its Jacobian);
//   task data,  task robot:  the same frame's x, y, z (and v of qw, qx, qy, qz), ẏ by central
//                            differences;
//   task data,  joint robot: q by the robot's inverse kinematics, sample by sample, each from
//                            the previous sample's solution (the first from the robot's
//                            posture), q̇ by central differences; a sample the robot cannot
//                            reach is an error naming it and the residual.
#pragma once

#include <string>
#include <vector>

#include "core/runtime/handles.hpp"
#include "core/runtime/pipeline_settings.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// The demonstrations of [data] `data` (space joint or task; plain ones are returned as they
/// are) in the robot's command space. `columns`: the names of the data's position columns
/// (empty: the robot's joint order for joint data, x, y, z for task data); `where` names the
/// pipeline's [data] section in errors. Throws mimic::Error on data that do not fit the robot.
DemoSet in_robot_terms(DemoSet demos, const std::vector<std::string>& columns,
                       const DataSettings& data, RobotHandle& robot, const std::string& where);

}  // namespace mimic
