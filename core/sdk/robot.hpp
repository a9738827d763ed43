// Writing a robot plugin in C++: derive from mimic::sdk::Robot, give the class a constructor
// taking `const mimic::sdk::Config&`, and export it with
//   MIMIC_EXPORT_ROBOT(MyRobot, "my_id", "1.0.0", "summary", kParamsToml)
#pragma once

#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "mimic/robot.h"

namespace mimic::sdk {

/// Base class of C++ robots.
class Robot : public PluginBase {
 public:
  virtual mimic_robot_info info() const = 0;
  /// dim doubles each; valid after reset. May throw.
  virtual void limits(double* lower, double* upper, int dim) const = 0;
  virtual void reset(const mimic_state& start) = 0;
  /// Real-time.
  virtual mimic_status read_state(mimic_state_buffer& out, mimic_error* err) const noexcept = 0;
  /// Real-time.
  virtual mimic_status apply(const double* acceleration, int dim, double dt,
                             mimic_error* err) noexcept = 0;
};

template <class T>
struct RobotExport : ExportCommon<T> {
  using Common = ExportCommon<T>;
  using Common::self;

  static const mimic_robot_api* api() {
    static const mimic_robot_api table = [] {
      mimic_robot_api a{};
      a.struct_size = sizeof(mimic_robot_api);
      a.destroy = [](void* p) { delete static_cast<T*>(p); };
      a.get_extension = [](void*, const char*) -> const void* { return nullptr; };
      a.capabilities = &Common::capabilities;
      a.info = [](void* p, mimic_robot_info* info, mimic_error* err) {
        return guarded(err, Common::id, "info", [&] {
          if (!p || !info) throw Error("null argument");
          if (info->struct_size < sizeof(uint32_t)) throw Error("info struct_size not set");
          copy_sized(info, self(p)->info());
        });
      };
      a.limits = [](void* p, double* lower, double* upper, int32_t dim, mimic_error* err) {
        return guarded(err, Common::id, "limits", [&] {
          if (!p || !lower || !upper) throw Error("null argument");
          self(p)->limits(lower, upper, dim);
        });
      };
      a.reset = [](void* p, const mimic_state* start, mimic_error* err) {
        return guarded(err, Common::id, "reset", [&] {
          if (!p || !start || !start->position || start->dim <= 0) throw Error("null argument");
          self(p)->reset(*start);
        });
      };
      a.read_state = [](void* p, mimic_state_buffer* out, mimic_error* err) {
        return guarded(err, Common::id, "read_state", [&]() -> mimic_status {
          if (!p || !out || !out->position || !out->velocity)
            return fail(err, MIMIC_E_ARGUMENT, Common::id, "read_state: null argument");
          return self(p)->read_state(*out, err);
        });
      };
      a.apply = [](void* p, const double* acceleration, int32_t dim, double dt, mimic_error* err) {
        return guarded(err, Common::id, "apply", [&]() -> mimic_status {
          if (!p || !acceleration)
            return fail(err, MIMIC_E_ARGUMENT, Common::id, "apply: null argument");
          return self(p)->apply(acceleration, dim, dt, err);
        });
      };
      return a;
    }();
    return &table;
  }

  static Registration registration(const char* id, const char* version, const char* summary,
                                   const char* params_toml) {
    return {Common::descriptor(MIMIC_KIND_ROBOT, id, version, summary, params_toml,
                               declared_provides<T>(), declared_needs<T>(), api()),
            [](const mimic_host* host, const char* config, void** out, mimic_error* err) {
              return Common::create("robot", host, config, out, err);
            }};
  }
};

}  // namespace mimic::sdk

/// One robot of a library, for MIMIC_EXPORT_PLUGINS.
#define MIMIC_ROBOT(Class, id, version, summary, params_toml) \
  ::mimic::sdk::RobotExport<Class>::registration(id, version, summary, params_toml)
/// Exports a library holding one C++ robot.
#define MIMIC_EXPORT_ROBOT(Class, id, version, summary, params_toml) \
  MIMIC_EXPORT_PLUGINS(MIMIC_ROBOT(Class, id, version, summary, params_toml))
