// Opening plugin libraries in a child process first (issue 14, item 3). dlopen runs a
// library's constructors and resolves its relocations: a corrupt or hostile file on the search
// path can crash the process that opens it, hang it, or end it (a constructor calling exit(0)
// made `mimic run` exit 0 having written nothing). The registry therefore opens every candidate
// in a forked child first, one after the other, and loads in the host only the libraries the
// child opened and validated. A child that dies, exits or stops answering names the library it
// was opening; the probe goes on with the rest in a new child.
//
// This costs one fork and a second dlopen per library on each scan; it does not protect against
// a library that behaves differently the second time.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/runtime/plugin_file_checks.hpp"

namespace mimic {

/// For each file, "" when a child process loaded and validated it (load_library), else why not:
/// the child's error message, or what happened to the child ("crashed (signal 11,
/// Segmentation fault) while being opened"). A child that takes longer than
/// options.probe_timeout over one library is killed.
std::vector<std::string> probe_libraries(const std::vector<std::filesystem::path>& files,
                                         const PluginLoadOptions& options);

}  // namespace mimic
