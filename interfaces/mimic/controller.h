/* mimic C ABI 2.0: controller plugins.
 *
 * A controller turns the robot's state and the encoder's target into an acceleration
 * command ẍ, e.g. Eq. (3) of Calinon et al.:
 *   ẍ = (ẋ̂ - ẋ) κV + (x̂ - x) κP(x).
 *
 * Life cycle: create (plugin.h) -> reset -> step* -> (reset -> step*)* -> destroy.
 */
#ifndef MIMIC_CONTROLLER_H
#define MIMIC_CONTROLLER_H

#include "mimic/abi.h"
#include "mimic/encoder.h"
#include "mimic/plugin.h"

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

  /* [main] Releases an instance; self may be NULL. */
  void (*destroy)(void* self);

  /* [any] The extension `id` of this instance ("mimic.controller.gain_range/1"), or NULL. */
  const void* (*get_extension)(void* self, const char* id);

  /* [main] The instance's capabilities: above all what it requires of the encoder's target
   * with its configuration (MIMIC_CAP_* bits). */
  mimic_status (*capabilities)(void* self, mimic_capability_set* out, mimic_error* err);

  /* [main] Prepares for a reproduction of dimension dim with period dt (s). */
  mimic_status (*reset)(void* self, int32_t dim, double dt, mimic_error* err);

  /* [rt] One control step. now: position and velocity required; target: as the encoder
   * filled it (check target->valid). */
  mimic_status (*step)(void* self, const mimic_state* now, const mimic_target* target, double dt,
                       mimic_command* out, mimic_error* err);
} mimic_controller_api;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_CONTROLLER_H */
