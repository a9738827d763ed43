// Writing a controller plugin in C++: derive from mimic::sdk::Controller, give
// the class a constructor taking `const mimic::sdk::Config&`, and export it with
//   MIMIC_EXPORT_CONTROLLER(MyController, "my_id", "1.0.0", "summary", kParamsToml)
#pragma once

#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "mimic/controller.h"

namespace mimic::sdk {

/// Base class of C++ controllers.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Prepare for a reproduction of dimension dim with period dt. May throw.
  virtual void reset(int dim, double dt) = 0;
  /// Real-time: no allocation, no lock, no I/O.
  virtual mimic_status step(const mimic_state& now, const mimic_target& target, double dt,
                            mimic_command& out, mimic_error* err) noexcept = 0;
};

template <class T, const char* Id>
struct ControllerExport : ExportCommon<T> {
  using ExportCommon<T>::params;
  using ExportCommon<T>::self;
  static mimic_controller_api make(const char* params_toml) {
    params = params_toml ? params_toml : "";
    mimic_controller_api api{};
    api.struct_size = sizeof(mimic_controller_api);
    api.create = [](const char* config, void** out, mimic_error* err) {
      return guarded(err, Id, "create", [&] {
        if (!out) throw Error("no output pointer");
        *out = new T(Config(config ? config : "", "controller", params));
      });
    };
    api.destroy = [](void* p) { delete static_cast<T*>(p); };
    api.reset = [](void* p, int32_t dim, double dt, mimic_error* err) {
      return guarded(err, Id, "reset", [&] {
        if (!p) throw Error("null argument");
        if (dim <= 0) throw Error("dimension must be >= 1");
        if (!(dt > 0)) throw Error("dt must be > 0");
        self(p)->reset(dim, dt);
      });
    };
    api.step = [](void* p, const mimic_state* now, const mimic_target* target, double dt,
                  mimic_command* out, mimic_error* err) {
      return guarded(err, Id, "step", [&]() -> mimic_status {
        if (!p || !now || !target || !out || !now->position || !now->velocity || !out->acceleration)
          return fail(err, MIMIC_E_ARGUMENT, Id, "step: null argument");
        return self(p)->step(*now, *target, dt, *out, err);
      });
    };
    return api;
  }
};

}  // namespace mimic::sdk

/// Exports a C++ controller class as a mimic plugin (use once per .so).
#define MIMIC_EXPORT_CONTROLLER(Class, id, version, summary, params_toml)             \
  MIMIC_SDK_DEFINE_ENTRY(::mimic::sdk::ControllerExport, Class, mimic_controller_api, \
                         MIMIC_KIND_CONTROLLER, id, version, summary, params_toml)
