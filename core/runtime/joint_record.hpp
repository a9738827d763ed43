// The robot's joints over a run, where it offers mimic.robot.kinematics/1: plots/joints.png
// (each joint against its limits, from the attempts' kept samples), so a reproduction learned
// in task space can be checked where the robot actually is. joints.csv, every step, is written
// as the loop runs (step_files.hpp).
#pragma once

#include <filesystem>
#include <vector>

#include "core/runtime/reproduction.hpp"
#include "core/runtime/robot_joints.hpp"

namespace mimic {

/// plots/joints.dat, .gp and .png: one panel per joint, every attempt's angle over time with
/// the joint's limits dashed. `title` heads the figure.
void write_joint_plots(const std::filesystem::path& run_dir, const std::vector<Attempt>& attempts,
                       const RobotJoints& joints, const std::string& title);

}  // namespace mimic
