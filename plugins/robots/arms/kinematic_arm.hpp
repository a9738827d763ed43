// The kinematic backend of the robot arms (issue 12): a URDF robot (core/kinematics) whose
// joints integrate the commands, clamped to their position and velocity limits.
//
// Joint space (space = "joint"): the state is (q, q̇) of every joint, the command q̈:
//   q̇ <- clamp(q̇ + q̈ Δt, ±v_max),  q <- clamp(q + q̇ Δt, [q_min, q_max])
// (semi-implicit Euler as point_mass, footnote 4), a joint stopped at a limit losing the
// velocity that pushes it out.
//
// Task space (space = "task"): the state is y = [p; v] of the frame (v the three-component
// quaternion of core/math/orientation.hpp, with orientation = true) and ẏ, the command ÿ.
// The robot resolves the velocity the command asks for, ẏ_d = ẏ + ÿ Δt, into joint velocities
// by damped least squares with a null-space term (Sec. V; damped_least_squares.hpp), at the
// posture q' = q + q̇ Δt where the step ends and its rate is measured:
//   twist_d = [ṗ_d; E(q')⁻¹ v̇_d],   q̇ = J(q')# twist_d + (I - J# J) q̇₀,
// clamps and integrates them as in joint space, and reports the state its forward kinematics
// gives (ẏ = [J_v q̇; E(q) J_ω q̇]): near a singularity or a limit the frame lags the command
// rather than the joints running away.
//
// With backend = "mujoco" the step is simulated instead (mujoco_simulation.hpp): the joint
// velocity the command asks for, clamped to the velocity limits, becomes the acceleration
// q̈_d = (q̇_d - q̇) / Δt that computed-torque control tracks in MuJoCo.
//
// Every clamp is counted per joint over a reproduction and read by the host (clamp_counts, ABI
// 2.1), which reports them per attempt in the run's log and metrics. Nothing in read_state, apply
// or the [rt] kinematics allocates.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "arm_settings.hpp"
#include "core/kinematics/damped_least_squares.hpp"
#include "core/kinematics/robot_description.hpp"
#include "core/sdk/robot.hpp"
#include "mujoco_simulation.hpp"

namespace mimic::arms {

/// What makes one robot: its id, its shipped description and its named frames.
struct ArmSpec {
  const char* id;
  const char* urdf;                 ///< the shipped URDF text
  const char* urdf_source;          ///< where that text comes from, for messages
  const char* base;                 ///< the base frame of every chain
  std::vector<std::string> frames;  ///< named frames; the first is the end effector
};

class KinematicArm : public sdk::Robot, public sdk::RobotKinematics {
 public:
  KinematicArm(const ArmSpec& spec, const sdk::Config& config);
  ~KinematicArm() override;

  // sdk::Robot
  mimic_robot_info info() const override;
  void limits(double* lower, double* upper, int dim) const override;
  void reset(const mimic_state& start) override;
  mimic_status read_state(mimic_state_buffer& out, mimic_error* err) const noexcept override;
  mimic_status apply(const double* acceleration, int dim, double dt,
                     mimic_error* err) noexcept override;

  // sdk::RobotKinematics
  int num_joints() const noexcept override { return dof_; }
  mimic_joint joint(int index) const override;
  int num_frames() const noexcept override { return static_cast<int>(frames_.size()); }
  const char* frame_name(int index) const noexcept override;
  mimic_status forward_kinematics(const double* q, int frame, mimic_pose& out,
                                  mimic_error* err) noexcept override;
  mimic_status jacobian(const double* q, int frame, double* jacobian,
                        mimic_error* err) noexcept override;
  mimic_ik_result inverse_kinematics(int frame, const mimic_pose& target, const double* seed,
                                     double* q) override;
  mimic_status joint_state(double* q, double* qd, mimic_error* err) const noexcept override;
  mimic_status task_state(int frame, mimic_pose& pose, double* twist,
                          mimic_error* err) noexcept override;
  uint32_t command_modes() const noexcept override;
  void set_command_mode(uint32_t mode, int frame) override;
  uint32_t command_mode(int& frame) const noexcept override;
  int frame_parent(int index) const noexcept override;
  void clamp_counts(int64_t* position, int64_t* velocity, int64_t* effort) const override;

 private:
  struct Frame {
    std::string name;
    kinematics::KinematicChain chain;
    Eigen::VectorXd rest;          ///< the rest posture of the chain's joints
    Eigen::VectorXd lower, upper;  ///< the chain's joint limits
    Eigen::VectorXd q;             ///< the chain's joints, scratch
    kinematics::Jacobian J;        ///< 6 x chain joints, scratch
    int parent = -1;               ///< the frame it hangs from (-1: the base), for the stick figure
  };

  int task_dim() const noexcept { return settings_.orientation ? 6 : 3; }
  int dim() const noexcept { return mode_ == MIMIC_COMMAND_TASK_ACCELERATION ? task_dim() : dof_; }
  void gather(Frame& f, const Eigen::Ref<const Eigen::VectorXd>& q) const noexcept;
  int frame_index(const std::string& name) const;
  void update_task_state() noexcept;  ///< y, ẏ of the commanded frame from q, q̇
  /// The chain's joint velocities (into qd_chain_) that give the commanded frame the task rate
  /// `rate` (task_dim values: ṗ, and v̇ with orientation) at the chain posture in f.q:
  /// twist = [ṗ; E⁻¹ v̇] resolved by DLS, with the null-space term qd0 (nullptr: none).
  /// False if the Jacobian is not finite. No allocation.
  bool resolve_rate(Frame& f, const double* rate, const Eigen::VectorXd* qd0) noexcept;
  /// resolution = "acceleration": q̈ = J#(ẍ - J̇ q̇) + (I - J# J) q̈₀ at the chain posture in
  /// f.q (ẍ: the command a, with ω̇ = E⁻¹(v̈ - Ė ω) for orientation; q̈₀ = g (q̇₀ - q̇)), and
  /// the chain's q̇ + q̈ Δt into qd_chain_. False if the Jacobian is not finite. No allocation.
  bool resolve_acceleration(Frame& f, const double* a, const Eigen::VectorXd* qd0,
                            double dt) noexcept;
  void clear_clamps() noexcept;  ///< a new reproduction's counts start at 0

  const ArmSpec& spec_;
  ArmSettings settings_;
  std::unique_ptr<kinematics::RobotDescription> robot_;
  int dof_ = 0;
  Eigen::VectorXd lower_, upper_, velocity_max_, rest_;
  std::vector<Frame> frames_;
  uint32_t mode_ = MIMIC_COMMAND_JOINT_ACCELERATION;
  int task_frame_ = 0;
  bool started_ = false;
  bool said_ignored_ = false;  ///< the warning about task-space keys in joint space, once

  // The state.
  Eigen::VectorXd q_, qd_;
  Eigen::VectorXd y_, yd_;  ///< task space: [p; v] and its rate
  double t_ = 0;

  // Scratch of apply() in task space.
  std::unique_ptr<kinematics::DampedLeastSquares> dls_;
  Eigen::MatrixXd J_task_;                               ///< task_dim x chain joints
  Eigen::VectorXd rate_, twist_, qd_chain_, qd0_chain_;  ///< ẏ_d, its twist, q̇ and q̇₀ (chain)
  Eigen::VectorXd qd_cur_chain_, qdd_chain_, qdd0_chain_;  ///< acceleration level: q̇, q̈, q̈₀
  Eigen::VectorXd q_pred_;  ///< q + q̇ Δt, where the step's rate is measured

  // The joint velocity a step asks for, and the acceleration that gives it (mujoco).
  Eigen::VectorXd qd_next_, qdd_;
  std::unique_ptr<MujocoSimulation> simulation_;  ///< backend = "mujoco"

  // Clamps of the current reproduction, per joint.
  std::vector<int64_t> position_clamps_, velocity_clamps_, effort_clamps_;
};

}  // namespace mimic::arms
