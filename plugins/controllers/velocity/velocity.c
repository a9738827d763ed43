/* The basic control model (Sec. II-A, Eq. 1) as a controller plugin, written in
 * plain C against interfaces/ alone: the proof that the ABI needs nothing else.
 *
 * The next velocity is the encoder's desired velocity ẋ̂. As an acceleration
 * command over one period dt this is ẍ = (ẋ̂ - ẋ) / dt, i.e. Eq. (3) with
 * κV = 1/dt and κP = 0 (footnote 5). Under the robot's Euler step
 * (ẋ <- ẋ + ẍ dt; x <- x + ẋ dt) the robot then moves with exactly ẋ̂. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mimic/mimic.h"

typedef struct velocity_controller {
  int32_t dim;
} velocity_controller;

static void set_error(mimic_error* err, const char* message) {
  if (err) snprintf(err->message, sizeof err->message, "velocity: %s", message);
}

/* [main] plugin.h: the library's create, for its one plugin. */
static mimic_status velocity_create(mimic_kind kind, const char* id, const mimic_host* host,
                                    const char* config_toml, void** self, mimic_error* err) {
  velocity_controller* c;
  (void)host;        /* logs nothing, reports no progress */
  (void)config_toml; /* no parameters */
  if (!self || !id || kind != MIMIC_KIND_CONTROLLER || strcmp(id, "velocity") != 0) {
    set_error(err, "create: this library holds only the controller 'velocity'");
    return MIMIC_E_ARGUMENT;
  }
  c = (velocity_controller*)calloc(1, sizeof *c);
  if (!c) {
    set_error(err, "create: out of memory");
    return MIMIC_E_INTERNAL;
  }
  *self = c;
  return MIMIC_OK;
}

static void velocity_destroy(void* self) { free(self); }

/* [any] No extensions. */
static const void* velocity_get_extension(void* self, const char* id) {
  (void)self;
  (void)id;
  return NULL;
}

/* [main] Needs the desired velocity, whatever its (empty) configuration. */
static mimic_status velocity_capabilities(void* self, mimic_capability_set* out, mimic_error* err) {
  (void)self;
  if (!out || out->struct_size < sizeof *out) {
    set_error(err, "capabilities: null or unsized argument");
    return MIMIC_E_ARGUMENT;
  }
  out->provides = 0;
  out->needs = MIMIC_CAP_TARGET_VELOCITY;
  return MIMIC_OK;
}

static mimic_status velocity_reset(void* self, int32_t dim, double dt, mimic_error* err) {
  velocity_controller* c = (velocity_controller*)self;
  if (!c || dim <= 0 || !(dt > 0)) {
    set_error(err, "reset: need an instance, dim >= 1 and dt > 0");
    return MIMIC_E_ARGUMENT;
  }
  c->dim = dim;
  return MIMIC_OK;
}

/* RT-safe: no allocation, no lock, no I/O (snprintf only on error). */
static mimic_status velocity_step(void* self, const mimic_state* now, const mimic_target* target,
                                  double dt, mimic_command* out, mimic_error* err) {
  const velocity_controller* c = (const velocity_controller*)self;
  int32_t d;
  if (!c || !now || !target || !out || !now->velocity || !out->acceleration || !(dt > 0)) {
    set_error(err, "step: null argument or dt <= 0");
    return MIMIC_E_ARGUMENT;
  }
  if (now->dim != c->dim || target->dim != c->dim || out->dim != c->dim) {
    set_error(err, "step: dimension differs from reset");
    return MIMIC_E_ARGUMENT;
  }
  if (!(target->valid & MIMIC_TARGET_VELOCITY) || !target->velocity) {
    set_error(err, "step: the encoder gave no desired velocity");
    return MIMIC_E_ARGUMENT;
  }
  for (d = 0; d < c->dim; ++d) {
    /* Eq. (1) through Eq. (3) with κV = 1/dt, κP = 0 */
    out->acceleration[d] = (target->velocity[d] - now->velocity[d]) / dt;
  }
  out->kp = 0.0;
  out->kv = 1.0 / dt;
  return MIMIC_OK;
}

static const mimic_controller_api velocity_api = {
    sizeof(mimic_controller_api), velocity_destroy, velocity_get_extension,
    velocity_capabilities,        velocity_reset,   velocity_step};

static const mimic_plugin velocity_plugin = {
    sizeof(mimic_plugin),
    MIMIC_KIND_CONTROLLER,
    "velocity",
    "1.0.0",
    "Basic model (Eq. 1): the next velocity is the encoder's desired velocity",
    "",
    0,
    MIMIC_CAP_TARGET_VELOCITY,
    &velocity_api};

static uint32_t velocity_count(void) { return 1; }

static const mimic_plugin* velocity_descriptor(uint32_t index) {
  return index == 0 ? &velocity_plugin : NULL;
}

static const mimic_library velocity_library = {MIMIC_ABI_MAJOR,       MIMIC_ABI_MINOR,
                                               sizeof(mimic_library), velocity_count,
                                               velocity_descriptor,   velocity_create};

__attribute__((visibility("default"))) const mimic_library* mimic_plugin_entry(void) {
  return &velocity_library;
}
