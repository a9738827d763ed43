// C++ handles over the C ABI: one instance of a plugin, created from its
// configuration, released on destruction. Off-RT calls throw mimic::Error with
// the plugin's message prefixed by its kind, id and path; the real-time calls
// forward the status as is, so the loop can decide what to do.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/data/demonstration.hpp"
#include "core/runtime/plugin_library.hpp"

namespace mimic {

/// progress(stage, done, total, value)
using ProgressFn = std::function<void(const char*, int64_t, int64_t, double)>;

/// Shared part of the three handles: the plugin it came from and the instance.
class PluginInstance {
 public:
  PluginInstance(std::shared_ptr<const Plugin> plugin, mimic_kind expected_kind);
  const Plugin& plugin() const { return *plugin_; }
  const std::string& id() const { return plugin_->id; }
  /// Throws mimic::Error "<describe>: <operation>: <message>" when status != OK.
  void check(mimic_status status, const mimic_error& err, const char* operation) const;

 protected:
  std::shared_ptr<const Plugin> plugin_;
  void* self_ = nullptr;
};

class EncoderHandle : public PluginInstance {
 public:
  EncoderHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml);
  ~EncoderHandle();
  EncoderHandle(const EncoderHandle&) = delete;
  EncoderHandle& operator=(const EncoderHandle&) = delete;

  void fit(const DemoSet& demos, const ProgressFn& progress = {});
  /// velocity may be empty (at rest).
  void reset(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity, double dt);
  /// Real-time: forwards to the plugin's step.
  mimic_status step(const mimic_state& now, double dt, mimic_target& out,
                    mimic_error& err) noexcept {
    return api_->step(self_, &now, dt, &out, &err);
  }
  std::string save();
  void load(std::string_view bytes);
  std::string inspect();
  mimic_encoder_info info();

 private:
  const mimic_encoder_api* api_;
};

class ControllerHandle : public PluginInstance {
 public:
  ControllerHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml);
  ~ControllerHandle();
  ControllerHandle(const ControllerHandle&) = delete;
  ControllerHandle& operator=(const ControllerHandle&) = delete;

  void reset(int dim, double dt);
  /// Real-time.
  mimic_status step(const mimic_state& now, const mimic_target& target, double dt,
                    mimic_command& out, mimic_error& err) noexcept {
    return api_->step(self_, &now, &target, dt, &out, &err);
  }

 private:
  const mimic_controller_api* api_;
};

class RobotHandle : public PluginInstance {
 public:
  RobotHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml);
  ~RobotHandle();
  RobotHandle(const RobotHandle&) = delete;
  RobotHandle& operator=(const RobotHandle&) = delete;

  mimic_robot_info info();
  void reset(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity);
  /// Real-time.
  mimic_status read_state(mimic_state_buffer& out, mimic_error& err) noexcept {
    return api_->read_state(self_, &out, &err);
  }
  /// Real-time.
  mimic_status apply(const double* acceleration, int dim, double dt, mimic_error& err) noexcept {
    return api_->apply(self_, acceleration, dim, dt, &err);
  }

 private:
  const mimic_robot_api* api_;
};

}  // namespace mimic
