/* mimic C ABI 2.0: encoder plugins.
 *
 * An encoder learns a model of the demonstrated dynamics (Sec. II of Calinon et al.) and,
 * at every control step, turns the current state into a target: the desired position x̂
 * and velocity ẋ̂, optionally their covariances, the current log-likelihood L(x) and the
 * bounds L_min, L_max of Eq. (4).
 *
 * Life cycle: create (plugin.h) -> (fit | load) -> reset -> step* -> (reset -> step*)* ->
 * destroy. save, inspect, info and the extensions may be called any time after fit or load.
 */
#ifndef MIMIC_ENCODER_H
#define MIMIC_ENCODER_H

#include "mimic/abi.h"
#include "mimic/plugin.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One demonstration of `length` samples of dimension `dim` (the set's). All arrays are
 * owned by the caller and valid for the duration of the call only.
 *   t:        length doubles, seconds, strictly increasing
 *   position: dim * length doubles, sample-major (sample k at position[k * dim])
 *   velocity: dim * length doubles, sample-major */
typedef struct mimic_demo {
  uint32_t struct_size; /* sizeof(mimic_demo), set by the caller */
  int64_t length;
  const double* t;
  const double* position;
  const double* velocity;
} mimic_demo;

/* A set of demonstrations, all of the same dimension. Demonstration m is at
 * (const char*)demos + m * demo_stride (use MIMIC_DEMO_AT), so that mimic_demo may grow. */
typedef struct mimic_demo_set {
  uint32_t struct_size; /* sizeof(mimic_demo_set), set by the caller */
  int32_t dim;
  int64_t count;
  int64_t demo_stride;     /* bytes from one mimic_demo to the next, >= the 2.0 size */
  const mimic_demo* demos; /* count entries, caller-owned */
} mimic_demo_set;

#define MIMIC_DEMO_AT(set, m) \
  ((const mimic_demo*)((const char*)(set)->demos + (int64_t)(m) * (set)->demo_stride))

/* Bits of mimic_target.valid: which outputs a step filled in (the MIMIC_CAP_* bits of the
 * same names). */
#define MIMIC_TARGET_POSITION 0x1u
#define MIMIC_TARGET_VELOCITY 0x2u
#define MIMIC_TARGET_POSITION_COVARIANCE 0x4u
#define MIMIC_TARGET_VELOCITY_COVARIANCE 0x8u
#define MIMIC_TARGET_LOG_LIKELIHOOD 0x10u /* log_likelihood, _min and _max all set */
#define MIMIC_TARGET_WEIGHTS 0x20u

/* The output of one encoder step. The caller owns every buffer and sets their sizes; a NULL
 * buffer means "not wanted". The plugin fills what it can and sets `valid` accordingly.
 *   position, velocity:                       dim doubles
 *   position_covariance, velocity_covariance: dim * dim doubles, column-major
 *   weights: weights_capacity doubles; the plugin writes num_weights <= capacity
 *            activation weights h_i (e.g. the HMM forward variable) */
typedef struct mimic_target {
  uint32_t struct_size; /* sizeof(mimic_target), set by the caller */
  int32_t dim;
  double* position;
  double* velocity;
  double* position_covariance;
  double* velocity_covariance;
  double log_likelihood;     /* L(x) of Eq. (4) */
  double log_likelihood_min; /* L_min of Eq. (4) */
  double log_likelihood_max; /* L_max of Eq. (4) */
  double* weights;
  int32_t weights_capacity;
  int32_t num_weights;
  uint32_t valid; /* MIMIC_TARGET_* bits */
} mimic_target;

/* Facts about a fitted or loaded model. */
typedef struct mimic_encoder_info {
  uint32_t struct_size;   /* sizeof(mimic_encoder_info), set by the caller */
  int32_t dim;            /* D, the dimension of x the model was learned on */
  int32_t num_components; /* K: states, basis functions, receptive fields, or training samples */
} mimic_encoder_info;

typedef struct mimic_encoder_api {
  uint32_t struct_size; /* sizeof(mimic_encoder_api) as the plugin knows it */

  /* [main] Releases an instance; self may be NULL. */
  void (*destroy)(void* self);

  /* [any] The extension `id` ("mimic.encoder.score/1", see ext/) of this instance, a static
   * table owned by the plugin, or NULL when the instance does not offer it. Its functions
   * take the same self. */
  const void* (*get_extension)(void* self, const char* id);

  /* [main] The instance's capabilities, once its configuration is known (at most the
   * descriptor's provides). */
  mimic_status (*capabilities)(void* self, mimic_capability_set* out, mimic_error* err);

  /* [main] Learns the model from the demonstrations, reporting progress and checking for a
   * stop through the host table given to create. A fit that fails or is cancelled
   * (MIMIC_E_CANCELLED) leaves the previous model, if any, in place. */
  mimic_status (*fit)(void* self, const mimic_demo_set* demos, mimic_error* err);

  /* [main] Prepares a reproduction from `start` (position required, velocity may be NULL =
   * at rest) with control period dt (s). Sizes every buffer that step needs. */
  mimic_status (*reset)(void* self, const mimic_state* start, double dt, mimic_error* err);

  /* [rt] One control step: the target for the current state `now`. Never writes NaN: it
   * returns MIMIC_E_NUMERIC instead. */
  mimic_status (*step)(void* self, const mimic_state* now, double dt, mimic_target* out,
                       mimic_error* err);

  /* [main] Writes the model as a versioned document (JSON by convention) to `out`. */
  mimic_status (*save)(void* self, const mimic_writer* out, mimic_error* err);

  /* [main] Replaces the model with one written by save. bytes (size bytes, not
   * NUL-terminated) are the caller's. A load that fails leaves the previous model. */
  mimic_status (*load)(void* self, const char* bytes, size_t size, mimic_error* err);

  /* [main] Writes a JSON description of the model for plots and for people: at least
   *   {"dim": D, "gaussians": [{"weight": w, "mean": [...], "covariance": [[...], ...]}, ...]}
   * where "mean" starts with the D position coordinates (the host draws their 1-σ ellipses;
   * an empty list where the model has no Gaussians), plus plugin-specific members. The
   * dynamics and their stability come through mimic.encoder.state_space/1, not from here. */
  mimic_status (*inspect)(void* self, const mimic_writer* out, mimic_error* err);

  /* [main] Fills `info` (caller-owned). Cheap. */
  mimic_status (*info)(void* self, mimic_encoder_info* info, mimic_error* err);
} mimic_encoder_api;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_ENCODER_H */
