/* mimic C ABI: versions, status codes, errors, array views and the plugin descriptor.
 *
 * This header and its siblings (encoder.h, controller.h, robot.h) are the only
 * thing a host and a plugin share at run time. They are plain C11 and compile as
 * C++20 too. Rules that hold for every function of the ABI:
 *   - No exception, STL or Eigen type crosses it. Errors are a mimic_status plus
 *     a message written into a caller-owned mimic_error.
 *   - Every pointer argument is owned by the caller unless its comment says
 *     otherwise; a plugin never keeps a pointer it was given beyond the call.
 *   - Arrays are dense doubles. A sequence of T samples of dimension D is stored
 *     sample-major: element (d, t) is at data[t * D + d].
 *   - Published structs never change; a new minor version may only append fields
 *     at their end, behind the leading struct_size field.
 *   - "RT-safe" marks functions a host may call from its control loop: they do
 *     no heap allocation, take no lock and do no I/O.
 *   - Calls on one plugin instance (void* self) are not concurrent: the host
 *     serialises them. Distinct instances are independent.
 */
#ifndef MIMIC_ABI_H
#define MIMIC_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A host refuses a plugin of another major version; minors only append. */
#define MIMIC_ABI_MAJOR 1u
#define MIMIC_ABI_MINOR 0u

/* Status codes returned by every fallible ABI function. */
typedef int32_t mimic_status;
#define MIMIC_OK 0
#define MIMIC_E_ARGUMENT 1    /* a bad parameter, configuration or input        */
#define MIMIC_E_STATE 2       /* called in the wrong state (e.g. step before fit) */
#define MIMIC_E_NUMERIC 3     /* a numerical failure (singular matrix, NaN)      */
#define MIMIC_E_IO 4          /* a model could not be written or read            */
#define MIMIC_E_UNSUPPORTED 5 /* an optional feature this plugin does not have   */
#define MIMIC_E_INTERNAL 6    /* anything else, e.g. an exception caught at the boundary */

/* Caller-owned error message. A failing call writes a NUL-terminated
 * message here (truncated to fit); a succeeding call leaves it untouched. */
#define MIMIC_ERROR_MESSAGE_SIZE 512
typedef struct mimic_error {
  char message[MIMIC_ERROR_MESSAGE_SIZE];
} mimic_error;

/* Plugin kinds. */
typedef int32_t mimic_kind;
#define MIMIC_KIND_ENCODER 1
#define MIMIC_KIND_CONTROLLER 2
#define MIMIC_KIND_ROBOT 3

/* A read-only, non-owning view of a state of dimension `dim`.
 * position and velocity each point to `dim` doubles owned by the caller;
 * velocity may be NULL where a function says so. t is the time since reset (s). */
typedef struct mimic_state {
  int32_t dim;
  const double* position;
  const double* velocity;
  double t;
} mimic_state;

/* A byte sink the caller provides for variable-size outputs (models, JSON).
 * write() appends `size` bytes and returns 0 on success, non-zero on failure;
 * the plugin stops and reports MIMIC_E_IO when it fails. `context` is the
 * caller's and is passed back untouched. */
typedef struct mimic_writer {
  void* context;
  int32_t (*write)(void* context, const char* bytes, size_t size);
} mimic_writer;

/* The descriptor every plugin exports through its one entry symbol.
 * abi_major and abi_minor come first in every version, so that a host can
 * read them before trusting anything else. All strings are static, owned by
 * the plugin, valid while the library is loaded. */
typedef struct mimic_plugin {
  uint32_t abi_major;   /* MIMIC_ABI_MAJOR the plugin was built against */
  uint32_t abi_minor;   /* MIMIC_ABI_MINOR the plugin was built against */
  uint32_t struct_size; /* sizeof(mimic_plugin) as the plugin knows it  */
  mimic_kind kind;      /* MIMIC_KIND_*                                 */
  const char* id;       /* e.g. "hmm": [a-z0-9_]+, unique per kind      */
  const char* version;  /* the plugin's own semantic version            */
  const char* summary;  /* one line                                     */
  /* The parameter schema, a TOML document with one table per parameter:
   *   [num_states]
   *   type = "integer"        # integer, float, boolean, string, array; "a|b" for either
   *   default = 4
   *   min = 1                 # optional bounds for numbers
   *   choices = ["kmeans"]    # optional allowed strings
   *   doc = "Number of HMM states K (Sec. II)"
   * The host validates pipeline sections against it and prints it in
   * `mimic describe`. An empty string means no parameters. */
  const char* params_toml;
  /* Points to a mimic_encoder_api, mimic_controller_api or mimic_robot_api,
   * as `kind` says; static, owned by the plugin. */
  const void* api;
} mimic_plugin;

/* The one symbol a plugin library exports (C linkage, default visibility). */
#define MIMIC_PLUGIN_ENTRY_SYMBOL "mimic_plugin_entry"
typedef const mimic_plugin* (*mimic_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_ABI_H */
