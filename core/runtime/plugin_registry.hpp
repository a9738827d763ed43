// Finding plugins: the search path and the registry of every plugin found on it.
//
// Search order (first match wins, deterministically):
//   1. --plugin-dir folders, in the order given;
//   2. MIMIC_PLUGIN_PATH, a ':'-separated list of folders;
//   3. the build tree's plugin folder (only for a program running from that build tree);
//   4. the install prefix's plugin folder (<prefix>/lib/mimic/plugins).
// Inside one folder, files named mimic_*.so are taken in name order, each opened in a child
// process first (plugin_probe.hpp) and checked before that (plugin_file_checks.hpp).
//
// Libraries are opened only when needed (issue 14: every mimic_*.so used to be opened on every
// command, so one library's constructor ran for every pipeline). The registry lists the files;
// find(kind, id) opens, in search order, the files named mimic_<kind>_<id>.so, and only if none
// holds the plugin, every mimic_<kind>_*.so, then every other file (a library may hold plugins
// of several kinds and ids: mimic_robot_arms.so holds icub, wam and hoap3). plugins() opens
// every file (`mimic plugins` lists them all); failures(), warnings() and conflicts() tell of
// the files opened so far.
//
// Once find() has found a plugin in a folder, it also opens every file of the folders before
// that one, so that a plugin earlier on the search path always takes precedence, whatever its
// file's name. A plugin with the kind and id of one found in an earlier folder: from an
// identical file (an installed copy of the build tree's), it is ignored; from a different file,
// the id is a conflict that find() refuses to resolve, naming both files, unless
// PluginLoadOptions::first_plugin_wins (then the earlier one wins, with a warning). A copy in a
// later folder, or another file of the same folder, is seen when it is opened: a copy under
// the plugin's own file name always; another file holding the same id once every file is opened
// (a plugin already handed out is then kept, and the conflict reported in conflicts()).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/runtime/plugin_library.hpp"

namespace mimic {

/// The folders to search, in order, without duplicates or missing folders.
std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& plugin_dirs);

/// A plugin file that could not be loaded, and why.
struct PluginFailure {
  std::filesystem::path path;
  std::string message;
};

class PluginRegistry {
 public:
  /// Lists the folders' plugin files (opening none); never throws for a broken plugin (it is
  /// recorded in failures() when opened).
  explicit PluginRegistry(const std::vector<std::filesystem::path>& search_path,
                          const PluginLoadOptions& options = {});

  /// The plugin of this kind with this id, or loaded from this path when `id_or_path`
  /// ends in ".so". Throws mimic::Error naming what is available otherwise.
  std::shared_ptr<const Plugin> find(mimic_kind kind, std::string_view id_or_path) const;

  /// Every plugin of every file, in search order (opens them all).
  const std::vector<std::shared_ptr<const Plugin>>& plugins() const;
  /// Every file opened so far that could not be loaded.
  const std::vector<PluginFailure>& failures() const { return failures_; }
  /// Plugins shadowed by --first-plugin-wins, among the files opened so far.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// "encoder 'hmm' is provided by two different files: A and B; ..." for each conflicting id
  /// among the files opened so far.
  const std::vector<std::string>& conflicts() const { return conflict_messages_; }
  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }
  /// The files opened so far, in the order they were (for tests: what a pipeline opened).
  const std::vector<std::filesystem::path>& opened() const { return opened_; }

 private:
  struct Found {
    std::shared_ptr<const Plugin> plugin;
    std::size_t file;  ///< index in files_
  };
  /// Opens the files not opened yet that `wanted(index in files_)` accepts (one probe for all).
  template <class Wanted>
  void open_files(Wanted wanted) const;
  void open_all() const;
  void add(std::shared_ptr<const Plugin> plugin, std::size_t file) const;
  const Found* lookup(mimic_kind kind, const std::string& id) const;

  std::vector<std::filesystem::path> search_path_;
  PluginLoadOptions options_;
  std::vector<std::filesystem::path> files_;  ///< every candidate, in search order
  std::vector<std::size_t> folder_;           ///< each file's folder, its index in search_path_
  // What opening the files found; filled as find() and the accessors need (the registry is
  // const to its users and opens lazily: not for use from several threads at once).
  mutable std::vector<bool> is_open_;
  mutable std::vector<std::filesystem::path> opened_;
  mutable std::vector<Found> found_;
  mutable std::vector<std::shared_ptr<const Plugin>> plugins_;  ///< found_, in search order
  mutable std::vector<PluginFailure> failures_;
  mutable std::vector<std::string> warnings_;
  /// (kind, id) of each conflict, and its message (conflicts()).
  mutable std::vector<std::pair<mimic_kind, std::string>> conflicting_;
  mutable std::vector<std::string> conflict_messages_;
};

}  // namespace mimic
