/* mimic C ABI 2.0 extension "mimic.encoder.state_space/1": the model as a mixture of
 * linear dynamical systems (Sec. II-A, Eq. 2, Appendix A).
 *
 * An encoder whose dynamics are ẋ = Σ_i h_i(x) (A_i x + b_i), with h_i the weights of the
 * states' position marginals, offers this extension. The host then draws the vector field,
 * and analyses the stability of every state for the basic model (Eq. 2) and, with the
 * controller's gains (ext/gain_range.h), for the extended model (Eq. 3), without knowing
 * anything of the encoder. How the encoder forms its position target is part of the answer:
 * each state gives an affine target x̂ = P x + Q ẋ + r, so the host never re-implements a
 * plugin's readings.
 *
 * Reach it with get_extension(self, MIMIC_EXT_ENCODER_STATE_SPACE) after fit or load.
 */
#ifndef MIMIC_EXT_STATE_SPACE_H
#define MIMIC_EXT_STATE_SPACE_H

#include "mimic/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MIMIC_EXT_ENCODER_STATE_SPACE "mimic.encoder.state_space/1"

/* One state, filled by state(). The caller sets struct_size and dim (the model's D) and owns
 * every buffer; a NULL buffer is not written.
 *   mean:       2D doubles, [μ^x; μ^ẋ] of the state's Gaussian
 *   covariance: 2D x 2D doubles, column-major, over [x; ẋ]
 *   A, b:       D x D (column-major) and D: the state's system ẋ = A x + b (Eq. 2)
 *   P, Q, r:    D x D, D x D and D: the position target this state gives, x̂ = P x + Q ẋ + r */
typedef struct mimic_linear_state {
  uint32_t struct_size; /* sizeof(mimic_linear_state), set by the caller */
  int32_t dim;
  double weight; /* prior π_i */
  double* mean;
  double* covariance;
  double* A;
  double* b;
  double* P;
  double* Q;
  double* r;
} mimic_linear_state;

typedef struct mimic_encoder_state_space {
  uint32_t struct_size; /* sizeof(mimic_encoder_state_space) as the plugin knows it */

  /* [main] The number of states K (>= 1). */
  int32_t (*num_states)(void* self);

  /* [main] Fills state `index` (0 <= index < K). */
  mimic_status (*state)(void* self, int32_t index, mimic_linear_state* out, mimic_error* err);

  /* [main] The model's autonomous dynamics at a point: velocity = f(x) (D doubles each,
   * caller-owned), the mixture of the states' systems weighted by their position
   * marginals, as drawn in the field plot. */
  mimic_status (*velocity)(void* self, const double* x, int32_t dim, double* velocity,
                           mimic_error* err);
} mimic_encoder_state_space;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_EXT_STATE_SPACE_H */
