#include "core/runtime/experiment.hpp"

#include <fnmatch.h>
#include <glob.h>

#include <algorithm>
#include <set>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/runtime/pipeline.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxExperimentBytes = 1 << 20;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

/// Where a table of the file is, for messages: "FILE: [[method]] 2".
struct Place {
  std::string file, table;
  std::string operator()(const std::string& key = "") const {
    return file + ": " + table + (key.empty() ? "" : " key '" + key + "'");
  }
};

void allow_only(const toml::table& t, const std::set<std::string>& keys, const Place& where) {
  for (const auto& [k, v] : t) {
    (void)v;
    if (!keys.count(std::string(k.str()))) {
      std::string expected;
      for (const auto& key : keys) expected += (expected.empty() ? "" : ", ") + key;
      throw Error(where(std::string(k.str())) + ": unknown key (expected " + expected + ")");
    }
  }
}

std::string string_key(const toml::table& t, const char* key, const Place& where, bool required) {
  const toml::node* n = t.get(key);
  if (n == nullptr) {
    if (required) throw Error(where(key) + ": missing (expected a non-empty string)");
    return "";
  }
  const auto* s = n->as_string();
  if (s == nullptr || s->get().empty()) throw Error(where(key) + ": expected a non-empty string");
  return s->get();
}

/// A name or value that goes into rows, tables and folder labels: one line (a line break or other
/// control character would split a row of results.csv).
std::string one_line_text(const std::string& s, const Place& where, const char* key) {
  for (const char c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw Error(where(key) + ": '" + s.substr(0, 40) +
                  "' holds a line break or control character (expected one line of text)");
  return s;
}

/// "section.key=value" with the spaces around '=' and the ends dropped.
std::string normalised_override(const std::string& s, const Place& where) {
  const auto eq = s.find('=');
  const std::string key = eq == std::string::npos ? "" : trim(s.substr(0, eq));
  if (key.empty() || key.find('.') == std::string::npos)
    throw Error(where("set") + ": '" + s + "' is not section.key=value");
  return key + "=" + trim(s.substr(eq + 1));
}

std::vector<std::string> overrides_key(const toml::table& t, const Place& where) {
  std::vector<std::string> out;
  const toml::node* n = t.get("set");
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr) throw Error(where("set") + ": expected an array of \"section.key=value\"");
  for (const auto& item : *a) {
    const auto* s = item.as_string();
    if (s == nullptr) throw Error(where("set") + ": expected strings \"section.key=value\"");
    out.push_back(normalised_override(s->get(), where));
  }
  return out;
}

/// A method's `keys = { K = "encoder.num_states" }`: named sweeps onto pipeline keys.
std::map<std::string, std::string> method_keys(const toml::table& t, const Place& where) {
  std::map<std::string, std::string> out;
  const toml::node* n = t.get("keys");
  if (n == nullptr) return out;
  const auto* keys = n->as_table();
  if (keys == nullptr)
    throw Error(where("keys") + ": expected a table { NAME = \"section.key\" } (or \"\")");
  for (const auto& [name, key] : *keys) {
    const auto* k = key.as_string();
    if (k == nullptr || (!k->get().empty() && (k->get().find('.') == std::string::npos ||
                                               k->get().find('=') != std::string::npos)))
      throw Error(where("keys") + ": " + std::string(name.str()) +
                  ": expected \"section.key\", or \"\" where the sweep does not apply");
    out[std::string(name.str())] = trim(k->get());
  }
  return out;
}

/// The files of a glob pattern (relative to the experiment's folder), sorted; those whose stem
/// matches one of `exclude` left out.
std::vector<fs::path> glob_files(const std::string& pattern, const fs::path& base,
                                 const std::vector<std::string>& exclude, const Place& where) {
  const fs::path full = fs::path(pattern).is_absolute() ? fs::path(pattern) : base / pattern;
  glob_t g{};
  const int rc = glob(full.c_str(), 0, nullptr, &g);
  std::vector<fs::path> out;
  if (rc == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  if (rc != 0 && rc != GLOB_NOMATCH)
    throw Error(where("files") + ": cannot read '" + full.string() + "'", ErrorKind::io);
  std::erase_if(out, [&](const fs::path& f) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec)) return true;
    return std::any_of(exclude.begin(), exclude.end(), [&](const std::string& x) {
      return fnmatch(x.c_str(), f.stem().c_str(), 0) == 0;
    });
  });
  std::sort(out.begin(), out.end());
  if (out.empty())
    throw Error(where("files") + ": no file matches '" + full.string() + "'" +
                (exclude.empty() ? "" : " (after exclude)"));
  return out;
}

/// A TOML string literal of a path ("..." with its quotes and backslashes escaped).
std::string toml_string(const std::string& s) {
  std::ostringstream os;
  os << toml::value<std::string>(s);
  return os.str();
}

std::vector<NamedOverrides> named_tables(const toml::table& doc, const char* array_name,
                                         const std::string& file) {
  std::vector<NamedOverrides> out;
  const toml::node* n = doc.get(array_name);
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr || !a->is_array_of_tables())
    throw Error(file + ": '" + array_name + "' must be an array of tables ([[" + array_name +
                "]])");
  std::set<std::string> names;
  const bool method = std::string(array_name) == "method";
  for (std::size_t i = 0; i < a->size(); ++i) {
    const Place where{file, "[[" + std::string(array_name) + "]] " + std::to_string(i + 1)};
    const auto& t = *a->get(i)->as_table();
    if (method) {
      allow_only(t, {"name", "set", "keys"}, where);
    } else {
      allow_only(t, {"name", "set", "files", "exclude"}, where);
      if (t.contains("files")) {  // one dataset per file
        std::vector<std::string> exclude;
        if (const toml::node* x = t.get("exclude")) {
          const auto* list = x->as_array();
          if (list == nullptr) throw Error(where("exclude") + ": expected an array of names");
          for (const auto& item : *list) {
            const auto* name = item.as_string();
            if (name == nullptr) throw Error(where("exclude") + ": expected strings (names)");
            exclude.push_back(name->get());
          }
        }
        const std::string prefix =
            t.contains("name")
                ? one_line_text(string_key(t, "name", where, true), where, "name") + " "
                : "";
        const std::vector<std::string> set = overrides_key(t, where);
        for (const fs::path& f : glob_files(string_key(t, "files", where, true),
                                            fs::path(file).parent_path(), exclude, where)) {
          NamedOverrides o{one_line_text(prefix + f.stem().string(), where, "files"), set, {}};
          o.set.push_back("data.path=" + toml_string(fs::absolute(f).lexically_normal().string()));
          if (!names.insert(o.name).second)
            throw Error(where("files") + ": dataset '" + o.name + "' repeats");
          out.push_back(std::move(o));
        }
        continue;
      }
      if (t.contains("exclude")) throw Error(where("exclude") + ": applies with files");
    }
    NamedOverrides o{one_line_text(string_key(t, "name", where, true), where, "name"),
                     overrides_key(t, where),
                     {}};
    if (method) o.keys = method_keys(t, where);
    if (!names.insert(o.name).second) throw Error(where("name") + ": '" + o.name + "' repeats");
    out.push_back(std::move(o));
  }
  return out;
}

std::string literal_of(const toml::node& n) {
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

}  // namespace

Experiment read_experiment(const fs::path& file) {
  std::error_code ec;
  if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
    throw Error(file.string() + ": not an experiment file (a directory, a device or a FIFO)",
                ErrorKind::io);
  const toml::table doc = parse_pipeline_text(
      read_input_file(file, kMaxExperimentBytes, "experiment file"), file.string());
  const std::string f = file.string();
  allow_only(doc, {"experiment", "method", "dataset", "sweep"}, Place{f, "the file"});

  Experiment e;
  e.file = file;
  e.name = file.stem().string();
  if (const toml::node* n = doc.get("experiment")) {
    const Place where{f, "[experiment]"};
    const auto* t = n->as_table();
    if (t == nullptr) throw Error(f + ": 'experiment' must be a table ([experiment])");
    allow_only(*t, {"name", "pipeline", "set"}, where);
    if (t->contains("name")) e.name = string_key(*t, "name", where, true);
    // The name is the default output folder's (evaluations/<name>): one plain component.
    if (e.name == "." || e.name == ".." || e.name.find('/') != std::string::npos ||
        e.name.find('\0') != std::string::npos)
      throw Error(where("name") + ": '" + e.name +
                  "' is not a folder name (no '/', not '.' or '..')");
    if (t->contains("pipeline")) {
      const fs::path p = string_key(*t, "pipeline", where, true);
      e.pipeline = p.is_absolute() ? p : file.parent_path() / p;
      if (!fs::is_regular_file(e.pipeline, ec))
        throw Error(where("pipeline") + ": no pipeline file " + e.pipeline.string());
    }
    e.set = overrides_key(*t, where);
  }
  e.methods = named_tables(doc, "method", f);
  if (e.methods.empty())
    throw Error(f + ": no [[method]] (expected at least one, each a name and its overrides)");
  e.datasets = named_tables(doc, "dataset", f);
  if (e.datasets.empty()) e.datasets.push_back({"base", {}, {}});

  if (const toml::node* n = doc.get("sweep")) {
    const auto* a = n->as_array();
    if (a == nullptr || !a->is_array_of_tables())
      throw Error(f + ": 'sweep' must be an array of tables ([[sweep]])");
    if (a->size() > 2) throw Error(f + ": " + std::to_string(a->size()) + " [[sweep]] (at most 2)");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const Place where{f, "[[sweep]] " + std::to_string(i + 1)};
      const auto& t = *a->get(i)->as_table();
      allow_only(t, {"key", "values"}, where);
      Sweep s;
      s.key = trim(string_key(t, "key", where, true));
      s.named = s.key.find('.') == std::string::npos;
      if (s.key.find('=') != std::string::npos || s.key.find(' ') != std::string::npos)
        throw Error(where("key") + ": '" + s.key +
                    "' is not section.key (or a name the methods map with keys)");
      if (s.named)
        for (const auto& m : e.methods)
          if (!m.keys.count(s.key))
            throw Error(f + ": [[method]] '" + m.name + "' does not map the swept name '" + s.key +
                        "' (expected keys = { " + s.key +
                        " = \"section.key\" }, or \"\" where it does not apply)");
      for (const auto& other : e.sweeps)
        if (other.key == s.key) throw Error(where("key") + ": '" + s.key + "' is swept twice");
      const auto* values = t.get("values") ? t.get("values")->as_array() : nullptr;
      if (values == nullptr || values->empty())
        throw Error(where("values") + ": expected a non-empty array of values");
      for (const auto& v : *values) {
        if (v.is_table()) throw Error(where("values") + ": a table is not a value of a key");
        const std::string shown =
            one_line_text(v.is_string() ? v.as_string()->get() : literal_of(v), where, "values");
        for (const auto& other : s.shown)
          if (other == shown) throw Error(where("values") + ": '" + shown + "' repeats");
        s.literals.push_back(literal_of(v));
        s.shown.push_back(shown);
      }
      e.sweeps.push_back(std::move(s));
    }
  }
  for (const auto& m : e.methods)
    for (const auto& mapping : m.keys) {
      const std::string& name = mapping.first;
      if (std::none_of(e.sweeps.begin(), e.sweeps.end(),
                       [&](const Sweep& s) { return s.named && s.key == name; }))
        throw Error(f + ": [[method]] '" + m.name + "' keys: '" + name +
                    "' is not the key of a [[sweep]] (a swept name without a dot)");
    }
  double cells = static_cast<double>(e.methods.size() * e.datasets.size());
  for (const auto& s : e.sweeps) cells *= static_cast<double>(s.literals.size());
  if (cells > kMaxCells)
    throw Error(f + ": " + std::to_string(static_cast<long long>(cells)) + " cells (at most " +
                std::to_string(kMaxCells) + ")");
  return e;
}

std::vector<Cell> experiment_cells(const Experiment& e) {
  std::vector<Cell> cells;
  const std::size_t v1 = e.sweeps.empty() ? 1 : e.sweeps[0].literals.size();
  const std::size_t v2 = e.sweeps.size() < 2 ? 1 : e.sweeps[1].literals.size();
  for (const auto& m : e.methods)
    for (const auto& d : e.datasets)
      for (std::size_t i = 0; i < v1; ++i)
        for (std::size_t j = 0; j < v2; ++j) {
          Cell c;
          c.index = static_cast<int>(cells.size());
          c.method = m.name;
          c.dataset = d.name;
          c.overrides = e.set;
          c.overrides.insert(c.overrides.end(), m.set.begin(), m.set.end());
          c.overrides.insert(c.overrides.end(), d.set.begin(), d.set.end());
          const std::size_t at[2] = {i, j};
          for (std::size_t s = 0; s < e.sweeps.size(); ++s) {
            const Sweep& sweep = e.sweeps[s];
            c.values.push_back(sweep.shown[at[s]]);
            const auto mapped = m.keys.find(sweep.key);
            const std::string key = !sweep.named             ? sweep.key
                                    : mapped != m.keys.end() ? mapped->second
                                                             : std::string();
            if (!key.empty()) c.overrides.push_back(key + "=" + sweep.literals[at[s]]);
          }
          cells.push_back(std::move(c));
        }
  return cells;
}

std::string Cell::label(const Experiment& e) const {
  std::string s = method + " on " + dataset;
  for (std::size_t k = 0; k < values.size() && k < e.sweeps.size(); ++k)
    s += ", " + e.sweeps[k].key + " = " + values[k];
  return s;
}

}  // namespace mimic
