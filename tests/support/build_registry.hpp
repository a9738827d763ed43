// The build tree's plugins, found exactly as the host finds them: the registry over the build's
// plugin folder, with the probe's cache as the host uses it. Shared by the tests and the fuzz
// targets (no gtest here).
#pragma once

#include <filesystem>

#include "core/runtime/plugin_probe.hpp"
#include "core/runtime/plugin_registry.hpp"

namespace mimic::test {

/// Scanned once per process. ctest runs every test in its own process, and probing every
/// library in a child each time cost about 400 s of the sanitizer suite: hence the cache.
inline const PluginRegistry& build_registry() {
  static const PluginRegistry registry = [] {
    PluginLoadOptions options;
    options.probe_cache = default_probe_cache();
    return PluginRegistry({std::filesystem::path(MIMIC_BUILD_PLUGIN_DIR)}, options);
  }();
  return registry;
}

}  // namespace mimic::test
