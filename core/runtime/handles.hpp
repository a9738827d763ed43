// C++ handles over the C ABI: one instance of a plugin, created through its library's
// factory with a host table of its own (log, progress, cancellation, its path), released on
// destruction. Off-RT calls throw mimic::Error with the plugin's message prefixed by its
// kind, id and path; the real-time calls forward the status as is, so the loop can decide
// what to do. Extensions are reached here and nowhere else.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/runtime/plugin_library.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// progress(stage, done, total, value)
using ProgressFn = std::function<void(const char*, int64_t, int64_t, double)>;

/// The host table of one instance and what it points to (defined in handles.cpp).
struct HostContext;

/// Shared part of the three handles: the plugin it came from and the instance.
class PluginInstance {
 public:
  PluginInstance(std::shared_ptr<const Plugin> plugin, mimic_kind expected_kind);
  ~PluginInstance();
  PluginInstance(const PluginInstance&) = delete;
  PluginInstance& operator=(const PluginInstance&) = delete;

  const Plugin& plugin() const { return *plugin_; }
  const std::string& id() const { return plugin_->id; }
  /// Throws mimic::Error "<describe>: <operation>: <message>" when status != OK.
  void check(mimic_status status, const mimic_error& err, const char* operation) const;
  /// The plugin's message of a failed call, without the "<id>: <operation>: " it starts with
  /// (the host names both), or "status N" when it gave none.
  std::string error_text(mimic_status status, const mimic_error& err, const char* operation) const;
  /// The instance's capabilities with its configuration.
  mimic_capability_set capabilities() const;
  /// The extension `id`, or nullptr.
  const void* extension(const char* id) const;
  /// The plugin's instance pointer, the `self` of an extension's functions.
  const void* instance() const { return self_; }

 protected:
  /// Keeps the common head of a kind's api table (destroy, get_extension, capabilities).
  template <class Api>
  void bind(const Api& api) {
    destroy_ = api.destroy;
    get_extension_ = api.get_extension;
    capabilities_ = api.capabilities;
  }
  /// Creates the instance through the library's factory.
  void create(const std::string& config_toml);
  void set_progress(const ProgressFn* progress);
  /// Rethrows an exception the progress callback raised (kept out of the plugin).
  void rethrow_progress_error();

  std::shared_ptr<const Plugin> plugin_;
  void* self_ = nullptr;
  // The common head of the three api tables.
  void (*destroy_)(void*) = nullptr;
  const void* (*get_extension_)(void*, const char*) = nullptr;
  mimic_status (*capabilities_)(void*, mimic_capability_set*, mimic_error*) = nullptr;

 private:
  std::unique_ptr<HostContext> host_;
};

/// One state of mimic.encoder.state_space/1, in Eigen form.
struct LinearState {
  double weight = 0.0;
  Eigen::VectorXd mean;        ///< 2D
  Eigen::MatrixXd covariance;  ///< 2D x 2D
  Eigen::MatrixXd A;           ///< ẋ = A x + b
  Eigen::VectorXd b;
  Eigen::MatrixXd P, Q;  ///< x̂ = P x + Q ẋ + r
  Eigen::VectorXd r;
};

/// An encoder step's output over caller-owned buffers: x̂ and ẋ̂ (dim each) and up to
/// `weights_capacity` activation weights (none when weights is null).
inline mimic_target target_over(int dim, double* position, double* velocity, double* weights,
                                int weights_capacity) {
  mimic_target t{};
  t.struct_size = sizeof t;
  t.dim = dim;
  t.position = position;
  t.velocity = velocity;
  t.weights = weights;
  t.weights_capacity = weights ? weights_capacity : 0;
  return t;
}

class EncoderHandle : public PluginInstance {
 public:
  EncoderHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml);

  /// Throws mimic::Error of kind `cancelled` when the host's stop was requested meanwhile.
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

  /// mimic.encoder.state_space/1: every state, or nullopt when the encoder has no such view.
  std::optional<std::vector<LinearState>> linear_states();
  /// f(x) of the model's autonomous dynamics; needs the state-space extension.
  Eigen::VectorXd field_velocity(const Eigen::VectorXd& x);
  /// mimic.encoder.score/1: log p(trajectory | model), or nullopt without the extension.
  std::optional<double> score(const Demonstration& trajectory);

  /// mimic.encoder.task_parameters/1 (throws mimic::Error(unsupported) without it).
  struct Frame {
    Eigen::MatrixXd A;  ///< D x D orientation
    Eigen::VectorXd b;  ///< D position
  };
  void set_demo_frames(const std::vector<std::vector<Frame>>& per_demo);
  void set_frames(const std::vector<Frame>& frames);
  /// Real-time: forwards to the plugin (A and b must outlive the call only).
  mimic_status update_frame(int index, const Frame& frame, mimic_error& err) noexcept;

 private:
  const mimic_encoder_task_parameters* task_parameters();

  const mimic_encoder_api* api_;
  const mimic_encoder_task_parameters* task_parameters_ = nullptr;
};

class ControllerHandle : public PluginInstance {
 public:
  ControllerHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml);

  void reset(int dim, double dt);
  /// Real-time.
  mimic_status step(const mimic_state& now, const mimic_target& target, double dt,
                    mimic_command& out, mimic_error& err) noexcept {
    return api_->step(self_, &now, &target, dt, &out, &err);
  }
  /// mimic.controller.gain_range/1 at dt, or nullopt without the extension.
  std::optional<mimic_gain_range> gain_range(double dt);
  /// mimic.controller.time_scale/1, when the controller has it (else nothing to do): the
  /// demonstrations' mean duration and median sample interval (s).
  void set_time_scale(double duration, double sample_interval);

 private:
  const mimic_controller_api* api_;
};

class RobotHandle : public PluginInstance {
 public:
  RobotHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml);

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

/// Throws mimic::Error naming both plugins when the encoder does not provide what the
/// controller needs (their instances' capabilities, i.e. with their configurations).
void check_compatible(const EncoderHandle& encoder, const ControllerHandle& controller);

}  // namespace mimic
