// Writing a robot plugin in C++: derive from mimic::sdk::Robot, give the class a
// constructor taking `const mimic::sdk::Config&`, and export it with
//   MIMIC_EXPORT_ROBOT(MyRobot, "my_id", "1.0.0", "summary", kParamsToml)
// Kinematics are optional: declare them in the class and they are exported;
// otherwise the api table's entries are NULL.
#pragma once

#include <type_traits>

#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "mimic/robot.h"

namespace mimic::sdk {

/// Base class of C++ robots.
class Robot {
 public:
  virtual ~Robot() = default;
  virtual mimic_robot_info info() const = 0;
  /// dim doubles each; valid after reset. May throw.
  virtual void limits(double* lower, double* upper, int dim) const = 0;
  virtual void reset(const mimic_state& start) = 0;
  /// Real-time.
  virtual mimic_status read_state(mimic_state_buffer& out, mimic_error* err) const noexcept = 0;
  /// Real-time.
  virtual mimic_status apply(const double* acceleration, int dim, double dt,
                             mimic_error* err) noexcept = 0;
  virtual void forward_kinematics(const double*, double*) const {
    throw Error("forward kinematics not available", ErrorKind::unsupported);
  }
  virtual void jacobian(const double*, double*) const {
    throw Error("Jacobian not available", ErrorKind::unsupported);
  }
  virtual void inverse_kinematics(const double*, double*) const {
    throw Error("inverse kinematics not available", ErrorKind::unsupported);
  }
};

template <class T, const char* Id>
struct RobotExport : ExportCommon<T> {
  using ExportCommon<T>::params;
  using ExportCommon<T>::self;
  using KinematicsFn = void (Robot::*)(const double*, double*) const;
  static mimic_robot_api make(const char* params_toml) {
    params = params_toml ? params_toml : "";
    mimic_robot_api api{};
    api.struct_size = sizeof(mimic_robot_api);
    api.create = [](const char* config, void** out, mimic_error* err) {
      return guarded(err, Id, "create", [&] {
        if (!out) throw Error("no output pointer");
        *out = new T(Config(config ? config : "", "robot", params));
      });
    };
    api.destroy = [](void* p) { delete static_cast<T*>(p); };
    api.info = [](void* p, mimic_robot_info* info, mimic_error* err) {
      return guarded(err, Id, "info", [&] {
        if (!p || !info) throw Error("null argument");
        if (info->struct_size < sizeof(uint32_t)) throw Error("info struct_size not set");
        copy_sized(info, self(p)->info());
      });
    };
    api.limits = [](void* p, double* lower, double* upper, int32_t dim, mimic_error* err) {
      return guarded(err, Id, "limits", [&] {
        if (!p || !lower || !upper) throw Error("null argument");
        self(p)->limits(lower, upper, dim);
      });
    };
    api.reset = [](void* p, const mimic_state* start, mimic_error* err) {
      return guarded(err, Id, "reset", [&] {
        if (!p || !start || !start->position || start->dim <= 0) throw Error("null argument");
        self(p)->reset(*start);
      });
    };
    api.read_state = [](void* p, mimic_state_buffer* out, mimic_error* err) {
      return guarded(err, Id, "read_state", [&]() -> mimic_status {
        if (!p || !out || !out->position || !out->velocity)
          return fail(err, MIMIC_E_ARGUMENT, Id, "read_state: null argument");
        return self(p)->read_state(*out, err);
      });
    };
    api.apply = [](void* p, const double* acceleration, int32_t dim, double dt, mimic_error* err) {
      return guarded(err, Id, "apply", [&]() -> mimic_status {
        if (!p || !acceleration) return fail(err, MIMIC_E_ARGUMENT, Id, "apply: null argument");
        return self(p)->apply(acceleration, dim, dt, err);
      });
    };
    // Kinematics are exported only when T declares them (NULL otherwise, as robot.h says).
    if constexpr (!std::is_same_v<decltype(&T::forward_kinematics), KinematicsFn>)
      api.forward_kinematics = [](void* p, const double* q, double* pose, mimic_error* err) {
        return guarded(err, Id, "forward_kinematics",
                       [&] { self(p)->forward_kinematics(q, pose); });
      };
    if constexpr (!std::is_same_v<decltype(&T::jacobian), KinematicsFn>)
      api.jacobian = [](void* p, const double* q, double* j, mimic_error* err) {
        return guarded(err, Id, "jacobian", [&] { self(p)->jacobian(q, j); });
      };
    if constexpr (!std::is_same_v<decltype(&T::inverse_kinematics), KinematicsFn>)
      api.inverse_kinematics = [](void* p, const double* pose, double* q, mimic_error* err) {
        return guarded(err, Id, "inverse_kinematics",
                       [&] { self(p)->inverse_kinematics(pose, q); });
      };
    return api;
  }
};

}  // namespace mimic::sdk

/// Exports a C++ robot class as a mimic plugin (use once per .so).
#define MIMIC_EXPORT_ROBOT(Class, id, version, summary, params_toml)                              \
  MIMIC_SDK_DEFINE_ENTRY(::mimic::sdk::RobotExport, Class, mimic_robot_api, MIMIC_KIND_ROBOT, id, \
                         version, summary, params_toml)
