/* mimic C ABI 2.0 extension "mimic.controller.gain_range/1": the stiffness κP and damping κV
 * a controller can actually reach at a control period Δt.
 *
 * The host's stability analysis of the extended model (Eq. 3) needs the gains the
 * controller will use; only the controller knows them (its configuration, and caps such as
 * adaptive_pd's deadbeat limit on κP). The rule lives in one place: the plugin.
 */
#ifndef MIMIC_EXT_GAIN_RANGE_H
#define MIMIC_EXT_GAIN_RANGE_H

#include "mimic/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MIMIC_EXT_CONTROLLER_GAIN_RANGE "mimic.controller.gain_range/1"

/* Filled by gain_range(); the caller sets struct_size. kp_min <= κP <= kp_max over every
 * step; kv likewise. A controller with a constant gain reports min = max. */
typedef struct mimic_gain_range {
  uint32_t struct_size; /* sizeof(mimic_gain_range), set by the caller */
  double kp_min;
  double kp_max;
  double kv_min;
  double kv_max;
} mimic_gain_range;

typedef struct mimic_controller_gain_range {
  uint32_t struct_size; /* sizeof(mimic_controller_gain_range) as the plugin knows it */

  /* [main] The gains the controller reaches at period dt (s) with its configuration. Does
   * not need reset first. MIMIC_E_ARGUMENT when dt is not positive or the configuration
   * cannot run at dt (the same check reset makes). */
  mimic_status (*gain_range)(void* self, double dt, mimic_gain_range* out, mimic_error* err);
} mimic_controller_gain_range;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_EXT_GAIN_RANGE_H */
