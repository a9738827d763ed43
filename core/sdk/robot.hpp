// Writing a robot plugin in C++: derive from mimic::sdk::Robot, give the class a constructor
// taking `const mimic::sdk::Config&`, and export it with
//   MIMIC_EXPORT_ROBOT(MyRobot, "my_id", "1.0.0", "summary", kParamsToml)
// Deriving from RobotKinematics too offers mimic.robot.kinematics/1 (joints, frames,
// kinematics, command modes) and declares MIMIC_CAP_KINEMATICS.
#pragma once

#include <cstring>
#include <type_traits>

#include "core/sdk/boundary.hpp"
#include "core/sdk/config.hpp"
#include "mimic/ext/robot_kinematics.h"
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

/// mimic.robot.kinematics/1 (ext/robot_kinematics.h) in C++. The SDK checks null pointers,
/// struct sizes and that dof equals num_joints() before calling; the [rt] members must not
/// allocate. Throwing members report their message through the boundary.
class RobotKinematics {
 public:
  virtual ~RobotKinematics() = default;
  virtual int num_joints() const noexcept = 0;
  /// Joint `index` in [0, num_joints()); name valid until destroy. Throws out of range.
  virtual mimic_joint joint(int index) const = 0;
  virtual int num_frames() const noexcept = 0;
  /// Frame `index`'s name (valid until destroy), nullptr out of range.
  virtual const char* frame_name(int index) const noexcept = 0;
  /// [rt] q: num_joints() values.
  virtual mimic_status forward_kinematics(const double* q, int frame, mimic_pose& out,
                                          mimic_error* err) noexcept = 0;
  /// [rt] jacobian: 6 x num_joints(), column-major.
  virtual mimic_status jacobian(const double* q, int frame, double* jacobian,
                                mimic_error* err) noexcept = 0;
  /// [main] q, seed: num_joints() values (may alias). Throws for a bad frame or target.
  virtual mimic_ik_result inverse_kinematics(int frame, const mimic_pose& target,
                                             const double* seed, double* q) = 0;
  /// [rt] q and (if not null) qd: num_joints() values.
  virtual mimic_status joint_state(double* q, double* qd, mimic_error* err) const noexcept = 0;
  /// [rt] twist: 6 values or null.
  virtual mimic_status task_state(int frame, mimic_pose& pose, double* twist,
                                  mimic_error* err) noexcept = 0;
  virtual uint32_t command_modes() const noexcept = 0;
  /// [main] One MIMIC_COMMAND_* bit; frame for the task-space mode. Throws if refused.
  virtual void set_command_mode(uint32_t mode, int frame) = 0;
  /// The mode of the next reproduction; frame: the frame it commands in task space, else -1.
  virtual uint32_t command_mode(int& frame) const noexcept = 0;
  /// The frame `index` hangs from (-1: the base; index is in range), for the stick figure.
  virtual int frame_parent(int index) const noexcept = 0;
  /// The steps since the last reset that held joint j at its position, velocity and effort
  /// limit, into the arrays that are not null (num_joints() values each).
  virtual void clamp_counts(int64_t* position, int64_t* velocity, int64_t* effort) const = 0;
};

template <class T>
const void* robot_extension(const char* id) noexcept {
  if constexpr (std::is_base_of_v<RobotKinematics, T>) {
    using C = ExportCommon<T>;
    static const mimic_robot_kinematics table = [] {
      mimic_robot_kinematics k{};
      k.struct_size = sizeof k;
      k.num_joints = [](void* p) -> int32_t { return p ? static_cast<T*>(p)->num_joints() : 0; };
      k.joint = [](void* p, int32_t index, mimic_joint* out, mimic_error* err) {
        return guarded(err, C::id, "joint", [&] {
          if (!p || !out || out->struct_size < sizeof(uint32_t))
            throw Error("null or unsized argument");
          T* t = static_cast<T*>(p);
          if (index < 0 || index >= t->num_joints())
            throw Error("joint " + std::to_string(index) + " is out of range [0, " +
                        std::to_string(t->num_joints()) + ")");
          mimic_joint j = t->joint(index);
          j.struct_size = sizeof j;
          copy_sized(out, j);
        });
      };
      k.num_frames = [](void* p) -> int32_t { return p ? static_cast<T*>(p)->num_frames() : 0; };
      k.frame_name = [](void* p, int32_t index) -> const char* {
        return p ? static_cast<T*>(p)->frame_name(index) : nullptr;
      };
      k.forward_kinematics = [](void* p, const double* q, int32_t dof, int32_t frame,
                                mimic_pose* out, mimic_error* err) noexcept -> mimic_status {
        if (!p || !q || !out || out->struct_size < sizeof(mimic_pose))
          return fail(err, MIMIC_E_ARGUMENT, C::id, "forward_kinematics: null or unsized argument");
        T* t = static_cast<T*>(p);
        if (dof != t->num_joints())
          return fail(err, MIMIC_E_ARGUMENT, C::id, "forward_kinematics: dof differs");
        return t->forward_kinematics(q, frame, *out, err);
      };
      k.jacobian = [](void* p, const double* q, int32_t dof, int32_t frame, double* jacobian,
                      int32_t rows, int32_t cols, mimic_error* err) noexcept -> mimic_status {
        if (!p || !q || !jacobian)
          return fail(err, MIMIC_E_ARGUMENT, C::id, "jacobian: null argument");
        T* t = static_cast<T*>(p);
        if (dof != t->num_joints() || rows != 6 || cols != t->num_joints())
          return fail(err, MIMIC_E_ARGUMENT, C::id,
                      "jacobian: needs dof = cols = joints, rows = 6");
        return t->jacobian(q, frame, jacobian, err);
      };
      k.inverse_kinematics = [](void* p, int32_t frame, const mimic_pose* target,
                                const double* seed, double* q, int32_t dof, mimic_ik_result* result,
                                mimic_error* err) {
        return guarded(err, C::id, "inverse_kinematics", [&] {
          if (!p || !target || !seed || !q || !result || target->struct_size < sizeof(mimic_pose) ||
              result->struct_size < sizeof(uint32_t))
            throw Error("null or unsized argument");
          T* t = static_cast<T*>(p);
          if (dof != t->num_joints()) throw Error("dof differs from the robot's joints");
          mimic_ik_result r = t->inverse_kinematics(frame, *target, seed, q);
          r.struct_size = sizeof r;
          copy_sized(result, r);
        });
      };
      k.joint_state = [](void* p, double* q, double* qd, int32_t dof,
                         mimic_error* err) noexcept -> mimic_status {
        if (!p || !q) return fail(err, MIMIC_E_ARGUMENT, C::id, "joint_state: null argument");
        const T* t = static_cast<const T*>(p);
        if (dof != t->num_joints())
          return fail(err, MIMIC_E_ARGUMENT, C::id, "joint_state: dof differs");
        return t->joint_state(q, qd, err);
      };
      k.task_state = [](void* p, int32_t frame, mimic_pose* pose, double* twist,
                        mimic_error* err) noexcept -> mimic_status {
        if (!p || !pose || pose->struct_size < sizeof(mimic_pose))
          return fail(err, MIMIC_E_ARGUMENT, C::id, "task_state: null or unsized argument");
        return static_cast<T*>(p)->task_state(frame, *pose, twist, err);
      };
      k.command_modes = [](void* p) -> uint32_t {
        return p ? static_cast<T*>(p)->command_modes() : 0u;
      };
      k.set_command_mode = [](void* p, uint32_t mode, int32_t frame, mimic_error* err) {
        return guarded(err, C::id, "set_command_mode", [&] {
          if (!p) throw Error("null instance");
          static_cast<T*>(p)->set_command_mode(mode, frame);
        });
      };
      k.command_mode = [](void* p, int32_t* frame) -> uint32_t {
        int f = -1;
        const uint32_t mode = p ? static_cast<const T*>(p)->command_mode(f) : 0u;
        if (frame) *frame = f;
        return mode;
      };
      k.clamp_counts = [](void* p, int64_t* position, int64_t* velocity, int64_t* effort,
                          int32_t dof, mimic_error* err) {
        return guarded(err, C::id, "clamp_counts", [&] {
          if (!p) throw Error("null instance");
          const T* t = static_cast<const T*>(p);
          if (dof != t->num_joints()) throw Error("dof differs from the robot's joints");
          t->clamp_counts(position, velocity, effort);
        });
      };
      k.frame_parent = [](void* p, int32_t index) -> int32_t {
        const T* t = static_cast<const T*>(p);
        if (!t || index < 0 || index >= t->num_frames()) return -2;
        return t->frame_parent(index);
      };
      return k;
    }();
    if (id && std::strcmp(id, MIMIC_EXT_ROBOT_KINEMATICS) == 0) return &table;
  }
  (void)id;
  return nullptr;
}

template <class T>
struct RobotExport : ExportCommon<T> {
  using Common = ExportCommon<T>;
  using Common::self;

  static const mimic_robot_api* api() {
    static const mimic_robot_api table = [] {
      mimic_robot_api a{};
      a.struct_size = sizeof(mimic_robot_api);
      a.destroy = [](void* p) { delete static_cast<T*>(p); };
      a.get_extension = [](void*, const char* id) -> const void* { return robot_extension<T>(id); };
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
    const mimic_capabilities ext = std::is_base_of_v<RobotKinematics, T> ? MIMIC_CAP_KINEMATICS : 0;
    return {Common::descriptor(MIMIC_KIND_ROBOT, id, version, summary, params_toml,
                               declared_provides<T>() | ext, declared_needs<T>(), api()),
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
