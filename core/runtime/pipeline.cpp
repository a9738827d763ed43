#include "core/runtime/pipeline.hpp"

#include <algorithm>

#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/params/toml_nesting.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

// The [data] keys only the VITE generator reads, and those only a file source reads.
const std::set<std::string> kViteOnlyDataKeys = {"dims", "keypoints", "noise", "seed",
                                                 "dt",   "lower",     "upper"};
const std::set<std::string> kFileOnlyDataKeys = {"path", "subsample", "velocity"};
const std::set<std::string> kSections = {"data",         "encoder",      "controller", "robot",
                                         "reproduction", "perturbation", "metrics",    "output"};

const toml::table* section_of(const toml::table& doc, const std::string& name,
                              const std::string& origin) {
  const toml::node* n = doc.get(name);
  if (!n) return nullptr;
  const toml::table* t = n->as_table();
  if (!t) throw Error(where(*n, origin, name) + ": [" + name + "] must be a table");
  return t;
}

std::string plugin_key(const toml::table* section, const std::string& name,
                       const std::string& fallback, const std::string& origin) {
  if (!section) return fallback;
  const toml::node* n = section->get("plugin");
  if (!n) return fallback;
  if (!n->is_string())
    throw Error(where(*n, origin, name + ".plugin") + ": [" + name +
                "] plugin: expected a string (a plugin id or a path to a .so)");
  return *n->value<std::string>();
}

toml::table resolve_plugin_section(const toml::table* section, const std::string& name,
                                   const Plugin& plugin, const std::string& origin,
                                   const std::set<std::string>& host_keys) {
  const ParamSchema schema =
      ParamSchema::parse(plugin.params_toml, plugin.describe() + " params_toml");
  return schema.resolve(section, name, origin, host_keys);
}

}  // namespace

toml::table parse_pipeline_text(std::string_view text, const std::string& origin) {
  check_toml_nesting(text, origin);
  try {
    return toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw Error(origin + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                ": invalid TOML: " + std::string(e.description()));
  }
}

toml::table read_pipeline_file(const fs::path& file) {
  std::error_code ec;
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    throw Error(file.string() + ": not a pipeline file (a directory, a device or a FIFO)",
                ErrorKind::io);
  return parse_pipeline_text(read_input_file(file, kMaxPipelineBytes, "pipeline file"),
                             file.string());
}

namespace {

/// "section.key=value" split at its first '=', with the blanks around either part removed
/// ("encoder.num_states = 3", as an experiment's set arrays write it); no '=': nothing.
std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& a) {
  const auto eq = a.find('=');
  if (eq == std::string::npos) return std::nullopt;
  const auto trimmed = [](const std::string& s) {
    const auto first = s.find_first_not_of(" \t"), last = s.find_last_not_of(" \t");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  };
  return std::pair{trimmed(a.substr(0, eq)), trimmed(a.substr(eq + 1))};
}

}  // namespace

void apply_override(toml::table& doc, std::string_view assignment) {
  const std::string a(assignment);
  const auto split = split_assignment(a);
  if (!split || split->first.empty()) throw Error("--set " + a + ": expected section.key=value");
  const std::string& path = split->first;
  const std::string& value = split->second;
  // The value as TOML, else as a string; parsed with the source "--set <key>" so that
  // messages about it name the override.
  const std::string shown = path.size() > 80 ? path.substr(0, 80) + "..." : path;
  if (std::count(path.begin(), path.end(), '.') >= kMaxTomlNesting)
    throw Error("--set " + shown + ": a key path of more than " + std::to_string(kMaxTomlNesting) +
                " parts");
  check_toml_nesting("v = " + value, "--set " + shown);
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, "--set " + path);
  } catch (const toml::parse_error&) {
    std::ostringstream quoted;
    quoted << toml::value<std::string>(value);
    try {
      parsed = toml::parse("v = " + quoted.str(), "--set " + path);
    } catch (const toml::parse_error& e) {
      // Found by fuzz_pipeline: toml++ writes a value with a line end as a multi-line literal
      // string, which three quotes in it end early.
      throw Error("--set " + shown + ": the value is neither TOML nor a string toml++ can quote (" +
                  std::string(e.description()) + ")");
    }
  }
  // Walk/create the tables of "a.b.c".
  toml::table* t = &doc;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string key =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (key.empty()) throw Error("--set " + a + ": empty key in '" + path + "'");
    if (dot == std::string::npos) {
      // Moved out of `parsed`, the node keeps its source "--set <key>" for messages.
      toml::node& v = *parsed.get("v");
      v.visit([&](auto& x) { t->insert_or_assign(key, std::move(x)); });
      return;
    }
    toml::node* next = t->get(key);
    if (!next) next = &t->insert_or_assign(key, toml::table{}).first->second;
    if (!next->is_table()) throw Error("--set " + a + ": '" + key + "' is not a table");
    t = next->as_table();
    start = dot + 1;
  }
}

std::vector<std::string> apply_overrides(toml::table& doc,
                                         const std::vector<std::string>& overrides) {
  std::vector<std::string> notices;
  for (const char* section : {"encoder", "controller", "robot"}) {
    const std::string prefix = std::string(section) + ".";
    std::string new_plugin, as_given;
    std::vector<std::string> given;  // keys of this section the overrides set
    for (const auto& o : overrides) {
      const auto split = split_assignment(o);
      if (!split || split->first.compare(0, prefix.size(), prefix) != 0) continue;
      const std::string key = split->first.substr(prefix.size());
      given.push_back(key);
      if (key != "plugin") continue;
      new_plugin = as_given = split->second;  // lwr or "lwr"
      if (new_plugin.size() >= 2 && new_plugin.front() == '"' && new_plugin.back() == '"')
        new_plugin = new_plugin.substr(1, new_plugin.size() - 2);
    }
    toml::table* t = doc[section].as_table();
    if (new_plugin.empty() || !t) continue;
    const std::string old_plugin = (*t)["plugin"].value_or(std::string());
    if (old_plugin == new_plugin) continue;
    std::vector<std::string> dropped;
    for (const auto& [key, node] : *t) {
      const std::string k(key.str());
      if (k == "plugin" || std::find(given.begin(), given.end(), k) != given.end()) continue;
      dropped.push_back(k);
    }
    std::string list;
    for (const auto& k : dropped) {
      t->erase(k);
      list += (list.empty() ? "" : ", ") + k;
    }
    if (!dropped.empty())
      notices.push_back("--set " + prefix + "plugin=" + as_given + ": dropped " + old_plugin +
                        "'s keys (" + list + "); give them with --set to keep them");
  }
  for (const auto& o : overrides) apply_override(doc, o);
  return notices;
}

Pipeline resolve_pipeline(const toml::table& doc, const std::string& origin,
                          const fs::path& base_dir, const std::string& default_name,
                          const PluginRegistry& registry) {
  Pipeline p;
  p.origin = origin;
  p.base_dir = base_dir;

  // Top level: known sections and the top-level keys only.
  toml::table top;
  for (const auto& [key, node] : doc) {
    const std::string k(key.str());
    if (kSections.count(k)) continue;
    if (node.is_table())
      throw Error(
          where(node, origin, k, &key) + ": unknown section [" + k +
          "] (known: data, encoder, controller, robot, reproduction, perturbation, metrics, "
          "output)");
    top.insert_or_assign(k, node);
  }
  // Each host section: checked and defaulted against its table, kept as resolved for the run
  // folder, and read into its typed settings.
  auto host_section = [&](const auto& table, const toml::table* section, const std::string& name) {
    toml::table resolved = table.schema().resolve(section, name, origin);
    auto settings = table.read_resolved(resolved, name, section);
    return std::make_pair(std::move(resolved), std::move(settings));
  };
  auto [top_resolved, top_settings] = host_section(top_level_table(), &top, "pipeline");
  p.name = top_settings.name.empty() ? default_name : top_settings.name;
  // The name is a folder under runs/: one path component, never a way out of it.
  if (p.name.find('/') != std::string::npos || p.name.find('\\') != std::string::npos ||
      p.name == "." || p.name == "..")
    throw Error(origin + ": name = \"" + p.name +
                "\": expected a plain name (no '/', not '.' or '..'); it names runs/<name>");
  top_resolved.insert_or_assign("name", p.name);
  p.resolved_host = std::move(top_resolved);

  const toml::table* data = section_of(doc, "data", origin);
  auto [data_resolved, data_settings] = host_section(data_table(), data, "data");
  p.data = std::move(data_settings);
  p.resolved_host.insert_or_assign("data", std::move(data_resolved));
  // A key the source does not read is said, not silently ignored (dims with a CSV file).
  const bool vite = p.data.source == DataSettings::Source::vite;
  const std::set<std::string>& not_read = vite ? kFileOnlyDataKeys : kViteOnlyDataKeys;
  if (data) {
    for (const auto& [key, node] : *data) {
      const std::string k(key.str());
      const bool ignored = not_read.count(k) > 0;
      if (ignored)
        p.warnings.push_back(where(node, origin, "data." + k, &key) + ": [data] " + k +
                             " is ignored with source = \"" + p.data.source_name + "\"");
    }
  }
  {
    // The resolved pipeline (a run folder's pipeline.toml) holds what this source reads, its file
    // as an absolute path: run again from anywhere, it loads the same data without a warning.
    toml::table& resolved = *p.resolved_host["data"].as_table();
    for (const std::string& k : not_read) resolved.erase(k);
    if (!vite && !p.data.path.empty())
      resolved.insert_or_assign(
          "path", fs::absolute(resolve_data_path(p, p.data.path)).lexically_normal().string());
  }
  auto [rep_resolved, rep_settings] =
      host_section(reproduction_table(), section_of(doc, "reproduction", origin), "reproduction");
  p.reproduction = std::move(rep_settings);
  p.resolved_host.insert_or_assign("reproduction", std::move(rep_resolved));
  auto [per_resolved, per_settings] =
      host_section(perturbation_table(), section_of(doc, "perturbation", origin), "perturbation");
  p.perturbation = per_settings;
  p.resolved_host.insert_or_assign("perturbation", std::move(per_resolved));
  auto [met_resolved, met_settings] =
      host_section(metrics_table(), section_of(doc, "metrics", origin), "metrics");
  p.metrics = met_settings;
  p.resolved_host.insert_or_assign("metrics", std::move(met_resolved));
  auto [out_resolved, out_settings] =
      host_section(output_table(), section_of(doc, "output", origin), "output");
  p.output = std::move(out_settings);
  p.resolved_host.insert_or_assign("output", std::move(out_resolved));
  // A pipeline file chooses where its run goes only under the working directory: a relative path
  // without "..". Anywhere else is the user's choice on the command line (--out).
  if (!p.output.dir.empty()) {
    const fs::path dir(p.output.dir);
    bool outside = dir.is_absolute();
    for (const auto& part : dir) outside = outside || part == "..";
    if (outside)
      throw Error(origin + ": [output] dir = \"" + p.output.dir +
                  "\": expected a relative path without '..' (a run folder under the working "
                  "directory); give --out for a folder elsewhere");
  }

  const toml::table* enc = section_of(doc, "encoder", origin);
  const toml::table* ctl = section_of(doc, "controller", origin);
  const toml::table* rob = section_of(doc, "robot", origin);
  p.encoder_plugin = plugin_key(enc, "encoder", "hmm", origin);
  p.controller_plugin = plugin_key(ctl, "controller", "adaptive_pd", origin);
  p.robot_plugin = plugin_key(rob, "robot", "point_mass", origin);
  if (enc) {
    if (const toml::node* m = enc->get("model")) {
      if (!m->is_string())
        throw Error(where(*m, origin, "encoder.model") +
                    ": [encoder] model: expected a string (a model.json path)");
      p.encoder_model = *m->value<std::string>();
    }
  }
  p.encoder_lib = registry.find(MIMIC_KIND_ENCODER, p.encoder_plugin);
  p.controller_lib = registry.find(MIMIC_KIND_CONTROLLER, p.controller_plugin);
  p.robot_lib = registry.find(MIMIC_KIND_ROBOT, p.robot_plugin);
  for (const auto& [name, section] :
       {std::pair{"encoder", enc}, {"controller", ctl}, {"robot", rob}})
    if (section)
      for (const auto& [key, node] : *section) {
        const std::string qualified = std::string(name) + "." + std::string(key.str());
        p.given[qualified] = where(node, origin, qualified, &key);
      }
  p.encoder = resolve_plugin_section(enc, "encoder", *p.encoder_lib, origin, {"plugin", "model"});
  if (!p.encoder_model.empty()) {
    // A loaded model keeps its own learning (its states, its fit): a learning option given with
    // it is said, not silently ignored, and the resolved pipeline holds what the run reads. An
    // option read at both stages applies to the reproduction, not to how the model was learned.
    const ParamSchema schema =
        ParamSchema::parse(p.encoder_lib->params_toml, p.encoder_lib->describe() + " params_toml");
    // The given options: the file's in the order written, then the overrides' by name.
    struct Given {
      bool from_set;
      std::size_t line, column;
      std::string name;
    };
    std::vector<Given> given;
    for (const auto& [key, node] : *enc) {
      const auto& from = node.source().path;  // "--set encoder.x" for an override
      const auto& at = key.source().begin;
      given.push_back(
          {from && from->rfind("--set", 0) == 0, at.line, at.column, std::string(key.str())});
    }
    std::stable_sort(given.begin(), given.end(), [](const Given& a, const Given& b) {
      if (a.from_set || b.from_set)
        return std::tie(a.from_set, a.name) < std::tie(b.from_set, b.name);
      return std::tie(a.line, a.column) < std::tie(b.line, b.column);
    });
    // Resolved values (an integer for a float is a double there) against the defaults.
    const auto same = [](const toml::node& a, const toml::node& b) {
      const auto x = a.value<double>(), y = b.value<double>();
      if (a.is_number() && b.is_number() && x && y) return *x == *y;
      return format_value(a) == format_value(b);
    };
    std::string ignored, reproduction_only;
    for (const Given& g : given) {
      const ParamSpec* spec = schema.find(g.name);
      if (!spec || spec->stage == ParamStage::reproduction) continue;
      // An option at its default is what a resolved pipeline.toml holds of every key: said only
      // when set to something else.
      const toml::node* resolved = p.encoder.get(g.name);
      if (resolved && same(*resolved, *schema.default_of(g.name))) continue;
      std::string& list = spec->stage == ParamStage::learning ? ignored : reproduction_only;
      list.append(list.empty() ? "" : ", ")
          .append(g.name + " (" + p.given.at("encoder." + g.name) + ")");
    }
    for (const ParamSpec& spec : schema.params())
      if (spec.stage == ParamStage::learning) p.encoder.erase(spec.name);
    const std::string model = p.encoder_model + " ([encoder] model)";
    if (!ignored.empty())
      p.warnings.push_back("[encoder] " + ignored + ": ignored, read when learning; the model " +
                           "is loaded from " + model);
    if (!reproduction_only.empty())
      p.warnings.push_back("[encoder] " + reproduction_only +
                           ": applied to the reproduction only; the model loaded from " + model +
                           " was learned with its own value");
  }
  p.controller = resolve_plugin_section(ctl, "controller", *p.controller_lib, origin, {"plugin"});
  p.robot = resolve_plugin_section(rob, "robot", *p.robot_lib, origin, {"plugin"});
  return p;
}

std::string Pipeline::to_toml() const {
  toml::table doc = resolved_host;
  toml::table e = encoder;
  e.insert_or_assign("plugin", encoder_plugin);
  if (!encoder_model.empty())  // absolute, as the data's file (resolve_pipeline)
    e.insert_or_assign(
        "model", fs::absolute(resolve_data_path(*this, encoder_model)).lexically_normal().string());
  doc.insert_or_assign("encoder", e);
  toml::table c = controller;
  c.insert_or_assign("plugin", controller_plugin);
  doc.insert_or_assign("controller", c);
  toml::table r = robot;
  r.insert_or_assign("plugin", robot_plugin);
  doc.insert_or_assign("robot", r);
  std::ostringstream s;
  s << toml::toml_formatter(doc) << "\n";
  return s.str();
}

fs::path resolve_data_path(const Pipeline& p, const std::string& path) {
  const fs::path given(path);
  if (given.is_absolute()) return given;
  std::error_code ec;
  if (!p.base_dir.empty() && fs::exists(p.base_dir / given, ec)) return p.base_dir / given;
  return given;
}

}  // namespace mimic
