/* A plain-C controller a third party builds against the installed headers alone (pkg-config
 * mimic, or find_package(mimic) and mimic::interfaces): ẍ = (ẋ̂ - ẋ) kv with kv = 1/Δt. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mimic/mimic.h"

typedef struct damper {
  int32_t dim;
} damper;

static void fail(mimic_error* err, const char* m) {
  if (err) snprintf(err->message, sizeof err->message, "damper_c: %s", m);
}

static void destroy(void* self) { free(self); }

static const void* get_extension(void* self, const char* id) {
  (void)self;
  (void)id;
  return NULL;
}

static mimic_status capabilities(void* self, mimic_capability_set* out, mimic_error* err) {
  (void)self;
  if (!out || out->struct_size < sizeof *out) {
    fail(err, "capabilities: null or unsized argument");
    return MIMIC_E_ARGUMENT;
  }
  out->provides = 0;
  out->needs = MIMIC_CAP_TARGET_VELOCITY;
  return MIMIC_OK;
}

static mimic_status reset(void* self, int32_t dim, double dt, mimic_error* err) {
  if (!self || dim < 1 || !(dt > 0)) {
    fail(err, "reset: bad arguments");
    return MIMIC_E_ARGUMENT;
  }
  ((damper*)self)->dim = dim;
  return MIMIC_OK;
}

/* [rt] */
static mimic_status step(void* self, const mimic_state* now, const mimic_target* target, double dt,
                         mimic_command* out, mimic_error* err) {
  const damper* d = (const damper*)self;
  int32_t i;
  if (!d || !now || !target || !out || !now->velocity || !target->velocity || now->dim != d->dim) {
    fail(err, "step: bad arguments");
    return MIMIC_E_ARGUMENT;
  }
  for (i = 0; i < d->dim; ++i) out->acceleration[i] = (target->velocity[i] - now->velocity[i]) / dt;
  out->kp = 0.0;
  out->kv = 1.0 / dt;
  return MIMIC_OK;
}

static const mimic_controller_api api = {
    sizeof(mimic_controller_api), destroy, get_extension, capabilities, reset, step};
static const mimic_plugin plugin = {sizeof(mimic_plugin),
                                    MIMIC_KIND_CONTROLLER,
                                    "damper_c",
                                    "1.0.0",
                                    "velocity tracking in plain C",
                                    "",
                                    0,
                                    MIMIC_CAP_TARGET_VELOCITY,
                                    &api};

static uint32_t count(void) { return 1; }
static const mimic_plugin* descriptor(uint32_t i) { return i == 0 ? &plugin : NULL; }
static mimic_status create(mimic_kind kind, const char* id, const mimic_host* host,
                           const char* config, void** self, mimic_error* err) {
  (void)config;
  if (kind != MIMIC_KIND_CONTROLLER || !id || strcmp(id, "damper_c") != 0 || !self) {
    fail(err, "create: unknown plugin");
    return MIMIC_E_ARGUMENT;
  }
  if (host && host->log) host->log(host, MIMIC_LOG_INFO, "created by a plain-C plugin");
  *self = calloc(1, sizeof(damper));
  return *self ? MIMIC_OK : MIMIC_E_INTERNAL;
}

static const mimic_library library = {MIMIC_ABI_MAJOR, MIMIC_ABI_MINOR, sizeof(mimic_library),
                                      count,           descriptor,      create};

__attribute__((visibility("default"))) const mimic_library* mimic_plugin_entry(void) {
  return &library;
}
