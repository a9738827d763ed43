// Finding plugins: the search path and the registry of every plugin found on it.
//
// Search order (first match wins, deterministically):
//   1. --plugin-dir folders, in the order given;
//   2. MIMIC_PLUGIN_PATH, a ':'-separated list of folders;
//   3. the build tree's plugin folder (only for a program running from that build tree);
//   4. the install prefix's plugin folder (<prefix>/lib/mimic/plugins).
// Inside one folder, files named mimic_*.so are read in name order, each opened in a child
// process first (plugin_probe.hpp) and checked before that (plugin_file_checks.hpp).
// A plugin with the kind and id of one found earlier: from an identical file (an installed copy
// of the build tree's), it is ignored; from a different file, the id is a conflict that find()
// refuses to resolve, naming both files, unless PluginLoadOptions::first_plugin_wins (then the
// earlier one wins, with a warning).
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
  /// Scans the folders; never throws for a broken plugin (it is recorded in failures()).
  explicit PluginRegistry(const std::vector<std::filesystem::path>& search_path,
                          const PluginLoadOptions& options = {});

  /// The plugin of this kind with this id, or loaded from this path when `id_or_path`
  /// ends in ".so". Throws mimic::Error naming what is available otherwise.
  std::shared_ptr<const Plugin> find(mimic_kind kind, std::string_view id_or_path) const;

  const std::vector<std::shared_ptr<const Plugin>>& plugins() const { return plugins_; }
  const std::vector<PluginFailure>& failures() const { return failures_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// "encoder 'hmm' is provided by two different files: A and B; ..." for each conflicting id.
  const std::vector<std::string>& conflicts() const { return conflict_messages_; }
  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

 private:
  std::vector<std::filesystem::path> search_path_;
  PluginLoadOptions options_;
  std::vector<std::shared_ptr<const Plugin>> plugins_;
  std::vector<PluginFailure> failures_;
  std::vector<std::string> warnings_;
  /// (kind, id) of each conflict, and its message (conflicts()).
  std::vector<std::pair<mimic_kind, std::string>> conflicting_;
  std::vector<std::string> conflict_messages_;
};

}  // namespace mimic
