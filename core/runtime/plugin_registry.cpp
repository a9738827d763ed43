#include "core/runtime/plugin_registry.hpp"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include "core/common/error.hpp"
#include "core/runtime/plugin_probe.hpp"

#ifndef MIMIC_BUILD_PLUGIN_DIR
#define MIMIC_BUILD_PLUGIN_DIR ""
#endif
#ifndef MIMIC_BUILD_DIR
#define MIMIC_BUILD_DIR ""
#endif
#ifndef MIMIC_INSTALL_PLUGIN_DIR
#define MIMIC_INSTALL_PLUGIN_DIR ""
#endif

namespace mimic {

namespace fs = std::filesystem;

namespace {
/// Is `file` inside folder `dir` (both made canonical)?
bool inside(const fs::path& file, const fs::path& dir) {
  if (dir.empty()) return false;
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(file, ec), d = fs::weakly_canonical(dir, ec);
  const auto rel = f.lexically_relative(d);
  return !rel.empty() && *rel.begin() != "..";
}
/// Do the two files hold the same bytes?
bool same_contents(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::equivalent(a, b, ec)) return true;
  if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec) return false;
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  char ba[65536], bb[65536];
  while (fa && fb) {
    fa.read(ba, sizeof ba);
    fb.read(bb, sizeof bb);
    if (fa.gcount() != fb.gcount() || std::memcmp(ba, bb, static_cast<size_t>(fa.gcount())) != 0)
      return false;
  }
  return fa.eof() && fb.eof();
}

}  // namespace

std::vector<fs::path> plugin_search_path(const std::vector<fs::path>& plugin_dirs) {
  std::vector<fs::path> candidates(plugin_dirs.begin(), plugin_dirs.end());
  if (const char* env = std::getenv("MIMIC_PLUGIN_PATH")) {
    std::string_view rest(env);
    while (!rest.empty()) {
      const auto colon = rest.find(':');
      const std::string_view item = rest.substr(0, colon);
      if (!item.empty()) candidates.emplace_back(std::string(item));
      if (colon == std::string_view::npos) break;
      rest.remove_prefix(colon + 1);
    }
  }
  std::error_code ec;
  boost::dll::fs::error_code bec;
  const fs::path exe(boost::dll::program_location(bec).string());
  // The build tree's plugins, only for a program that runs from that build tree (the host and
  // the tests there); an installed mimic never sees the tree it was built in.
  if (!bec && inside(exe, MIMIC_BUILD_DIR)) candidates.emplace_back(MIMIC_BUILD_PLUGIN_DIR);
  // The install prefix, relative to the running executable (<prefix>/bin/mimic), then as
  // configured.
  if (!bec) candidates.push_back(exe.parent_path().parent_path() / "lib" / "mimic" / "plugins");
  candidates.emplace_back(MIMIC_INSTALL_PLUGIN_DIR);

  std::vector<fs::path> out;
  for (const fs::path& c : candidates) {
    if (c.empty() || !fs::is_directory(c, ec)) continue;
    const fs::path canonical = fs::weakly_canonical(c, ec);
    if (std::find(out.begin(), out.end(), canonical) == out.end()) out.push_back(canonical);
  }
  return out;
}

PluginRegistry::PluginRegistry(const std::vector<fs::path>& search_path,
                               const PluginLoadOptions& options)
    : search_path_(search_path), options_(options) {
  for (const fs::path& dir : search_path_) {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("mimic_", 0) == 0 && entry.path().extension() == ".so")
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    files_.insert(files_.end(), files.begin(), files.end());
    folder_.resize(files_.size(), static_cast<std::size_t>(&dir - search_path_.data()));
  }
  is_open_.assign(files_.size(), false);
}

template <class Wanted>
void PluginRegistry::open_files(Wanted wanted) const {
  std::vector<std::size_t> picked;
  std::vector<fs::path> files;
  for (std::size_t k = 0; k < files_.size(); ++k)
    if (!is_open_[k] && wanted(k)) {
      picked.push_back(k);
      files.push_back(files_[k]);
    }
  if (files.empty()) return;
  // Each library is opened in a child process first: one that crashes, hangs or exits while
  // being opened is reported and never opened here.
  const std::vector<std::string> probed = probe_libraries(files, options_);
  for (std::size_t j = 0; j < files.size(); ++j) {
    is_open_[picked[j]] = true;
    opened_.push_back(files[j]);
    if (!probed[j].empty()) {
      failures_.push_back({files[j], probed[j]});
      continue;
    }
    try {
      for (auto& plugin : load_library(files[j], options_)) add(std::move(plugin), picked[j]);
    } catch (const std::exception& e) {
      failures_.push_back({files[j], e.what()});
    }
  }
  // plugins() in search order, whatever order the files were opened in.
  std::stable_sort(found_.begin(), found_.end(),
                   [](const Found& a, const Found& b) { return a.file < b.file; });
  plugins_.clear();
  for (const Found& f : found_) plugins_.push_back(f.plugin);
}

void PluginRegistry::open_all() const {
  open_files([](std::size_t) { return true; });
}

void PluginRegistry::add(std::shared_ptr<const Plugin> plugin, std::size_t file) const {
  auto same = std::find_if(found_.begin(), found_.end(), [&](const Found& f) {
    return f.plugin->kind == plugin->kind && f.plugin->id == plugin->id;
  });
  if (same == found_.end()) {
    found_.push_back({std::move(plugin), file});
    return;
  }
  // The one of the earlier folder comes first, whichever was opened first; within one folder,
  // the one opened first stays (it may have been handed out).
  const bool new_is_earlier = folder_[file] < folder_[same->file];
  const Plugin& earlier = new_is_earlier ? *plugin : *same->plugin;
  const Plugin& later = new_is_earlier ? *same->plugin : *plugin;
  const auto keep_earlier = [&] {
    if (new_is_earlier) *same = {std::move(plugin), file};
  };
  if (same_contents(later.path, earlier.path)) {  // an identical copy
    keep_earlier();
    return;
  }
  if (options_.first_plugin_wins) {
    warnings_.push_back(later.describe() + " is shadowed by " + earlier.path.string() +
                        ", found earlier on the search path (--first-plugin-wins)");
    keep_earlier();
    return;
  }
  const std::pair<mimic_kind, std::string> key{later.kind, later.id};
  if (std::find(conflicting_.begin(), conflicting_.end(), key) == conflicting_.end()) {
    conflicting_.push_back(key);
    conflict_messages_.push_back(kind_name(later.kind) + " '" + later.id +
                                 "' is provided by two different files: " + earlier.path.string() +
                                 " and " + later.path.string() +
                                 "; remove one, or pass --first-plugin-wins to take the one found "
                                 "first on the search path");
  }
  keep_earlier();
}

const PluginRegistry::Found* PluginRegistry::lookup(mimic_kind kind, const std::string& id) const {
  for (const Found& f : found_)
    if (f.plugin->kind == kind && f.plugin->id == id) return &f;
  return nullptr;
}

const std::vector<std::shared_ptr<const Plugin>>& PluginRegistry::plugins() const {
  open_all();
  return plugins_;
}

std::shared_ptr<const Plugin> PluginRegistry::find(mimic_kind kind,
                                                   std::string_view id_or_path) const {
  const std::string wanted(id_or_path);
  if (wanted.size() > 3 && wanted.compare(wanted.size() - 3, 3, ".so") == 0) {
    std::shared_ptr<const Plugin> found;
    std::string kinds;
    if (const std::string probed = probe_libraries({fs::path(wanted)}, options_).front();
        !probed.empty())
      throw Error(probed, ErrorKind::io);
    for (auto& plugin : load_library(wanted, options_)) {
      kinds += (kinds.empty() ? "" : ", ") + kind_name(plugin->kind) + " '" + plugin->id + "'";
      if (plugin->kind != kind) continue;
      if (found)
        throw Error(wanted + ": holds several " + kind_name(kind) +
                    " plugins; name one by its id and put the file on the search path");
      found = plugin;
    }
    if (!found)
      throw Error(wanted + ": holds " + kinds + ", expected a " + kind_name(kind) + " plugin");
    return found;
  }
  // Its own file first, then the files of its kind, then the rest (plugin_registry.hpp).
  const std::string kind_prefix = "mimic_" + kind_name(kind) + "_";
  const std::string own_file = kind_prefix + wanted + ".so";
  const auto name_of = [&](std::size_t k) { return files_[k].filename().string(); };
  open_files([&](std::size_t k) { return name_of(k) == own_file; });
  if (!lookup(kind, wanted))
    open_files([&](std::size_t k) { return name_of(k).rfind(kind_prefix, 0) == 0; });
  if (!lookup(kind, wanted)) open_all();
  // A plugin of the same kind and id in an earlier folder, under any file name, precedes it.
  if (const Found* f = lookup(kind, wanted)) {
    const std::size_t folder = folder_[f->file];
    open_files([&](std::size_t k) { return folder_[k] < folder; });
  }
  for (std::size_t c = 0; c < conflicting_.size(); ++c)
    if (conflicting_[c].first == kind && conflicting_[c].second == wanted)
      throw Error(conflict_messages_[c]);
  if (const Found* f = lookup(kind, wanted)) return f->plugin;

  std::string available;
  for (const auto& p : plugins_)
    if (p->kind == kind) available += (available.empty() ? "" : ", ") + p->id;
  std::string message = "no " + kind_name(kind) + " plugin '" + wanted +
                        "' found (available: " + (available.empty() ? "none" : available) +
                        "; searched:";
  for (const auto& d : search_path_) message.append(" ").append(d.string());
  message += ")";
  for (const auto& f : failures_) message += "; could not load " + f.message;
  throw Error(message);
}

}  // namespace mimic
