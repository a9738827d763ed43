/* mimic C ABI: controller plugins.
 *
 * A controller turns the robot's state and the encoder's target into an
 * acceleration command ẍ, e.g. Eq. (3) of Calinon et al.:
 *   ẍ = (ẋ̂ - ẋ) κV + (x̂ - x) κP(x).
 *
 * Life cycle: create -> reset -> step* -> (reset -> step*)* -> destroy.
 */
#ifndef MIMIC_CONTROLLER_H
#define MIMIC_CONTROLLER_H

#include "mimic/abi.h"
#include "mimic/encoder.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The output of one controller step. Caller-owned.
 *   acceleration: dim doubles, filled by the plugin
 *   kp, kv: the stiffness κP and damping κV the step used (NaN if not meaningful) */
typedef struct mimic_command {
  uint32_t struct_size; /* sizeof(mimic_command), set by the caller */
  int32_t dim;
  double* acceleration;
  double kp;
  double kv;
} mimic_command;

typedef struct mimic_controller_api {
  uint32_t struct_size; /* sizeof(mimic_controller_api) as the plugin knows it */

  /* As mimic_encoder_api.create, for the pipeline's [controller] section. Not RT-safe. */
  mimic_status (*create)(const char* config_toml, void** self, mimic_error* err);

  /* Releases an instance; self may be NULL. Not RT-safe. */
  void (*destroy)(void* self);

  /* Prepares for a reproduction of dimension dim with period dt (s). Not RT-safe. */
  mimic_status (*reset)(void* self, int32_t dim, double dt, mimic_error* err);

  /* One control step. now: position and velocity required; target: as the
   * encoder filled it (check target->valid). RT-safe: no allocation, no lock,
   * no I/O. */
  mimic_status (*step)(void* self, const mimic_state* now, const mimic_target* target, double dt,
                       mimic_command* out, mimic_error* err);
} mimic_controller_api;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_CONTROLLER_H */
