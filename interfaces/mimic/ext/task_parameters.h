/* mimic C ABI 2.0 extension "mimic.encoder.task_parameters/1": landmark frames (task
 * parameters) for fitting, for a reproduction and, in real time, for moving landmarks.
 *
 * A task-parameterized encoder (TP-GMM/TP-HMM, Calinon 2016) learns a skill relative to P
 * landmarks, each a frame {A_j, b_j}: b_j the landmark's position (D), A_j its orientation
 * acting on x (D x D: a rotation for positions, block-diagonal with the quaternion-product
 * matrix for orientation coordinates, possibly scaled). The demonstrations come with the frames
 * seen in each; a reproduction is given the frames of the new situation, and a landmark that
 * moves during the reproduction is updated between steps.
 *
 * Order of calls: set_demo_frames, then fit (the frames stay with the demonstrations of that
 * fit); set_frames after fit or load and before reset (or between reproductions); update_frame
 * between steps.
 */
#ifndef MIMIC_EXT_TASK_PARAMETERS_H
#define MIMIC_EXT_TASK_PARAMETERS_H

#include "mimic/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MIMIC_EXT_ENCODER_TASK_PARAMETERS "mimic.encoder.task_parameters/1"

/* One landmark frame, caller-owned. */
typedef struct mimic_frame {
  uint32_t struct_size; /* sizeof(mimic_frame), set by the caller */
  int32_t dim;          /* D */
  const double* A;      /* D x D, column-major: the landmark's orientation */
  const double* b;      /* D: the landmark's position */
} mimic_frame;

/* The P frames of one situation (a demonstration, or the reproduction): frame j is at
 * (const char*)frames + j * frame_stride (use MIMIC_FRAME_AT). */
typedef struct mimic_frame_set {
  uint32_t struct_size; /* sizeof(mimic_frame_set), set by the caller */
  int32_t count;        /* P >= 1 */
  int64_t frame_stride; /* bytes from one mimic_frame to the next, >= the 2.0 size */
  const mimic_frame* frames;
} mimic_frame_set;

#define MIMIC_FRAME_AT(set, j) \
  ((const mimic_frame*)((const char*)(set)->frames + (int64_t)(j) * (set)->frame_stride))

typedef struct mimic_encoder_task_parameters {
  uint32_t struct_size; /* sizeof(mimic_encoder_task_parameters) as the plugin knows it */

  /* [main] P, the number of frames the model was fitted with (0 before fit or load). */
  int32_t (*num_frames)(void* self);

  /* [main] The frames of each demonstration of the next fit: sets[m] for demonstration m,
   * num_demos of them (each with the same count P), sets[m] at (const char*)sets + m *
   * set_stride. Copied: the caller's arrays need not outlive the call. */
  mimic_status (*set_demo_frames)(void* self, const mimic_frame_set* sets, int64_t num_demos,
                                  int64_t set_stride, mimic_error* err);

  /* [main] The frames of the reproduction (count = num_frames()). Copied. */
  mimic_status (*set_frames)(void* self, const mimic_frame_set* frames, mimic_error* err);

  /* [rt] A moving landmark: frame `index` (0 <= index < P) is `frame` from the next step on.
   * Copied into buffers sized by set_frames: no allocation. */
  mimic_status (*update_frame)(void* self, int32_t index, const mimic_frame* frame,
                               mimic_error* err);
} mimic_encoder_task_parameters;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_EXT_TASK_PARAMETERS_H */
