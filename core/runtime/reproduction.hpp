// The reproduction loop (architecture.md, "the shape"): every Δt,
//   robot.read_state -> encoder.step -> controller.step (+ perturbation force,
//   Sec. III-C) -> robot.apply (integrates over Δt).
// Everything the loop records is preallocated before the first step; the
// step itself allocates nothing.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "core/runtime/handles.hpp"

namespace mimic {

struct PerturbationSpec {
  double sigma = 0.0;  ///< spread σ of the force; 0 = none
  int keypoints = 4;
  uint64_t seed = 1;  ///< attempt a (0-based) uses seed + a
};

struct ReproductionStart {
  Eigen::VectorXd position;
  Eigen::VectorXd velocity;  ///< empty = at rest
  int demo = -1;             ///< 0-based demonstration it was taken from, -1 for an explicit start
};

struct ReproductionOptions {
  double dt = 0.003;
  int64_t steps = 0;
  std::vector<ReproductionStart> starts;
  PerturbationSpec perturbation;
  int max_weights = 64;  ///< how many activation weights h_i to record per step
  /// The demonstrations' mean duration and median sample interval (s), given to a controller
  /// whose gains follow them (mimic.controller.time_scale/1) before the first reset; 0: not
  /// known (such a controller then refuses to reset).
  double duration = 0.0;
  double sample_interval = 0.0;
  /// [reproduction] at_robot_limit = "stop": an attempt stops at the first step the robot held a
  /// joint at a limit (robots that count their clamps; the others are never stopped for it).
  bool stop_at_robot_limit = false;
};

/// The steps of one attempt that held each joint at a limit (mimic.robot.kinematics/1, ABI 2.1).
struct JointClamps {
  std::vector<int64_t> position, velocity, effort;  ///< per joint
  bool any() const;
};

/// One reproduction attempt, T = steps samples (sample k is the state before step k).
struct Attempt {
  ReproductionStart start;
  Eigen::VectorXd t;                ///< T
  Eigen::MatrixXd position;         ///< D x T
  Eigen::MatrixXd velocity;         ///< D x T
  Eigen::MatrixXd target_position;  ///< D x T, x̂ (NaN where the encoder gave none)
  Eigen::MatrixXd target_velocity;  ///< D x T, ẋ̂
  Eigen::VectorXd kp;               ///< T, κP used by the controller (NaN if not meaningful)
  Eigen::VectorXd log_likelihood;   ///< T, L(x) (NaN where the encoder gave none)
  Eigen::MatrixXd weights;          ///< num_weights x T, activation weights h_i
  /// dof x T, the robot's joint angles (mimic.robot.kinematics/1); empty if it offers none.
  Eigen::MatrixXd joints;
  std::optional<JointClamps> clamps;  ///< where the robot counts them
  double retrieval_seconds = 0.0;     ///< M5: mean time of encoder + controller step
  /// Why the attempt stopped before its last step ("" = it ran them all): a plugin's failed
  /// call, or a state, target or command that is not finite, naming the plugin and the step.
  /// The records then hold the steps done before it.
  std::string failure;
};

/// Runs every start. A plugin call that fails or a value that is not finite stops that attempt
/// (Attempt::failure) and the next one runs. Throws mimic::Error for a start a plugin refuses
/// in reset, and when the user stops the run (Ctrl-C).
std::vector<Attempt> reproduce(EncoderHandle& encoder, ControllerHandle& controller,
                               RobotHandle& robot, const ReproductionOptions& options);

}  // namespace mimic
