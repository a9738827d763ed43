// A library's factory, descriptors and api tables, checked field by field before the host
// trusts any of them (issue 14, item 3): struct sizes against ABI 2.0's, every pointer read
// through read_foreign (an unreadable one is named, not followed), strings bounded in length
// (id 64 bytes, version 64, summary 4 KiB, the parameter schema 1 MiB), every function pointer
// inside an object the process has loaded before it is called, ids [a-z0-9_]+ and unique per
// kind in the library.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "core/runtime/plugin_library.hpp"

namespace mimic {

/// The plugins `factory` (what the library's entry returned) holds, each keeping `library`
/// alive. Throws mimic::Error naming `path`, the plugin's index and the field at fault.
std::vector<std::shared_ptr<const Plugin>> checked_plugins(const mimic_library* factory,
                                                           const std::filesystem::path& path,
                                                           std::shared_ptr<void> library);

}  // namespace mimic
