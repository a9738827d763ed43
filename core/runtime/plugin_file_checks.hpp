// Checks on a plugin file made before any of its code runs (issue 14): the loader opens a
// shared library with dlopen, which runs its constructors and resolves its relocations, so a
// truncated, corrupt or planted file could crash or subvert the host just by being on the search
// path.
//
// - check_plugin_file: the file is an ELF shared library for this machine (class, byte order,
//   type, machine), whole (its program headers, segments and section headers lie inside the file)
//   and exports the entry symbol `mimic_plugin_entry`, read from its dynamic symbol table without
//   loading it. A file whose section headers were removed is not refused for that (dlopen does
//   not need them), only its entry symbol is then left to the loader.
// - check_plugin_permissions: as ssh does for keys, the file and its folder must not be writable
//   by group or others and must belong to the user or root; otherwise anyone who can write there
//   can run code as the user. `--allow-unsafe-plugins` (PluginLoadOptions) overrides it.
#pragma once

#include <chrono>
#include <filesystem>

namespace mimic {

struct PluginLoadOptions {
  /// Skip check_plugin_permissions (the host's --allow-unsafe-plugins).
  bool allow_unsafe_permissions = false;
  /// A library whose opening in the probe's child process (plugin_probe.hpp) takes longer than
  /// this is reported as hanging and not loaded.
  std::chrono::milliseconds probe_timeout = std::chrono::seconds(30);
  /// Where the probe remembers the libraries it opened (plugin_probe.hpp); empty: no cache,
  /// every library probed on every scan. The host passes default_probe_cache().
  std::filesystem::path probe_cache;
  /// Two different files on the search path with a plugin of the same kind and id: take the one
  /// found first (the host's --first-plugin-wins) instead of refusing to choose.
  bool first_plugin_wins = false;
};

/// Throws mimic::Error (io) naming the file and what is wrong with it.
void check_plugin_file(const std::filesystem::path& file);

/// Throws mimic::Error (io) naming the file or folder, who may write it, and how to fix it.
void check_plugin_permissions(const std::filesystem::path& file);

}  // namespace mimic
