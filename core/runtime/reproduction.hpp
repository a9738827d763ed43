// The reproduction loop (architecture.md, "the shape"): every Δt,
//   robot.read_state -> encoder.step -> controller.step (+ perturbation force,
//   Sec. III-C) -> robot.apply (integrates over Δt).
// Everything the loop records is preallocated before the first step; the
// step itself allocates nothing. Memory does not grow with the steps: every whole step goes to
// a StepStream as it runs (the host writes reproductions.csv and joints.csv from it), and each
// attempt keeps at most `kept_samples` evenly spaced samples for the metrics and plots.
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
  bool held_out = false;     ///< demo indexes the held-out demonstrations ([data] test)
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
  /// [reproduction] kept_samples: samples of each attempt kept in memory (Attempt's records).
  /// Every step when steps <= kept_samples, else every stride-th, stride = ⌈steps /
  /// kept_samples⌉, so the memory an attempt holds is bounded whatever the steps.
  int64_t kept_samples = 65536;
};

/// The stride at which an attempt of `steps` steps keeps its samples (>= 1).
int64_t kept_stride(int64_t steps, int64_t kept_samples);

/// One whole step of an attempt, as the loop ran it: the state before the step and what the
/// plugins made of it (valid during StepStream::record only).
struct StepRecord {
  std::size_t attempt = 0;  ///< 0-based
  int64_t step = 0;
  double t = 0.0;  ///< step · Δt
  int dim = 0;
  const double* position = nullptr;  ///< dim
  const double* velocity = nullptr;  ///< dim
  double kp = 0.0;                   ///< κP (NaN if not meaningful)
  double log_likelihood = 0.0;       ///< L(x) (NaN where the encoder gave none)
  int dof = 0;                       ///< 0 where the robot tells no joints
  const double* joints = nullptr;    ///< dof joint angles (NaN where the robot did not answer)
};

/// Receives every whole step of every attempt as the loop runs it (in order), so what a run
/// writes per step need not be held in memory. Called between the plugins' calls; a
/// mimic::Error it throws (a full disk) ends the reproduction.
class StepStream {
 public:
  virtual ~StepStream() = default;
  virtual void record(const StepRecord& step) = 0;
};

/// The steps of one attempt that held each joint at a limit (mimic.robot.kinematics/1, ABI 2.1).
struct JointClamps {
  std::vector<int64_t> position, velocity, effort;  ///< per joint
  bool any() const;
};

/// One reproduction attempt. Its records hold the kept samples: sample j is the state before
/// step j · stride (all steps when stride = 1).
struct Attempt {
  ReproductionStart start;
  int64_t steps = 0;                ///< whole steps run
  int64_t stride = 1;               ///< kept_stride(steps asked, kept_samples)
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

/// Runs every start, each whole step given to `stream` (when not null). A plugin call that fails or
/// a value that is not finite stops that attempt (Attempt::failure) and the next one runs. Throws
/// mimic::Error for a start a plugin refuses in reset, and when the user stops the run (Ctrl-C).
std::vector<Attempt> reproduce(EncoderHandle& encoder, ControllerHandle& controller,
                               RobotHandle& robot, const ReproductionOptions& options,
                               StepStream* stream = nullptr);

}  // namespace mimic
