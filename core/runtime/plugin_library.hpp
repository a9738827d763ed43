// Loading one plugin library (.so) through Boost.DLL and checking its descriptor
// before anything of it is trusted: ABI major, kind, id, api table.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "mimic/mimic.h"

namespace mimic {

/// One loaded plugin. Keeps its library loaded for as long as it (or any
/// instance created from it, which holds a shared_ptr) is alive.
struct Plugin {
  std::filesystem::path path;
  std::shared_ptr<void> library;  ///< the boost::dll::shared_library, type-erased
  const mimic_plugin* descriptor = nullptr;
  mimic_kind kind = 0;
  std::string id, version, summary, params_toml;
  uint32_t abi_major = 0, abi_minor = 0;

  /// "encoder 'hmm' (/path/mimic_encoder_hmm.so)", for messages.
  std::string describe() const;
};

/// "encoder", "controller", "robot" (or "unknown kind N").
std::string kind_name(mimic_kind kind);
/// Parses "encoder" etc.; throws mimic::Error on anything else.
mimic_kind kind_from_name(const std::string& name);

/// Loads and validates a plugin library. Any problem (missing file, not a
/// shared library, no entry symbol, another ABI major, a malformed
/// descriptor or api table) is one mimic::Error naming the path.
std::shared_ptr<const Plugin> load_plugin(const std::filesystem::path& path);

}  // namespace mimic
