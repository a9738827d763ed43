// Writing a controller plugin in C++: derive from mimic::sdk::Controller, give the class a
// constructor taking `const mimic::sdk::Config&` and a `static constexpr mimic_capabilities
// kNeeds` (the MIMIC_CAP_* bits of the target it reads; narrow them for a configuration with
// `void capabilities(mimic_capability_set&) const`), and export it with
//   MIMIC_EXPORT_CONTROLLER(MyController, "my_id", "1.0.0", "summary", kParamsToml)
// Deriving from GainRange too offers mimic.controller.gain_range/1; from TimeScale,
// mimic.controller.time_scale/1.
#pragma once

#include <cstring>
#include <type_traits>

#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "mimic/controller.h"
#include "mimic/ext/gain_range.h"
#include "mimic/ext/time_scale.h"

namespace mimic::sdk {

/// Base class of C++ controllers.
class Controller : public PluginBase {
 public:
  /// Prepare for a reproduction of dimension dim with period dt. May throw.
  virtual void reset(int dim, double dt) = 0;
  /// Real-time: no allocation, no lock, no I/O.
  virtual mimic_status step(const mimic_state& now, const mimic_target& target, double dt,
                            mimic_command& out, mimic_error* err) noexcept = 0;
};

/// The stiffness and damping the controller reaches at period dt (ext/gain_range.h). Throws
/// mimic::Error when the configuration cannot run at dt.
class GainRange {
 public:
  virtual ~GainRange() = default;
  virtual mimic_gain_range gain_range(double dt) const = 0;
};

/// The demonstrations' time scale, for gains that follow it (ext/time_scale.h); given before
/// gain_range and the first reset. Throws mimic::Error for a scale it cannot use.
class TimeScale {
 public:
  virtual ~TimeScale() = default;
  virtual void set_time_scale(const mimic_time_scale& scale) = 0;
};

template <class T>
const void* controller_extension(const char* id) noexcept {
  if constexpr (std::is_base_of_v<TimeScale, T>) {
    static const mimic_controller_time_scale table = {
        sizeof(mimic_controller_time_scale),
        [](void* p, const mimic_time_scale* scale, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "set_time_scale", [&] {
            if (!p || !scale || scale->struct_size < sizeof(mimic_time_scale))
              throw Error("null or unsized argument");
            if (!(scale->duration > 0) || !(scale->sample_interval > 0))
              throw Error("the duration and sample interval must be > 0");
            static_cast<T*>(p)->set_time_scale(*scale);
          });
        }};
    if (id && std::strcmp(id, MIMIC_EXT_CONTROLLER_TIME_SCALE) == 0) return &table;
  }
  if constexpr (std::is_base_of_v<GainRange, T>) {
    static const mimic_controller_gain_range table = {
        sizeof(mimic_controller_gain_range),
        [](void* p, double dt, mimic_gain_range* out, mimic_error* err) {
          return guarded(err, ExportCommon<T>::id, "gain_range", [&] {
            if (!p || !out || out->struct_size < sizeof(uint32_t))
              throw Error("null or unsized argument");
            if (!(dt > 0)) throw Error("dt must be > 0");
            mimic_gain_range g = static_cast<T*>(p)->gain_range(dt);
            g.struct_size = sizeof g;
            copy_sized(out, g);
          });
        }};
    if (id && std::strcmp(id, MIMIC_EXT_CONTROLLER_GAIN_RANGE) == 0) return &table;
  }
  (void)id;
  return nullptr;
}

template <class T>
struct ControllerExport : ExportCommon<T> {
  using Common = ExportCommon<T>;
  using Common::self;

  static const mimic_controller_api* api() {
    static const mimic_controller_api table = [] {
      mimic_controller_api a{};
      a.struct_size = sizeof(mimic_controller_api);
      a.destroy = [](void* p) { delete static_cast<T*>(p); };
      a.get_extension = [](void*, const char* id) { return controller_extension<T>(id); };
      a.capabilities = &Common::capabilities;
      a.reset = [](void* p, int32_t dim, double dt, mimic_error* err) {
        return guarded(err, Common::id, "reset", [&] {
          if (!p) throw Error("null argument");
          if (dim <= 0) throw Error("dimension must be >= 1");
          if (!(dt > 0)) throw Error("dt must be > 0");
          self(p)->reset(dim, dt);
        });
      };
      a.step = [](void* p, const mimic_state* now, const mimic_target* target, double dt,
                  mimic_command* out, mimic_error* err) {
        return guarded(err, Common::id, "step", [&]() -> mimic_status {
          if (!p || !now || !target || !out || !now->position || !now->velocity ||
              !out->acceleration)
            return fail(err, MIMIC_E_ARGUMENT, Common::id, "step: null argument");
          return self(p)->step(*now, *target, dt, *out, err);
        });
      };
      return a;
    }();
    return &table;
  }

  static Registration registration(const char* id, const char* version, const char* summary,
                                   const char* params_toml) {
    const mimic_capabilities ext = (std::is_base_of_v<GainRange, T> ? MIMIC_CAP_GAIN_RANGE : 0) |
                                   (std::is_base_of_v<TimeScale, T> ? MIMIC_CAP_TIME_SCALE : 0);
    return {Common::descriptor(MIMIC_KIND_CONTROLLER, id, version, summary, params_toml,
                               declared_provides<T>() | ext, declared_needs<T>(), api()),
            [](const mimic_host* host, const char* config, void** out, mimic_error* err) {
              return Common::create("controller", host, config, out, err);
            }};
  }
};

}  // namespace mimic::sdk

/// One controller of a library, for MIMIC_EXPORT_PLUGINS.
#define MIMIC_CONTROLLER(Class, id, version, summary, params_toml) \
  ::mimic::sdk::ControllerExport<Class>::registration(id, version, summary, params_toml)
/// Exports a library holding one C++ controller.
#define MIMIC_EXPORT_CONTROLLER(Class, id, version, summary, params_toml) \
  MIMIC_EXPORT_PLUGINS(MIMIC_CONTROLLER(Class, id, version, summary, params_toml))
