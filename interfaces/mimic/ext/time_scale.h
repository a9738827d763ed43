/* mimic C ABI 2.0 extension "mimic.controller.time_scale/1": the time scale of the motion to
 * reproduce, from the demonstrations, for a controller whose gains follow it.
 *
 * The paper fixes κP_max = 2000 for VITE motions of 0.6 s at Δt = 0.003 s (Sec. II-B); the same
 * number is 5 times stiffer, relative to the motion, for a 3 s handwriting stroke. A controller
 * that scales its gains with the motion (adaptive_pd's kp_max = "auto") needs the
 * demonstrations' duration, which only the host knows (a controller never sees the data).
 */
#ifndef MIMIC_EXT_TIME_SCALE_H
#define MIMIC_EXT_TIME_SCALE_H

#include "mimic/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MIMIC_EXT_CONTROLLER_TIME_SCALE "mimic.controller.time_scale/1"

typedef struct mimic_time_scale {
  uint32_t struct_size;   /* sizeof(mimic_time_scale), set by the caller */
  double duration;        /* the demonstrations' mean duration T (s), > 0 */
  double sample_interval; /* their median sample interval (s), > 0 */
} mimic_time_scale;

typedef struct mimic_controller_time_scale {
  uint32_t struct_size; /* sizeof(mimic_controller_time_scale) as the plugin knows it */

  /* [main] The time scale of the motion the next resets reproduce. A host calls it once the
   * demonstrations are read, before gain_range and the first reset, and again when they
   * change. `scale` is the host's, read during the call only. MIMIC_E_ARGUMENT for a
   * non-positive duration or interval. */
  mimic_status (*set_time_scale)(void* self, const mimic_time_scale* scale, mimic_error* err);
} mimic_controller_time_scale;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_EXT_TIME_SCALE_H */
