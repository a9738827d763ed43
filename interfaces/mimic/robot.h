/* mimic C ABI 2.0: robot plugins.
 *
 * A robot integrates acceleration commands in the space the encoder works in (the "command
 * space": task space for point_mass, joint or Cartesian space for the arms). Joints, limits,
 * frames and kinematics are the extension mimic.robot.kinematics/1 (ext/robot_kinematics.h).
 *
 * Life cycle: create (plugin.h) -> reset -> (read_state | apply)* -> ... -> destroy.
 */
#ifndef MIMIC_ROBOT_H
#define MIMIC_ROBOT_H

#include "mimic/abi.h"
#include "mimic/plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Facts about a robot instance, filled by info().
 *   dim:  dimension of the command space (0 = takes it from the first reset)
 *   dof:  number of joints (equal to dim for a point mass) */
typedef struct mimic_robot_info {
  uint32_t struct_size; /* sizeof(mimic_robot_info), set by the caller */
  int32_t dim;
  int32_t dof;
} mimic_robot_info;

/* A caller-owned state buffer that read_state fills: position and velocity each hold
 * capacity doubles; dim and t are written by the plugin. */
typedef struct mimic_state_buffer {
  uint32_t struct_size; /* sizeof(mimic_state_buffer), set by the caller */
  int32_t capacity;
  int32_t dim;
  double* position;
  double* velocity;
  double t;
} mimic_state_buffer;

typedef struct mimic_robot_api {
  uint32_t struct_size; /* sizeof(mimic_robot_api) as the plugin knows it */

  /* [main] Releases an instance; self may be NULL. */
  void (*destroy)(void* self);

  /* [any] The extension `id` of this instance ("mimic.robot.kinematics/1"), or NULL. */
  const void* (*get_extension)(void* self, const char* id);

  /* [main] The instance's capabilities (MIMIC_CAP_* bits). */
  mimic_status (*capabilities)(void* self, mimic_capability_set* out, mimic_error* err);

  /* [main] Fills info (caller-owned). */
  mimic_status (*info)(void* self, mimic_robot_info* info, mimic_error* err);

  /* [main] Lower and upper limits of the command-space position, dim doubles each
   * (caller-owned; -inf/+inf where unbounded). Valid after reset. */
  mimic_status (*limits)(void* self, double* lower, double* upper, int32_t dim, mimic_error* err);

  /* [main] Puts the robot at `start` (velocity NULL = at rest), time 0. */
  mimic_status (*reset)(void* self, const mimic_state* start, mimic_error* err);

  /* [rt] Copies the current state into out. */
  mimic_status (*read_state)(void* self, mimic_state_buffer* out, mimic_error* err);

  /* [rt] Applies an acceleration command (dim doubles, caller-owned) and integrates over dt
   * seconds. */
  mimic_status (*apply)(void* self, const double* acceleration, int32_t dim, double dt,
                        mimic_error* err);
} mimic_robot_api;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_ROBOT_H */
