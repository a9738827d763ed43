// Tests load plugins exactly as the host does: through the registry over the
// build tree's plugin folder.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/runtime/handles.hpp"
#include "core/runtime/plugin_probe.hpp"
#include "core/runtime/plugin_registry.hpp"

namespace mimic::test {

/// The registry of the build tree's plugins (scanned once per process), with the probe's cache
/// as the host uses it: ctest runs every test in its own process, and probing every library in
/// a child each time cost about 400 s of the sanitizer suite.
inline const PluginRegistry& build_registry() {
  static const PluginRegistry registry = [] {
    PluginLoadOptions options;
    options.probe_cache = default_probe_cache();
    return PluginRegistry({std::filesystem::path(MIMIC_BUILD_PLUGIN_DIR)}, options);
  }();
  return registry;
}

inline std::shared_ptr<const Plugin> find_plugin(mimic_kind kind, const std::string& id) {
  return build_registry().find(kind, id);
}

/// A robot plugin of the build tree, configured from a TOML table's text.
inline RobotHandle make_robot(const std::string& id, const std::string& config = "") {
  return RobotHandle(find_plugin(MIMIC_KIND_ROBOT, id), config);
}

/// ../shared/data (or $MIMIC_SHARED_DATA); empty when absent.
inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("MIMIC_SHARED_DATA")) return env;
  std::error_code ec;
  const std::filesystem::path p(MIMIC_SHARED_DATA_DIR);
  return std::filesystem::is_directory(p, ec) ? p : std::filesystem::path();
}

}  // namespace mimic::test
