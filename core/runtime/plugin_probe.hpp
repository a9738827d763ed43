// Opening plugin libraries in a child process first (issue 14, item 3). dlopen runs a
// library's constructors and resolves its relocations: a corrupt or hostile file on the search
// path can crash the process that opens it, hang it, or end it (a constructor calling exit(0)
// made `mimic run` exit 0 having written nothing). The registry therefore opens every candidate
// in a forked child first, one after the other, and loads in the host only the libraries the
// child opened and validated. A child that dies, exits or stops answering names the library it
// was opening; the probe goes on with the rest in a new child.
//
// A library the child opened is remembered (PluginLoadOptions::probe_cache, by default
// ~/.cache/mimic/probed-plugins; MIMIC_PLUGIN_PROBE_CACHE names another file, or "off") by its
// path, device, inode, size and modification and change times, and not probed again until one
// of them changes: rewriting, replacing or touching the file changes its change time, which no
// user can set. The cache is read only if it belongs to the user (or root) and no one else may
// write it. A probe costs one fork and a second dlopen per library; it does not protect against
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

/// $MIMIC_PLUGIN_PROBE_CACHE ("off": none), else $XDG_CACHE_HOME/mimic/probed-plugins, else
/// $HOME/.cache/mimic/probed-plugins (none without a home).
std::filesystem::path default_probe_cache();

}  // namespace mimic
