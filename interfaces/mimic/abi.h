/* mimic C ABI 2.0: versions, status codes, errors, capabilities, states and byte sinks.
 *
 * This header and its siblings (host.h, plugin.h, encoder.h, controller.h, robot.h and the
 * extensions in ext/) are the only thing a host and a plugin share at run time. They are
 * plain C11, compile as C++20 too, and include nothing beyond <stdint.h> and <stddef.h>.
 * Rules that hold for every function of the ABI:
 *   - No exception, STL or Eigen type crosses it. Errors are a mimic_status plus a message
 *     written into a caller-owned mimic_error.
 *   - Every pointer argument is owned by the caller unless its comment says otherwise; a
 *     plugin never keeps a pointer it was given beyond the call (the mimic_host table handed
 *     to create is the one exception: it is valid until destroy).
 *   - Arrays are dense doubles. A sequence of T samples of dimension D is stored
 *     sample-major: element (d, t) is at data[t * D + d]. Matrices are column-major.
 *   - Every struct that crosses starts with `uint32_t struct_size`, set by whoever fills
 *     the struct (the caller for output buffers, the plugin for its tables), or is passed
 *     as an array with an explicit stride. Published structs never change; a new minor
 *     version may only append fields at their end. A reader uses a field only when
 *     struct_size covers it.
 *   - Optional features are extensions, reached with get_extension(id) on an instance; ids
 *     carry their version ("mimic.encoder.score/1"). A missing extension is NULL.
 *
 * Thread and real-time tags, written on every function (after CLAP's):
 *   [main]      called from the host's main thread, never concurrently with another call
 *               on the same instance; may allocate, block and do I/O.
 *   [rt]        called from the control loop (which may be the main thread), never
 *               concurrently with another call on the same instance; must not allocate,
 *               lock or do I/O, and must return in bounded time.
 *   [any]       may be called from any thread, also concurrently; must be thread-safe.
 *   [any, rt]   both: thread-safe and real-time safe.
 * Distinct instances are independent: a host may use two instances on two threads.
 */
#ifndef MIMIC_ABI_H
#define MIMIC_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A host refuses a plugin of another major version; minors only append. */
#define MIMIC_ABI_MAJOR 2u
#define MIMIC_ABI_MINOR 1u

/* Status codes returned by every fallible ABI function. */
typedef int32_t mimic_status;
#define MIMIC_OK 0
#define MIMIC_E_ARGUMENT 1    /* a bad parameter, configuration or input        */
#define MIMIC_E_STATE 2       /* called in the wrong state (e.g. step before fit) */
#define MIMIC_E_NUMERIC 3     /* a numerical failure (singular matrix, NaN)      */
#define MIMIC_E_IO 4          /* a model could not be written or read            */
#define MIMIC_E_UNSUPPORTED 5 /* an optional feature this plugin does not have   */
#define MIMIC_E_INTERNAL 6    /* anything else, e.g. an exception caught at the boundary */
#define MIMIC_E_CANCELLED 7   /* the host asked the plugin to stop (mimic_host.progress) */

/* Caller-owned error message. A failing call writes a NUL-terminated message here
 * (truncated to fit); a succeeding call leaves it untouched. */
#define MIMIC_ERROR_MESSAGE_SIZE 512
typedef struct mimic_error {
  char message[MIMIC_ERROR_MESSAGE_SIZE];
} mimic_error;

/* Plugin kinds. */
typedef int32_t mimic_kind;
#define MIMIC_KIND_ENCODER 1
#define MIMIC_KIND_CONTROLLER 2
#define MIMIC_KIND_ROBOT 3

/* Capabilities: what an encoder provides and what a controller requires, as bits. A host
 * checks `needs ⊆ provides` (a controller's needs against the encoder's provides) when it resolves
 * a pipeline, before it reads data or fits a model. The low six bits are the mimic_target.valid
 * bits of the same name (encoder.h). */
typedef uint64_t mimic_capabilities;
#define MIMIC_CAP_TARGET_POSITION 0x1ull     /* x̂ */
#define MIMIC_CAP_TARGET_VELOCITY 0x2ull     /* ẋ̂ */
#define MIMIC_CAP_POSITION_COVARIANCE 0x4ull /* Σ̂^x */
#define MIMIC_CAP_VELOCITY_COVARIANCE 0x8ull /* Σ̂^ẋ */
#define MIMIC_CAP_LOG_LIKELIHOOD 0x10ull     /* L(x), L_min, L_max of Eq. (4) */
#define MIMIC_CAP_WEIGHTS 0x20ull            /* activation weights h_i */
#define MIMIC_CAP_PHASE 0x100ull             /* the target depends on time or phase since reset */
#define MIMIC_CAP_STATE_SPACE 0x200ull       /* extension mimic.encoder.state_space/1 */
#define MIMIC_CAP_SCORE 0x400ull             /* extension mimic.encoder.score/1 */
#define MIMIC_CAP_TASK_PARAMETERS 0x800ull   /* extension mimic.encoder.task_parameters/1 */
#define MIMIC_CAP_GAIN_RANGE 0x10000ull      /* extension mimic.controller.gain_range/1 */
#define MIMIC_CAP_TIME_SCALE 0x20000ull      /* extension mimic.controller.time_scale/1 */
#define MIMIC_CAP_KINEMATICS 0x100000ull     /* extension mimic.robot.kinematics/1 */

/* A read-only, non-owning view of a state of dimension `dim`. position and velocity each
 * point to `dim` doubles owned by the caller; velocity may be NULL where a function says
 * so. t is the time since reset (s). */
typedef struct mimic_state {
  uint32_t struct_size; /* sizeof(mimic_state), set by the caller */
  int32_t dim;
  const double* position;
  const double* velocity;
  double t;
} mimic_state;

/* A byte sink the caller provides for variable-size outputs (models, JSON). write()
 * appends `size` bytes and returns 0 on success, non-zero on failure; the plugin stops and
 * reports MIMIC_E_IO when it fails. `context` is the caller's, passed back untouched. */
typedef struct mimic_writer {
  uint32_t struct_size; /* sizeof(mimic_writer), set by the caller */
  void* context;
  int32_t (*write)(void* context, const char* bytes, size_t size);
} mimic_writer;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_ABI_H */
