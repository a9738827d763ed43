// The robot's joints over a run, where it offers mimic.robot.kinematics/1: joints.csv (every
// attempt's joint angles) and plots/joints.png (each joint against its limits), so a
// reproduction learned in task space can be checked where the robot actually is.
#pragma once

#include <filesystem>
#include <vector>

#include "core/runtime/reproduction.hpp"
#include "core/runtime/robot_joints.hpp"

namespace mimic {

/// attempt, step, t, then one column per joint (named). Written atomically.
void write_joints_csv(const std::filesystem::path& path, const std::vector<Attempt>& attempts,
                      const RobotJoints& joints);

/// plots/joints.dat, .gp and .png: one panel per joint, every attempt's angle over time with
/// the joint's limits dashed. `title` heads the figure.
void write_joint_plots(const std::filesystem::path& run_dir, const std::vector<Attempt>& attempts,
                       const RobotJoints& joints, const std::string& title);

}  // namespace mimic
