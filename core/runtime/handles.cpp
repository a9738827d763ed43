#include "core/runtime/handles.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>
#include <cstring>
#include <exception>
#include <vector>

#include "core/common/error.hpp"
#include "core/runtime/cancellation.hpp"

#ifndef MIMIC_VERSION
#define MIMIC_VERSION "0.0.0"
#endif

namespace mimic {

struct HostContext {
  mimic_host table{};
  std::string plugin_path;
  std::string label;                     ///< "hmm", prefixes the plugin's log lines
  const ProgressFn* progress = nullptr;  ///< set during fit only
  std::exception_ptr error;              ///< raised by the progress callback, rethrown after
};

namespace {

mimic_error empty_error() {
  mimic_error e;
  e.message[0] = '\0';
  return e;
}

HostContext& context_of(const mimic_host* h) { return *static_cast<HostContext*>(h->context); }

// The host table's functions. None lets an exception into the plugin.
void host_log(const mimic_host* h, int32_t level, const char* message) noexcept {
  try {
    const auto l = level <= MIMIC_LOG_DEBUG     ? spdlog::level::debug
                   : level == MIMIC_LOG_INFO    ? spdlog::level::info
                   : level == MIMIC_LOG_WARNING ? spdlog::level::warn
                                                : spdlog::level::err;
    spdlog::log(l, "{}: {}", context_of(h).label, message ? message : "");
  } catch (...) {
  }
}

int32_t host_progress(const mimic_host* h, const char* stage, int64_t done, int64_t total,
                      double value) noexcept {
  HostContext& c = context_of(h);
  if (c.progress && *c.progress && !c.error) {
    try {
      (*c.progress)(stage ? stage : "", done, total, value);
    } catch (...) {
      c.error = std::current_exception();
    }
  }
  return (cancel_requested() || c.error) ? 1 : 0;
}

int32_t host_cancelled(const mimic_host*) noexcept { return cancel_requested() ? 1 : 0; }

const void* host_get_extension(const mimic_host*, const char*) noexcept { return nullptr; }

template <class Api>
const Api* api_of(const Plugin& p) {
  return static_cast<const Api*>(p.descriptor->api);
}

/// A mimic_writer callback: never throws into the plugin, reports failure as non-zero.
int32_t append_to_string(void* context, const char* bytes, size_t size) noexcept {
  try {
    static_cast<std::string*>(context)->append(bytes, size);
    return 0;
  } catch (...) {
    return 1;
  }
}

/// The ABI view of one demonstration (valid while `d` lives).
mimic_demo demo_view(const Demonstration& d) {
  mimic_demo v{};
  v.struct_size = sizeof v;
  v.length = d.length();
  v.t = d.t.data();
  v.position = d.position.data();
  v.velocity = d.velocity.data();
  return v;
}

mimic_writer string_writer(std::string& out) {
  mimic_writer w{};
  w.struct_size = sizeof w;
  w.context = &out;
  w.write = append_to_string;
  return w;
}

mimic_state state_view(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity) {
  mimic_state s{};
  s.struct_size = sizeof s;
  s.dim = static_cast<int32_t>(position.size());
  s.position = position.data();
  s.velocity = velocity.size() ? velocity.data() : nullptr;
  return s;
}

}  // namespace

PluginInstance::PluginInstance(std::shared_ptr<const Plugin> plugin, mimic_kind expected_kind)
    : plugin_(std::move(plugin)) {
  if (!plugin_) throw Error("no plugin given");
  if (plugin_->kind != expected_kind)
    throw Error(plugin_->describe() + ": is not a " + kind_name(expected_kind) + " plugin");
  host_ = std::make_unique<HostContext>();
  host_->plugin_path = plugin_->path.string();
  host_->label = plugin_->id;
  mimic_host& t = host_->table;
  t.struct_size = sizeof t;
  t.abi_major = MIMIC_ABI_MAJOR;
  t.abi_minor = MIMIC_ABI_MINOR;
  t.name = "mimic";
  t.version = MIMIC_VERSION;
  t.plugin_path = host_->plugin_path.c_str();
  t.context = host_.get();
  t.log = host_log;
  t.progress = host_progress;
  t.cancelled = host_cancelled;
  t.get_extension = host_get_extension;
}

PluginInstance::~PluginInstance() {
  if (destroy_) destroy_(self_);
}

void PluginInstance::create(const std::string& config_toml) {
  mimic_error err = empty_error();
  check(plugin_->factory->create(plugin_->kind, plugin_->id.c_str(), &host_->table,
                                 config_toml.c_str(), &self_, &err),
        err, "create");
  if (!self_) throw Error(plugin_->describe() + ": create returned no instance");
}

void PluginInstance::set_progress(const ProgressFn* progress) {
  host_->progress = progress;
  host_->error = nullptr;
}

void PluginInstance::rethrow_progress_error() {
  host_->progress = nullptr;
  if (auto e = host_->error) {
    host_->error = nullptr;
    std::rethrow_exception(e);
  }
}

std::string PluginInstance::error_text(mimic_status status, const mimic_error& err,
                                       const char* operation) const {
  std::string message(err.message, strnlen(err.message, sizeof err.message));
  if (message.empty()) return "failed with status " + std::to_string(status) + " and no message";
  // A plugin's message names itself and the operation ("hmm: fit: ..."), so that it reads alone
  // in any host; this host says both already.
  const std::string own = plugin_->id + ": " + operation + ": ";
  if (message.rfind(own, 0) == 0 && message.size() > own.size()) message.erase(0, own.size());
  return message;
}

void PluginInstance::check(mimic_status status, const mimic_error& err,
                           const char* operation) const {
  if (status == MIMIC_OK) return;
  const ErrorKind kind =
      (status >= 1 && status <= 7) ? static_cast<ErrorKind>(status) : ErrorKind::internal;
  throw Error(plugin_->describe() + ": " + operation + ": " + error_text(status, err, operation),
              kind);
}

mimic_capability_set PluginInstance::capabilities() const {
  mimic_capability_set c{};
  c.struct_size = sizeof c;
  mimic_error err = empty_error();
  check(capabilities_(self_, &c, &err), err, "capabilities");
  return c;
}

const void* PluginInstance::extension(const char* id) const { return get_extension_(self_, id); }

// ---- encoder ----

EncoderHandle::EncoderHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml)
    : PluginInstance(std::move(plugin), MIMIC_KIND_ENCODER),
      api_(api_of<mimic_encoder_api>(*plugin_)) {
  bind(*api_);
  create(config_toml);
}

void EncoderHandle::fit(const DemoSet& demos, const ProgressFn& progress) {
  std::vector<mimic_demo> views;
  views.reserve(demos.size());
  for (const Demonstration& d : demos.demos) views.push_back(demo_view(d));
  mimic_demo_set set{};
  set.struct_size = sizeof set;
  set.dim = demos.dim();
  set.count = static_cast<int64_t>(views.size());
  set.demo_stride = sizeof(mimic_demo);
  set.demos = views.data();
  // The callback never lets an exception into the plugin: it is kept and rethrown after fit.
  set_progress(&progress);
  mimic_error err = empty_error();
  const mimic_status status = api_->fit(self_, &set, &err);
  rethrow_progress_error();
  check(status, err, "fit");
}

void EncoderHandle::reset(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity,
                          double dt) {
  const mimic_state s = state_view(position, velocity);
  mimic_error err = empty_error();
  check(api_->reset(self_, &s, dt, &err), err, "reset");
}

std::string EncoderHandle::save() {
  std::string out;
  const mimic_writer w = string_writer(out);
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
  const mimic_writer w = string_writer(out);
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

std::optional<std::vector<LinearState>> EncoderHandle::linear_states() {
  const auto* ext =
      static_cast<const mimic_encoder_state_space*>(extension(MIMIC_EXT_ENCODER_STATE_SPACE));
  if (!ext) return std::nullopt;
  if (ext->struct_size < sizeof(mimic_encoder_state_space) || !ext->num_states || !ext->state)
    throw Error(plugin_->describe() + ": " MIMIC_EXT_ENCODER_STATE_SPACE " table is malformed");
  const int D = info().dim;
  const int K = ext->num_states(self_);
  if (K < 1) throw Error(plugin_->describe() + ": state_space: no states");
  std::vector<LinearState> out;
  for (int i = 0; i < K; ++i) {
    LinearState s;
    s.mean.resize(2 * D);
    s.covariance.resize(2 * D, 2 * D);
    s.A.resize(D, D);
    s.b.resize(D);
    s.P.resize(D, D);
    s.Q.resize(D, D);
    s.r.resize(D);
    mimic_linear_state v{};
    v.struct_size = sizeof v;
    v.dim = D;
    v.mean = s.mean.data();
    v.covariance = s.covariance.data();
    v.A = s.A.data();
    v.b = s.b.data();
    v.P = s.P.data();
    v.Q = s.Q.data();
    v.r = s.r.data();
    mimic_error err = empty_error();
    check(ext->state(self_, i, &v, &err), err, "state_space.state");
    s.weight = v.weight;
    out.push_back(std::move(s));
  }
  return out;
}

Eigen::VectorXd EncoderHandle::field_velocity(const Eigen::VectorXd& x) {
  const auto* ext =
      static_cast<const mimic_encoder_state_space*>(extension(MIMIC_EXT_ENCODER_STATE_SPACE));
  if (!ext || !ext->velocity)
    throw Error(plugin_->describe() + ": offers no " MIMIC_EXT_ENCODER_STATE_SPACE,
                ErrorKind::unsupported);
  Eigen::VectorXd v(x.size());
  mimic_error err = empty_error();
  check(ext->velocity(self_, x.data(), static_cast<int32_t>(x.size()), v.data(), &err), err,
        "state_space.velocity");
  return v;
}

std::optional<double> EncoderHandle::score(const Demonstration& trajectory) {
  const auto* ext = static_cast<const mimic_encoder_score*>(extension(MIMIC_EXT_ENCODER_SCORE));
  if (!ext) return std::nullopt;
  if (ext->struct_size < sizeof(mimic_encoder_score) || !ext->score)
    throw Error(plugin_->describe() + ": " MIMIC_EXT_ENCODER_SCORE " table is malformed");
  const mimic_demo v = demo_view(trajectory);
  mimic_score s{};
  s.struct_size = sizeof s;
  mimic_error err = empty_error();
  check(ext->score(self_, &v, trajectory.dim(), &s, &err), err, "score");
  return s.log_likelihood;
}

const mimic_encoder_task_parameters* EncoderHandle::task_parameters() {
  if (task_parameters_) return task_parameters_;
  const auto* ext = static_cast<const mimic_encoder_task_parameters*>(
      extension(MIMIC_EXT_ENCODER_TASK_PARAMETERS));
  if (!ext)
    throw Error(plugin_->describe() + ": offers no " MIMIC_EXT_ENCODER_TASK_PARAMETERS,
                ErrorKind::unsupported);
  if (ext->struct_size < sizeof(mimic_encoder_task_parameters) || !ext->set_demo_frames ||
      !ext->set_frames || !ext->update_frame)
    throw Error(plugin_->describe() + ": " MIMIC_EXT_ENCODER_TASK_PARAMETERS " table is malformed");
  task_parameters_ = ext;
  return ext;
}

namespace {
/// The ABI views of frames (valid while `frames` lives).
std::vector<mimic_frame> frame_views(const std::vector<EncoderHandle::Frame>& frames) {
  std::vector<mimic_frame> views;
  for (const auto& f : frames) {
    mimic_frame v{};
    v.struct_size = sizeof v;
    v.dim = static_cast<int32_t>(f.b.size());
    v.A = f.A.data();
    v.b = f.b.data();
    views.push_back(v);
  }
  return views;
}
mimic_frame_set frame_set(const std::vector<mimic_frame>& views) {
  mimic_frame_set s{};
  s.struct_size = sizeof s;
  s.count = static_cast<int32_t>(views.size());
  s.frame_stride = sizeof(mimic_frame);
  s.frames = views.data();
  return s;
}
}  // namespace

void EncoderHandle::set_demo_frames(const std::vector<std::vector<Frame>>& per_demo) {
  const auto* ext = task_parameters();
  std::vector<std::vector<mimic_frame>> views;
  std::vector<mimic_frame_set> sets;
  for (const auto& frames : per_demo) views.push_back(frame_views(frames));
  for (const auto& v : views) sets.push_back(frame_set(v));
  mimic_error err = empty_error();
  check(ext->set_demo_frames(self_, sets.data(), static_cast<int64_t>(sets.size()),
                             sizeof(mimic_frame_set), &err),
        err, "set_demo_frames");
}

void EncoderHandle::set_frames(const std::vector<Frame>& frames) {
  const auto* ext = task_parameters();
  const auto views = frame_views(frames);
  const mimic_frame_set set = frame_set(views);
  mimic_error err = empty_error();
  check(ext->set_frames(self_, &set, &err), err, "set_frames");
}

mimic_status EncoderHandle::update_frame(int index, const Frame& frame, mimic_error& err) noexcept {
  if (!task_parameters_) {  // set_frames looks the extension up; no allocation here
    std::snprintf(err.message, sizeof err.message,
                  "%s: update_frame: call set_frames first (the reproduction's frames)",
                  plugin_->id.c_str());
    return MIMIC_E_STATE;
  }
  mimic_frame v{};
  v.struct_size = sizeof v;
  v.dim = static_cast<int32_t>(frame.b.size());
  v.A = frame.A.data();
  v.b = frame.b.data();
  return task_parameters_->update_frame(self_, index, &v, &err);
}

// ---- controller ----

ControllerHandle::ControllerHandle(std::shared_ptr<const Plugin> plugin,
                                   const std::string& config_toml)
    : PluginInstance(std::move(plugin), MIMIC_KIND_CONTROLLER),
      api_(api_of<mimic_controller_api>(*plugin_)) {
  bind(*api_);
  create(config_toml);
}

void ControllerHandle::reset(int dim, double dt) {
  mimic_error err = empty_error();
  check(api_->reset(self_, dim, dt, &err), err, "reset");
}

std::optional<mimic_gain_range> ControllerHandle::gain_range(double dt) {
  const auto* ext =
      static_cast<const mimic_controller_gain_range*>(extension(MIMIC_EXT_CONTROLLER_GAIN_RANGE));
  if (!ext) return std::nullopt;
  if (ext->struct_size < sizeof(mimic_controller_gain_range) || !ext->gain_range)
    throw Error(plugin_->describe() + ": " MIMIC_EXT_CONTROLLER_GAIN_RANGE " table is malformed");
  mimic_gain_range g{};
  g.struct_size = sizeof g;
  mimic_error err = empty_error();
  check(ext->gain_range(self_, dt, &g, &err), err, "gain_range");
  return g;
}

void ControllerHandle::set_time_scale(double duration, double sample_interval) {
  const auto* ext =
      static_cast<const mimic_controller_time_scale*>(extension(MIMIC_EXT_CONTROLLER_TIME_SCALE));
  if (!ext) return;
  if (ext->struct_size < sizeof(mimic_controller_time_scale) || !ext->set_time_scale)
    throw Error(plugin_->describe() + ": " MIMIC_EXT_CONTROLLER_TIME_SCALE " table is malformed");
  mimic_time_scale scale{};
  scale.struct_size = sizeof scale;
  scale.duration = duration;
  scale.sample_interval = sample_interval;
  mimic_error err = empty_error();
  check(ext->set_time_scale(self_, &scale, &err), err, "set_time_scale");
}

// ---- robot ----

RobotHandle::RobotHandle(std::shared_ptr<const Plugin> plugin, const std::string& config_toml)
    : PluginInstance(std::move(plugin), MIMIC_KIND_ROBOT), api_(api_of<mimic_robot_api>(*plugin_)) {
  bind(*api_);
  create(config_toml);
}

mimic_robot_info RobotHandle::info() {
  mimic_robot_info i{};
  i.struct_size = sizeof i;
  mimic_error err = empty_error();
  check(api_->info(self_, &i, &err), err, "info");
  return i;
}

void RobotHandle::reset(const Eigen::VectorXd& position, const Eigen::VectorXd& velocity) {
  const mimic_state s = state_view(position, velocity);
  mimic_error err = empty_error();
  check(api_->reset(self_, &s, &err), err, "reset");
}

void check_compatible(const EncoderHandle& encoder, const ControllerHandle& controller) {
  const mimic_capabilities provides = encoder.capabilities().provides;
  const mimic_capabilities needs = controller.capabilities().needs;
  const mimic_capabilities missing = needs & ~provides;
  if (missing)
    throw Error(controller.plugin().describe() + " needs " + capability_names(missing) +
                ", which " + encoder.plugin().describe() + " does not provide (it provides " +
                capability_names(provides) + ")");
}

}  // namespace mimic
