/* mimic C ABI 2.0: the plugin descriptor, the library's factory and its one entry symbol.
 *
 * A plugin library (.so) exports one symbol, mimic_plugin_entry, returning its factory: a
 * static table that lists the plugins the library holds (one or several, of any kinds) and
 * creates an instance of one by kind and id. Every instance is then used through its kind's
 * api table (encoder.h, controller.h, robot.h), which the descriptor points to.
 *
 * A host reads abi_major and abi_minor of the factory before anything else: they come first
 * in every version of the ABI (in 1.x they led the plugin descriptor the same symbol
 * returned), so a library of another major is refused with both versions named.
 */
#ifndef MIMIC_PLUGIN_H
#define MIMIC_PLUGIN_H

#include "mimic/abi.h"
#include "mimic/host.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One plugin of a library. All strings and the api table are static, owned by the plugin,
 * valid while the library is loaded. */
typedef struct mimic_plugin {
  uint32_t struct_size; /* sizeof(mimic_plugin) as the plugin knows it */
  mimic_kind kind;      /* MIMIC_KIND_*                               */
  const char* id;       /* e.g. "hmm": [a-z0-9_]+, unique per kind    */
  const char* version;  /* the plugin's own semantic version          */
  const char* summary;  /* one line                                   */
  /* The parameter schema, a TOML document with one table per parameter:
   *   [num_states]
   *   type = "integer"        # integer, float, boolean, string, array; "a|b" for either
   *   default = 4
   *   min = 1                 # optional bounds for numbers: min, max (inclusive) and
   *                           # above (exclusive: above = 0.0 for a width or a gain)
   *   choices = ["kmeans"]    # optional allowed strings
   *   length = "dimension"    # optional, arrays: one value per dimension of the data (or
   *                           # empty), checked by the host once the data are read
   *   stage = "learning"      # optional, encoders: "reproduction" (the default), "learning"
   *                           # (a loaded model keeps its own; the host warns when one is
   *                           # given beside a model file and leaves it out of the
   *                           # configuration) or "learning_and_reproduction"
   *   doc = "Number of HMM states K (Sec. II)"
   * The host validates pipeline sections against it before create and prints it in
   * `mimic describe`. An empty string means no parameters. */
  const char* params_toml;
  /* What the plugin provides (an encoder's outputs and extensions, a controller's or robot's
   * extensions) and needs (a controller's inputs from the encoder's target) with its default
   * configuration, for `mimic describe`. An instance reports its own once it knows its
   * configuration (capabilities() in the kind's api table), and that is what a host checks.
   * MIMIC_CAP_* bits. */
  mimic_capabilities provides;
  mimic_capabilities needs;
  /* Points to a mimic_encoder_api, mimic_controller_api or mimic_robot_api, as `kind` says;
   * static, owned by the plugin. */
  const void* api;
} mimic_plugin;

/* An instance's capabilities once it knows its configuration (e.g. adaptive_pd requires a
 * log-likelihood only with gain = "adaptive"), filled by the api tables' capabilities(). */
typedef struct mimic_capability_set {
  uint32_t struct_size; /* sizeof(mimic_capability_set), set by the caller */
  mimic_capabilities provides;
  mimic_capabilities needs;
} mimic_capability_set;

/* The factory a library's entry returns. Static, owned by the library. */
typedef struct mimic_library {
  uint32_t abi_major;   /* MIMIC_ABI_MAJOR the library was built against; first, always */
  uint32_t abi_minor;   /* MIMIC_ABI_MINOR the library was built against; second, always */
  uint32_t struct_size; /* sizeof(mimic_library) as the library knows it */

  /* [any] How many plugins the library holds (at least 1). */
  uint32_t (*count)(void);

  /* [any] The descriptor of plugin `index` (0 <= index < count()), or NULL out of range. */
  const mimic_plugin* (*descriptor)(uint32_t index);

  /* [main] Creates an instance of the plugin of this kind and id from its configuration: a
   * TOML document holding the pipeline's section for it, resolved against the plugin's
   * schema (every documented key present, but for an encoder's stage = "learning" keys when
   * the pipeline loads a model file). `host` is the host table, valid until destroy
   * (see host.h). *self receives the instance, owned by the caller and released with the
   * api table's destroy. */
  mimic_status (*create)(mimic_kind kind, const char* id, const mimic_host* host,
                         const char* config_toml, void** self, mimic_error* err);
} mimic_library;

/* The one symbol a plugin library exports (C linkage, default visibility). */
#define MIMIC_PLUGIN_ENTRY_SYMBOL "mimic_plugin_entry"
typedef const mimic_library* (*mimic_plugin_entry_fn)(void);

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_PLUGIN_H */
