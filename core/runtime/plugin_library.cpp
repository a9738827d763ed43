#include "core/runtime/plugin_library.hpp"

#include <dlfcn.h>

#include <boost/dll/shared_library.hpp>
#include <cstddef>
#include <exception>

#include "core/common/error.hpp"

namespace mimic {

namespace {

// The sizes of the version-2.0 structs, frozen as "up to the last member of 2.0": a plugin
// of a later minor has larger structs and still loads; a smaller one is malformed.
constexpr uint32_t kLibrarySize20 = offsetof(mimic_library, create) + sizeof(void*);
constexpr uint32_t kPluginSize20 = offsetof(mimic_plugin, api) + sizeof(void*);
constexpr uint32_t kEncoderApiSize20 = offsetof(mimic_encoder_api, info) + sizeof(void*);
constexpr uint32_t kControllerApiSize20 = offsetof(mimic_controller_api, step) + sizeof(void*);
constexpr uint32_t kRobotApiSize20 = offsetof(mimic_robot_api, apply) + sizeof(void*);

std::string version_string(uint32_t major, uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

bool valid_id(const char* id) {
  if (!id || !*id) return false;
  for (const char* p = id; *p; ++p)
    if (!((*p >= 'a' && *p <= 'z') || (*p >= '0' && *p <= '9') || *p == '_')) return false;
  return true;
}

void check_api(const Plugin& p) {
  const std::string where = p.path.string() + ": plugin '" + p.id + "'";
  auto need = [&](bool ok, const char* what) {
    if (!ok) throw Error(where + ": api table lacks " + std::string(what));
  };
  switch (p.kind) {
    case MIMIC_KIND_ENCODER: {
      const auto* a = static_cast<const mimic_encoder_api*>(p.descriptor->api);
      need(a->struct_size >= kEncoderApiSize20, "the fields of ABI 2.0 (struct too small)");
      need(a->destroy && a->get_extension && a->capabilities && a->fit && a->reset && a->step &&
               a->save && a->load && a->inspect && a->info,
           "a required function (destroy, get_extension, capabilities, fit, reset, step, save, "
           "load, inspect, info)");
      break;
    }
    case MIMIC_KIND_CONTROLLER: {
      const auto* a = static_cast<const mimic_controller_api*>(p.descriptor->api);
      need(a->struct_size >= kControllerApiSize20, "the fields of ABI 2.0 (struct too small)");
      need(a->destroy && a->get_extension && a->capabilities && a->reset && a->step,
           "a required function (destroy, get_extension, capabilities, reset, step)");
      break;
    }
    case MIMIC_KIND_ROBOT: {
      const auto* a = static_cast<const mimic_robot_api*>(p.descriptor->api);
      need(a->struct_size >= kRobotApiSize20, "the fields of ABI 2.0 (struct too small)");
      need(a->destroy && a->get_extension && a->capabilities && a->info && a->limits && a->reset &&
               a->read_state && a->apply,
           "a required function (destroy, get_extension, capabilities, info, limits, reset, "
           "read_state, apply)");
      break;
    }
    default:
      throw Error(where + ": unknown plugin kind " + std::to_string(p.kind) +
                  " (expected 1 encoder, 2 controller or 3 robot)");
  }
}

}  // namespace

std::string Plugin::describe() const {
  return kind_name(kind) + " '" + id + "' (" + path.string() + ")";
}

std::string kind_name(mimic_kind kind) {
  switch (kind) {
    case MIMIC_KIND_ENCODER:
      return "encoder";
    case MIMIC_KIND_CONTROLLER:
      return "controller";
    case MIMIC_KIND_ROBOT:
      return "robot";
    default:
      return "unknown kind " + std::to_string(kind);
  }
}

mimic_kind kind_from_name(const std::string& name) {
  if (name == "encoder") return MIMIC_KIND_ENCODER;
  if (name == "controller") return MIMIC_KIND_CONTROLLER;
  if (name == "robot") return MIMIC_KIND_ROBOT;
  throw Error("unknown plugin kind '" + name + "' (expected encoder, controller or robot)");
}

std::string capability_names(mimic_capabilities caps) {
  static const std::pair<mimic_capabilities, const char*> kNames[] = {
      {MIMIC_CAP_TARGET_POSITION, "target_position"},
      {MIMIC_CAP_TARGET_VELOCITY, "target_velocity"},
      {MIMIC_CAP_POSITION_COVARIANCE, "position_covariance"},
      {MIMIC_CAP_VELOCITY_COVARIANCE, "velocity_covariance"},
      {MIMIC_CAP_LOG_LIKELIHOOD, "log_likelihood"},
      {MIMIC_CAP_WEIGHTS, "weights"},
      {MIMIC_CAP_PHASE, "phase"},
      {MIMIC_CAP_STATE_SPACE, "state_space"},
      {MIMIC_CAP_SCORE, "score"},
      {MIMIC_CAP_TASK_PARAMETERS, "task_parameters"},
      {MIMIC_CAP_GAIN_RANGE, "gain_range"},
      {MIMIC_CAP_TIME_SCALE, "time_scale"},
      {MIMIC_CAP_KINEMATICS, "kinematics"}};
  std::string out;
  mimic_capabilities known = 0;
  for (const auto& [bit, name] : kNames) {
    known |= bit;
    if (caps & bit) out += (out.empty() ? "" : ", ") + std::string(name);
  }
  if (caps & ~known) out += (out.empty() ? "" : ", ") + std::string("(unknown bits)");
  return out.empty() ? "none" : out;
}

std::vector<std::shared_ptr<const Plugin>> load_library(const std::filesystem::path& path,
                                                        const PluginLoadOptions& options) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(where + ": no such plugin file", ErrorKind::io);
  // Before dlopen runs any of its code: who may have written it, and is it whole.
  if (!options.allow_unsafe_permissions) check_plugin_permissions(path);
  check_plugin_file(path);

  auto library = std::make_shared<boost::dll::shared_library>();
  try {
    // RTLD_NODELETE: a plugin stays mapped after its last handle closes. Its dependencies may
    // not support unloading (glog and gflags, behind Ceres, register global state when loaded),
    // and a host may still hold a function pointer or a static string of a plugin it released.
    // Boost.DLL passes the bits through to dlopen.
    const auto mode = boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local |
                      static_cast<boost::dll::load_mode::type>(RTLD_NODELETE);
    library->load(boost::dll::fs::path(path.string()), mode);
  } catch (const std::exception& e) {
    throw Error(where + ": cannot load the library: " + e.what(), ErrorKind::io);
  }
  if (!library->has(MIMIC_PLUGIN_ENTRY_SYMBOL))
    throw Error(where + ": not a mimic plugin: no exported symbol '" MIMIC_PLUGIN_ENTRY_SYMBOL "'");

  auto entry = library->get<const mimic_library*()>(MIMIC_PLUGIN_ENTRY_SYMBOL);
  const mimic_library* f = nullptr;
  try {
    f = entry();
  } catch (...) {
    throw Error(where + ": " MIMIC_PLUGIN_ENTRY_SYMBOL "() threw an exception");
  }
  if (!f) throw Error(where + ": " MIMIC_PLUGIN_ENTRY_SYMBOL "() returned no factory");
  // abi_major and abi_minor lead the returned struct in every version (1.x: the descriptor).
  if (f->abi_major != MIMIC_ABI_MAJOR)
    throw Error(where + ": plugin built for mimic ABI " +
                version_string(f->abi_major, f->abi_minor) + " but this host speaks ABI " +
                version_string(MIMIC_ABI_MAJOR, MIMIC_ABI_MINOR) +
                " (majors must match; rebuild the plugin against this mimic's headers)");
  if (f->struct_size < kLibrarySize20)
    throw Error(where + ": factory too small (" + std::to_string(f->struct_size) + " bytes)");
  if (!f->count || !f->descriptor || !f->create)
    throw Error(where + ": factory lacks count, descriptor or create");
  const uint32_t n = f->count();
  if (n == 0) throw Error(where + ": the library holds no plugin");
  if (n > 1024) throw Error(where + ": the library claims " + std::to_string(n) + " plugins");

  std::vector<std::shared_ptr<const Plugin>> out;
  for (uint32_t i = 0; i < n; ++i) {
    const mimic_plugin* d = f->descriptor(i);
    const std::string at = where + ": plugin " + std::to_string(i + 1) + " of " + std::to_string(n);
    if (!d) throw Error(at + ": no descriptor");
    if (d->struct_size < kPluginSize20)
      throw Error(at + ": descriptor too small (" + std::to_string(d->struct_size) + " bytes)");
    if (!valid_id(d->id)) throw Error(at + ": plugin id must be a non-empty [a-z0-9_]+ string");
    if (!d->api) throw Error(where + ": plugin '" + std::string(d->id) + "' has no api table");
    auto p = std::make_shared<Plugin>();
    p->path = std::filesystem::absolute(path);
    p->library = library;
    p->factory = f;
    p->descriptor = d;
    p->kind = d->kind;
    p->id = d->id;
    p->version = d->version ? d->version : "";
    p->summary = d->summary ? d->summary : "";
    p->params_toml = d->params_toml ? d->params_toml : "";
    p->provides = d->provides;
    p->needs = d->needs;
    p->abi_major = f->abi_major;
    p->abi_minor = f->abi_minor;
    check_api(*p);
    for (const auto& q : out)
      if (q->kind == p->kind && q->id == p->id)
        throw Error(where + ": holds two " + kind_name(p->kind) + " plugins named '" + p->id + "'");
    out.push_back(std::move(p));
  }
  return out;
}

std::shared_ptr<const Plugin> load_plugin(const std::filesystem::path& path,
                                          const PluginLoadOptions& options) {
  auto plugins = load_library(path, options);
  if (plugins.size() == 1) return plugins.front();
  std::string ids;
  for (const auto& p : plugins) ids += (ids.empty() ? "" : ", ") + kind_name(p->kind) + " " + p->id;
  throw Error(path.string() + ": holds several plugins (" + ids + "); name one by its id");
}

}  // namespace mimic
