#include "core/runtime/handles.hpp"

#include <cstring>
#include <exception>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {

namespace {

mimic_error empty_error() {
  mimic_error e;
  e.message[0] = '\0';
  return e;
}

template <class Api>
const Api* api_of(const Plugin& p) {
  return static_cast<const Api*>(p.descriptor->api);
}

}  // namespace

PluginInstance::PluginInstance(std::shared_ptr<const Plugin> plugin, mimic_kind expected_kind)
    : plugin_(std::move(plugin)) {
  if (!plugin_) throw Error("no plugin given");
  if (plugin_->kind != expected_kind)
    throw Error(plugin_->describe() + ": is not a " + kind_name(expected_kind) + " plugin");
}

void PluginInstance::check(mimic_status status, const mimic_error& err,
                           const char* operation) const {
  if (status == MIMIC_OK) return;
  std::string message(err.message, strnlen(err.message, sizeof err.message));
  if (message.empty()) message = "failed with status " + std::to_string(status) + " and no message";
  const ErrorKind kind =
      (status >= 1 && status <= 6) ? static_cast<ErrorKind>(status) : ErrorKind::internal;
  throw Error(plugin_->describe() + ": " + operation + ": " + message, kind);
}

// ---- encoder ----

EncoderHandle::EncoderHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml)
    : PluginInstance(std::move(plugin), MIMIC_KIND_ENCODER),
      api_(api_of<mimic_encoder_api>(*plugin_)) {
  mimic_error err = empty_error();
  check(api_->create(config_toml.c_str(), &self_, &err), err, "create");
  if (!self_) throw Error(plugin_->describe() + ": create returned no instance");
}

EncoderHandle::~EncoderHandle() { api_->destroy(self_); }

void EncoderHandle::fit(const DemoSet& demos, const ProgressFn& progress) {
  std::vector<mimic_demo> views;
  views.reserve(demos.size());
  for (const Demonstration& d : demos.demos)
    views.push_back({d.length(), d.t.data(), d.position.data(), d.velocity.data()});
  mimic_demo_set set{sizeof(mimic_demo_set), demos.dim(), static_cast<int64_t>(views.size()),
                     views.data()};
  // The callback never lets an exception into the plugin: it is kept and rethrown after fit.
  struct Context {
    const ProgressFn* fn;
    std::exception_ptr error;
  } context{&progress, nullptr};
  mimic_progress p{&context,
                   [](void* c, const char* stage, int64_t done, int64_t total, double value) {
                     auto* ctx = static_cast<Context*>(c);
                     if (!*ctx->fn || ctx->error) return;
                     try {
                       (*ctx->fn)(stage ? stage : "", done, total, value);
                     } catch (...) {
                       ctx->error = std::current_exception();
                     }
                   }};
  mimic_error err = empty_error();
  const mimic_status status = api_->fit(self_, &set, &p, &err);
  if (context.error) std::rethrow_exception(context.error);
  check(status, err, "fit");
}

void EncoderHandle::reset(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                          double dt) {
  mimic_state s{static_cast<int32_t>(position.size()), position.data(),
                velocity.size() ? velocity.data() : nullptr, 0.0};
  mimic_error err = empty_error();
  check(api_->reset(self_, &s, dt, &err), err, "reset");
}

namespace {
/// A mimic_writer callback: never throws into the plugin, reports failure as non-zero.
int32_t append_to_string(void* context, const char* bytes, size_t size) noexcept {
  try {
    static_cast<std::string*>(context)->append(bytes, size);
    return 0;
  } catch (...) {
    return 1;
  }
}
}  // namespace

std::string EncoderHandle::save() {
  std::string out;
  mimic_writer w{&out, append_to_string};
  mimic_error err = empty_error();
  check(api_->save(self_, &w, &err), err, "save");
  return out;
}

void EncoderHandle::load(std::string_view bytes) {
  mimic_error err = empty_error();
  check(api_->load(self_, bytes.data(), bytes.size(), &err), err, "load");
}

std::string EncoderHandle::inspect() {
  std::string out;
  mimic_writer w{&out, append_to_string};
  mimic_error err = empty_error();
  check(api_->inspect(self_, &w, &err), err, "inspect");
  return out;
}

mimic_encoder_info EncoderHandle::info() {
  mimic_encoder_info i{};
  i.struct_size = sizeof i;
  mimic_error err = empty_error();
  check(api_->info(self_, &i, &err), err, "info");
  return i;
}

// ---- controller ----

ControllerHandle::ControllerHandle(std::shared_ptr<const Plugin> plugin,
                                   const std::string& config_toml)
    : PluginInstance(std::move(plugin), MIMIC_KIND_CONTROLLER),
      api_(api_of<mimic_controller_api>(*plugin_)) {
  mimic_error err = empty_error();
  check(api_->create(config_toml.c_str(), &self_, &err), err, "create");
  if (!self_) throw Error(plugin_->describe() + ": create returned no instance");
}

ControllerHandle::~ControllerHandle() { api_->destroy(self_); }

void ControllerHandle::reset(int dim, double dt) {
  mimic_error err = empty_error();
  check(api_->reset(self_, dim, dt, &err), err, "reset");
}

// ---- robot ----

RobotHandle::RobotHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml)
    : PluginInstance(std::move(plugin), MIMIC_KIND_ROBOT), api_(api_of<mimic_robot_api>(*plugin_)) {
  mimic_error err = empty_error();
  check(api_->create(config_toml.c_str(), &self_, &err), err, "create");
  if (!self_) throw Error(plugin_->describe() + ": create returned no instance");
}

RobotHandle::~RobotHandle() { api_->destroy(self_); }

mimic_robot_info RobotHandle::info() {
  mimic_robot_info i{};
  i.struct_size = sizeof i;
  mimic_error err = empty_error();
  check(api_->info(self_, &i, &err), err, "info");
  return i;
}

void RobotHandle::reset(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity) {
  mimic_state s{static_cast<int32_t>(position.size()), position.data(),
                velocity.size() ? velocity.data() : nullptr, 0.0};
  mimic_error err = empty_error();
  check(api_->reset(self_, &s, &err), err, "reset");
}

}  // namespace mimic
