/* mimic C ABI 2.0 extension "mimic.encoder.score/1": the log-likelihood of a whole
 * trajectory under the model, for recognition (which of several learned gestures a new
 * recording is).
 *
 * HMM encoders answer with the forward algorithm, log p(O | λ) over the observations
 * [x; ẋ]. Other encoders offer the extension only where a likelihood of a whole trajectory
 * is defined by their model, and document what they compute; an encoder without one returns
 * NULL from get_extension.
 */
#ifndef MIMIC_EXT_SCORE_H
#define MIMIC_EXT_SCORE_H

#include "mimic/abi.h"
#include "mimic/encoder.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MIMIC_EXT_ENCODER_SCORE "mimic.encoder.score/1"

/* Filled by score(); the caller sets struct_size. */
typedef struct mimic_score {
  uint32_t struct_size;  /* sizeof(mimic_score), set by the caller */
  double log_likelihood; /* log p(trajectory | model), natural log */
  int64_t samples;       /* how many samples it is over (log_likelihood / samples compares
                            trajectories of different lengths) */
} mimic_score;

typedef struct mimic_encoder_score {
  uint32_t struct_size; /* sizeof(mimic_encoder_score) as the plugin knows it */

  /* [main] Scores one trajectory of the model's dimension `dim` (a mimic_demo: t, position
   * and velocity, sample-major, caller-owned). MIMIC_E_ARGUMENT on another dimension, an
   * empty or non-finite trajectory. */
  mimic_status (*score)(void* self, const mimic_demo* trajectory, int32_t dim, mimic_score* out,
                        mimic_error* err);
} mimic_encoder_score;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_EXT_SCORE_H */
