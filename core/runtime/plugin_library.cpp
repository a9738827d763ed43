#include "core/runtime/plugin_library.hpp"

#include <dlfcn.h>

#include <boost/dll/shared_library.hpp>
#include <cstddef>
#include <exception>

#include "core/common/error.hpp"
#include "core/runtime/plugin_descriptor_checks.hpp"

namespace mimic {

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
  return checked_plugins(f, path, library);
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
