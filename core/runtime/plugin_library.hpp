// Loading one plugin library (.so) through Boost.DLL and checking its factory and every
// descriptor in it before anything of it is trusted: ABI major, kinds, ids, api tables.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/runtime/plugin_file_checks.hpp"
#include "mimic/mimic.h"

namespace mimic {

/// One plugin of a loaded library. Keeps its library loaded for as long as it (or any
/// instance created from it, which holds a shared_ptr) is alive.
struct Plugin {
  std::filesystem::path path;
  std::shared_ptr<void> library;  ///< the boost::dll::shared_library, type-erased
  const mimic_library* factory = nullptr;
  const mimic_plugin* descriptor = nullptr;
  mimic_kind kind = 0;
  std::string id, version, summary, params_toml;
  mimic_capabilities provides = 0, needs = 0;  ///< as declared (default configuration)
  uint32_t abi_major = 0, abi_minor = 0;

  /// "encoder 'hmm' (/path/mimic_encoder_hmm.so)", for messages.
  std::string describe() const;
};

/// "encoder", "controller", "robot" (or "unknown kind N").
std::string kind_name(mimic_kind kind);
/// Parses "encoder" etc.; throws mimic::Error on anything else.
mimic_kind kind_from_name(const std::string& name);
/// "target_position, log_likelihood" for a set of MIMIC_CAP_* bits ("none" when empty).
std::string capability_names(mimic_capabilities caps);

/// Loads and validates a plugin library and returns every plugin it holds. Before it is opened:
/// its permissions and its ELF file (plugin_file_checks.hpp). Any problem (missing file, unsafe
/// permissions, not a whole shared library for this machine, no entry symbol, another ABI major,
/// a malformed factory, descriptor or api table, two plugins of one kind and id) is one
/// mimic::Error naming the path.
std::vector<std::shared_ptr<const Plugin>> load_library(const std::filesystem::path& path,
                                                        const PluginLoadOptions& options = {});

/// The one plugin of a library file (an error naming the ids when it holds several).
std::shared_ptr<const Plugin> load_plugin(const std::filesystem::path& path,
                                          const PluginLoadOptions& options = {});

}  // namespace mimic
