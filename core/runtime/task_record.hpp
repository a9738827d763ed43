// The robot's frame in task space over a run, and its posture, from the joints each attempt
// recorded (robots with mimic.robot.kinematics/1): task.csv (the frame's path, whichever space
// the skill was learned in) and plots/task.png (the paths in three orthogonal projections and
// in 3-D, with the robot drawn as a stick figure of its kinematic tree at a few instants).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/runtime/reproduction.hpp"
#include "core/runtime/robot_joints.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// One posture drawn as sticks: each frame joined to the frame it hangs from (the base at 0).
struct Posture {
  double t = 0;
  std::vector<Eigen::Vector3d> from, to;
};

struct TaskPaths {
  std::string frame;                       ///< the frame drawn: the commanded one, or the first
  std::vector<Eigen::Matrix3Xd> demos;     ///< its path in each demonstration (may be empty)
  std::vector<Eigen::Matrix3Xd> attempts;  ///< in each attempt, from the recorded joints
  std::vector<Eigen::VectorXd> times;      ///< of each attempt
  std::vector<int64_t> strides;            ///< of each attempt: column k is step k · stride
  std::vector<Posture> postures;           ///< of the first attempt at a few instants
};

/// The paths of the frame the robot commands (its first frame, the end effector, in joint
/// space): the attempts' from their recorded joints by forward kinematics, the demonstrations'
/// from their joint angles (joint space) or as they are (task space: their first three rows),
/// and postures of the first attempt at its start, a third, two thirds and its end (when the
/// robot tells its tree). Throws mimic::Error if the robot's kinematics fail.
TaskPaths task_paths(const DemoSet& demos, const std::vector<Attempt>& attempts,
                     const RobotJoints& robot, const RobotKinematicsView& kinematics);

/// attempt, step, t, x, y, z (m, the frame's position in the base frame), at the attempts' kept
/// samples (every step unless [reproduction] kept_samples is below the steps). Written
/// atomically.
void write_task_csv(const std::filesystem::path& path, const TaskPaths& paths);

/// plots/task_*.dat, task.gp and task.png. `title` heads the figure.
void write_task_plots(const std::filesystem::path& run_dir, const TaskPaths& paths,
                      const std::string& title);

}  // namespace mimic
