// The simulated backend of the robot arms (backend = "mujoco", issue 12): MuJoCo 2.2.2 loads the
// robot's URDF and simulates its rigid-body dynamics with gravity; a joint acceleration command
// q̈_d is tracked by computed-torque control,
//
//   τ = M(q) q̈_d + c(q, q̇) + g(q)     (MuJoCo's inverse dynamics, mj_inverse)
//
// clamped to each joint's effort limit (URDF <limit effort>), applied as generalised forces, and
// integrated by one mj_step over Δt (MuJoCo's semi-implicit Euler). Within the effort limits the
// simulated joints follow the command as the kinematic backend integrates it; beyond them the
// robot lags and every clamp is counted. Joint ranges are MuJoCo's limit constraints.
//
// Loading: the URDF is given to MuJoCo through its virtual file system with a <mujoco> compiler
// element added (balanceinertia, boundmass 1e-3 kg and boundinertia 1e-6 kg m² for the massless
// DH frames, fusestatic = "false" so that every named frame stays a body, inertiafromgeom =
// "false" so that the simple collision shapes add no mass); contacts are disabled (those shapes
// overlap at every joint). mj_step works in the
// mjData arena MuJoCo allocates once in mj_makeData: a step allocates nothing (tested).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace mimic::arms {

class MujocoSimulation {
 public:
  /// urdf: the description's text; origin names it in errors; joint_names: the robot's joint
  /// vector (mimic's order), each found by name in the model; frame_names: bodies to report.
  /// Throws mimic::Error with MuJoCo's own message when the model does not load.
  MujocoSimulation(const std::string& urdf, const std::string& origin,
                   const std::vector<std::string>& joint_names,
                   const std::vector<std::string>& frame_names, const Eigen::VectorXd& effort_max);
  ~MujocoSimulation() = default;
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

  /// Puts the simulation at (q, q̇), time 0.
  void reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) noexcept;
  /// [rt] One step of computed-torque control toward q̈_d over dt; the new state into q, qd.
  /// effort_clamps[j] counts the steps joint j's torque was clamped. No allocation.
  void step(const Eigen::VectorXd& qdd, double dt, Eigen::VectorXd& q, Eigen::VectorXd& qd,
            std::vector<int64_t>& effort_clamps) noexcept;
  /// The position of frame `frame` (an index into frame_names) at q, from MuJoCo's kinematics.
  Eigen::Vector3d frame_position(const Eigen::VectorXd& q, int frame);

 private:
  std::unique_ptr<mjModel, void (*)(mjModel*)> model_{nullptr, &mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> data_{nullptr, &mj_deleteData};
  std::vector<int> qpos_, dof_, bodies_;  ///< per joint: qpos and dof address; per frame: body id
  Eigen::VectorXd effort_max_, tau_;
};

}  // namespace mimic::arms
