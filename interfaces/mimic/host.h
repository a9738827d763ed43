/* mimic C ABI 2.0: the host table (after CLAP's clap_host).
 *
 * The host hands every instance it creates a mimic_host. Through it the plugin logs into
 * the host's log, reports progress of long work and learns that the user asked it to stop
 * (the host's Ctrl-C), and finds out which library file it was loaded from. A plugin never
 * prints and never blocks a Ctrl-C: it logs here and checks progress' answer.
 *
 * Ownership: the table, its strings and its context are the host's; they stay valid from
 * create until the instance's destroy returns. A plugin may keep the pointer for that long.
 */
#ifndef MIMIC_HOST_H
#define MIMIC_HOST_H

#include "mimic/abi.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Log levels. */
#define MIMIC_LOG_DEBUG 0
#define MIMIC_LOG_INFO 1
#define MIMIC_LOG_WARNING 2
#define MIMIC_LOG_ERROR 3

typedef struct mimic_host {
  uint32_t struct_size; /* sizeof(mimic_host) as the host knows it */
  uint32_t abi_major;   /* the host's MIMIC_ABI_MAJOR */
  uint32_t abi_minor;   /* the host's MIMIC_ABI_MINOR */
  const char* name;     /* e.g. "mimic" */
  const char* version;  /* the host's own version, e.g. "0.9.0" */
  /* The absolute path of the library file this instance's plugin came from, so a plugin
   * can find files installed beside it. */
  const char* plugin_path;
  void* context; /* the host's; plugins pass the table, never read this */

  /* [any] Writes one message (NUL-terminated, no trailing newline needed) into the host's
   * log at `level` (MIMIC_LOG_*). Not RT-safe: the host may format and write it. */
  void (*log)(const struct mimic_host* host, int32_t level, const char* message);

  /* [main] Progress of long work (EM iterations, passes, sweeps), called from inside fit
   * (or any other [main] call) on the calling thread, as often as the plugin likes: the host
   * throttles what it shows. `stage` names the work ("baum_welch"); done of total (total 0 =
   * unknown); value is e.g. the current log-likelihood. Returns 0 to go on, non-zero when
   * the host asks the plugin to stop: the plugin then leaves its model as it was before the
   * call, and returns MIMIC_E_CANCELLED. */
  int32_t (*progress)(const struct mimic_host* host, const char* stage, int64_t done, int64_t total,
                      double value);

  /* [any, rt] Non-zero once the host asked for a stop, without reporting progress (for work
   * that has no natural progress points). Reads a flag: no lock, no allocation. */
  int32_t (*cancelled)(const struct mimic_host* host);

  /* [any] A host extension by versioned id, or NULL when the host has none. No host
   * extension is defined in 2.0; the slot is there so that one can be added without a
   * major break. */
  const void* (*get_extension)(const struct mimic_host* host, const char* id);
} mimic_host;

#ifdef __cplusplus
}
#endif

#endif /* MIMIC_HOST_H */
