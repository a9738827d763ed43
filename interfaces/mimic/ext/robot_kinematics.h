/* mimic C ABI 2.0 extension "mimic.robot.kinematics/1": joints, limits, named frames,
 * kinematics and command modes of a robot, in ros2_control's vocabulary (joints with names and
 * limits, state and command interfaces per mode, named frames).
 *
 * Conventions: joint positions in rad (revolute) or m (prismatic); a pose is a position (m) and
 * a unit quaternion (w, x, y, z) of the frame in the robot's base frame; a Jacobian is 6 x dof,
 * column-major, rows 0-2 the linear and 3-5 the angular velocity of the frame in the base
 * frame, for the joint velocities. Every array is caller-owned and passed with its size; a
 * size that does not match is MIMIC_E_ARGUMENT, never a write past the end.
 */
#ifndef MIMIC_EXT_ROBOT_KINEMATICS_H
#define MIMIC_EXT_ROBOT_KINEMATICS_H

#include "mimic/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MIMIC_EXT_ROBOT_KINEMATICS "mimic.robot.kinematics/1"

/* One joint, filled by joint(). name is the plugin's, valid until destroy. Unbounded limits
 * are -inf / +inf (positions) or +inf (velocity, effort). */
typedef struct mimic_joint {
  uint32_t struct_size; /* sizeof(mimic_joint), set by the caller */
  const char* name;
  double position_min, position_max; /* rad or m */
  double velocity_max;               /* rad/s or m/s */
  double effort_max;                 /* N m or N */
} mimic_joint;

/* A frame's pose in the base frame. */
typedef struct mimic_pose {
  uint32_t struct_size; /* sizeof(mimic_pose), set by the caller */
  double position[3];
  double orientation[4]; /* unit quaternion w, x, y, z */
} mimic_pose;

/* What inverse_kinematics achieved, filled alongside q. */
#define MIMIC_IK_CONVERGED 0    /* within the plugin's tolerance */
#define MIMIC_IK_UNREACHABLE 1  /* outside the workspace: q is the closest the solver found */
#define MIMIC_IK_JOINT_LIMITS 2 /* reachable only past a joint limit: q is clamped */
#define MIMIC_IK_MAX_ITERATIONS 3
typedef struct mimic_ik_result {
  uint32_t struct_size; /* sizeof(mimic_ik_result), set by the caller */
  int32_t status;       /* MIMIC_IK_* */
  int32_t iterations;
  double position_residual;    /* m, ||p(q) - p_target|| */
  double orientation_residual; /* rad, angle between the orientations */
} mimic_ik_result;

/* Command modes: what apply()'s vector means and what read_state() reports (robot.h). */
#define MIMIC_COMMAND_JOINT_POSITION 0x1u
#define MIMIC_COMMAND_JOINT_VELOCITY 0x2u
#define MIMIC_COMMAND_JOINT_ACCELERATION 0x4u
#define MIMIC_COMMAND_TASK_ACCELERATION \
  0x8u /* of one named frame, position (3) + orientation (3) */

typedef struct mimic_robot_kinematics {
  uint32_t struct_size; /* sizeof(mimic_robot_kinematics) as the plugin knows it */

  /* [any] dof, the number of joints. */
  int32_t (*num_joints)(void* self);
  /* [main] Joint `index` (0 <= index < dof). */
  mimic_status (*joint)(void* self, int32_t index, mimic_joint* out, mimic_error* err);

  /* [any] The named frames (end effectors, tool, bases): their count, and the name of frame
   * `index` (plugin-owned, valid until destroy; NULL out of range). */
  int32_t (*num_frames)(void* self);
  const char* (*frame_name)(void* self, int32_t index);

  /* [rt] Forward kinematics of frame `frame` at joint positions q (dof doubles). */
  mimic_status (*forward_kinematics)(void* self, const double* q, int32_t dof, int32_t frame,
                                     mimic_pose* out, mimic_error* err);
  /* [rt] The frame's Jacobian at q into jacobian (rows x cols doubles, column-major; rows = 6,
   * cols = dof). */
  mimic_status (*jacobian)(void* self, const double* q, int32_t dof, int32_t frame,
                           double* jacobian, int32_t rows, int32_t cols, mimic_error* err);
  /* [main] Joint positions q (dof doubles) that put frame `frame` at `target`, starting from
   * seed (dof doubles; may alias q). An orientation of (0, 0, 0, 0) asks for the position
   * alone. Returns MIMIC_OK with result->status saying how well it did; an error status only
   * for bad arguments. */
  mimic_status (*inverse_kinematics)(void* self, int32_t frame, const mimic_pose* target,
                                     const double* seed, double* q, int32_t dof,
                                     mimic_ik_result* result, mimic_error* err);

  /* [rt] The robot's state in joint space: q, q̇ (dof doubles each; q̇ may be NULL). */
  mimic_status (*joint_state)(void* self, double* q, double* qd, int32_t dof, mimic_error* err);
  /* [rt] The state of frame `frame` in task space: its pose and its twist (6 doubles: linear,
   * angular; may be NULL). */
  mimic_status (*task_state)(void* self, int32_t frame, mimic_pose* pose, double* twist,
                             mimic_error* err);

  /* [any] The MIMIC_COMMAND_* modes the robot accepts, as bits. */
  uint32_t (*command_modes)(void* self);
  /* [main] Selects the mode of the next reproduction (one bit), and for a task-space mode the
   * frame it commands; robot.h's dim becomes dof (joint modes) or 6 (task space; 3 for a robot
   * configured to command the position alone). Call before reset. */
  mimic_status (*set_command_mode)(void* self, uint32_t mode, int32_t frame, mimic_error* err);

  /* ABI 2.1: a host reads the members below only when struct_size covers them and they are
   * not NULL (a 2.0 plugin's table ends at set_command_mode). */

  /* [any] The mode of the next reproduction (one MIMIC_COMMAND_* bit), and into *frame (when
   * not NULL) the frame it commands in a task-space mode, -1 in a joint mode: what a host
   * converts demonstrations to (joint angles, or that frame's pose). */
  uint32_t (*command_mode)(void* self, int32_t* frame);
  /* [any] The frame `index` hangs from in the kinematic tree, for drawing the robot as a stick
   * figure: another frame's index, or -1 for the base (whose origin is (0, 0, 0)); -2 out of
   * range. A robot lists, besides its end effectors, a frame at each joint for this. */
  int32_t (*frame_parent)(void* self, int32_t index);
  /* [main] How many steps of the current reproduction (since the last reset) held each joint
   * at a limit: its position range, its velocity bound, its effort bound (dof values each into
   * caller-owned arrays; any may be NULL). A host reports them per attempt, naming the joints. */
  mimic_status (*clamp_counts)(void* self, int64_t* position, int64_t* velocity, int64_t* effort,
                               int32_t dof, mimic_error* err);
} mimic_robot_kinematics;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_EXT_ROBOT_KINEMATICS_H */
