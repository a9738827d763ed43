/* mimic C ABI: robot plugins.
 *
 * A robot integrates acceleration commands in the space the encoder works in
 * (the "command space": task space for point_mass, joint or Cartesian space
 * for the arms). Kinematics entries are optional (NULL when absent) and exist
 * for robots whose command space differs from their joint space.
 *
 * Life cycle: create -> reset -> (read_state | apply)* -> ... -> destroy.
 */
#ifndef MIMIC_ROBOT_H
#define MIMIC_ROBOT_H

#include "mimic/abi.h"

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

/* A caller-owned state buffer that read_state fills: position and velocity
 * each hold capacity doubles; dim is written by the plugin. */
typedef struct mimic_state_buffer {
  int32_t capacity;
  int32_t dim;
  double* position;
  double* velocity;
  double t;
} mimic_state_buffer;

typedef struct mimic_robot_api {
  uint32_t struct_size; /* sizeof(mimic_robot_api) as the plugin knows it */

  /* As mimic_encoder_api.create, for the pipeline's [robot] section. Not RT-safe. */
  mimic_status (*create)(const char* config_toml, void** self, mimic_error* err);

  /* Releases an instance; self may be NULL. Not RT-safe. */
  void (*destroy)(void* self);

  /* Fills info (caller-owned). Not RT-safe. */
  mimic_status (*info)(void* self, mimic_robot_info* info, mimic_error* err);

  /* Lower and upper limits of the command-space position, dim doubles each
   * (caller-owned; -inf/+inf where unbounded). Valid after reset. Not RT-safe. */
  mimic_status (*limits)(void* self, double* lower, double* upper, int32_t dim, mimic_error* err);

  /* Puts the robot at `start` (velocity NULL = at rest), time 0. Not RT-safe. */
  mimic_status (*reset)(void* self, const mimic_state* start, mimic_error* err);

  /* Copies the current state into out. RT-safe. */
  mimic_status (*read_state)(void* self, mimic_state_buffer* out, mimic_error* err);

  /* Applies an acceleration command (dim doubles, caller-owned) and integrates
   * over dt seconds. RT-safe. */
  mimic_status (*apply)(void* self, const double* acceleration, int32_t dim, double dt,
                        mimic_error* err);

  /* Optional (NULL when absent): forward kinematics q (dof) -> pose (dim),
   * Jacobian (dim x dof, column-major) and inverse kinematics pose -> q,
   * seeded with q. All buffers caller-owned. Not RT-safe unless the plugin
   * documents otherwise. */
  mimic_status (*forward_kinematics)(void* self, const double* q, double* pose, mimic_error* err);
  mimic_status (*jacobian)(void* self, const double* q, double* jacobian, mimic_error* err);
  mimic_status (*inverse_kinematics)(void* self, const double* pose, double* q, mimic_error* err);
} mimic_robot_api;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_ROBOT_H */
