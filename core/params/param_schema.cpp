#include "core/params/param_schema.hpp"

#include <cmath>
#include <sstream>

#include "core/common/error.hpp"
#include "core/params/toml_nesting.hpp"

namespace mimic {

namespace {

std::vector<std::string> split_types(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t bar = s.find('|', start);
    out.push_back(s.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return out;
}

bool type_allowed(const ParamSpec& spec, const std::string& type) {
  for (const std::string& t : spec.types) {
    if (t == type) return true;
    if (t == "float" && type == "integer") return true;  // 2000 is a fine float
  }
  return false;
}

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

}  // namespace

std::string format_value(const toml::node& n) {
  std::ostringstream s;
  // Short floats for people (messages, describe); files keep full precision.
  constexpr auto flags =
      toml::toml_formatter::default_flags | toml::format_flags::relaxed_float_precision;
  n.visit([&](const auto& v) { s << toml::toml_formatter(v, flags); });
  return s.str();
}

namespace {

/// A bound of a number's range as people read it: whole bounds in full (2^28 = 268435456, not
/// 2.68435e+08), others as format_value prints them.
std::string bound_text(double bound) {
  if (bound == std::floor(bound) && std::abs(bound) < 9007199254740992.0)  // 2^53
    return std::to_string(static_cast<int64_t>(bound));
  return format_value(toml::value<double>(bound));
}

}  // namespace

std::string toml_type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::integer:
      return "integer";
    case toml::node_type::floating_point:
      return "float";
    case toml::node_type::boolean:
      return "boolean";
    case toml::node_type::string:
      return "string";
    case toml::node_type::array:
      return "array";
    case toml::node_type::table:
      return "table";
    default:
      return "date/time";
  }
}

std::string where(const toml::node& node, const std::string& file, const std::string& qualified_key,
                  const toml::key* key) {
  const auto& path = node.source().path;
  if (path && path->rfind("--set", 0) == 0) return "--set " + qualified_key;
  auto b = node.source().begin;
  if (key && key->source().begin.line != 0) b = key->source().begin;
  if (b.line == 0) return file;  // a node copied without its position: name the file only
  return file + ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
}

ParamSchema ParamSchema::parse(std::string_view toml_text, const std::string& origin) {
  ParamSchema schema;
  toml::table doc;
  check_toml_nesting(toml_text, origin);
  try {
    doc = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    throw Error(origin + ": parameter schema is not valid TOML: " + std::string(e.description()));
  }
  for (const auto& [key, node] : doc) {
    const std::string name(key.str());
    const toml::table* t = node.as_table();
    if (!t) throw Error(origin + ": parameter schema entry '" + name + "' must be a table");
    ParamSpec spec;
    spec.name = name;
    spec.types =
        split_types(t->get_as<std::string>("type") ? t->get_as<std::string>("type")->get() : "");
    for (const std::string& ty : spec.types)
      if (ty != "integer" && ty != "float" && ty != "boolean" && ty != "string" && ty != "array" &&
          ty != "table")
        throw Error(origin + ": parameter '" + name + "' has unknown type '" + ty + "'");
    if (auto v = (*t)["min"].value<double>()) spec.min = *v;
    if (auto v = (*t)["max"].value<double>()) spec.max = *v;
    if (auto v = (*t)["above"].value<double>()) spec.above = *v;
    if (auto v = (*t)["length"].value<std::string>()) {
      if (*v != "dimension")
        throw Error(origin + ": parameter '" + name + "' has length = \"" + *v +
                    "\" (the one known length is \"dimension\")");
      spec.per_dimension = true;
    }
    if (auto v = (*t)["stage"].value<std::string>()) {
      if (*v != "reproduction" && *v != "learning" && *v != "learning_and_reproduction")
        throw Error(origin + ": parameter '" + name + "' has stage = \"" + *v +
                    "\" (known: \"reproduction\", \"learning\", \"learning_and_reproduction\")");
      spec.stage = *v == "learning"       ? ParamStage::learning
                   : *v == "reproduction" ? ParamStage::reproduction
                                          : ParamStage::both;
    }
    if (const toml::array* c = (*t)["choices"].as_array())
      for (const auto& e : *c)
        if (auto s = e.value<std::string>()) spec.choices.push_back(*s);
    spec.doc = (*t)["doc"].value_or(std::string());
    const toml::node* def = t->get("default");
    if (!def) throw Error(origin + ": parameter '" + name + "' has no default");
    if (!type_allowed(spec, toml_type_name(*def)))
      throw Error(origin + ": parameter '" + name + "' default is a " + toml_type_name(*def) +
                  ", not " + join(spec.types, " or "));
    schema.defaults_.insert_or_assign(name, *def);
    schema.params_.push_back(std::move(spec));
  }
  return schema;
}

void ParamSchema::add(ParamSpec spec, const toml::node& default_value) {
  if (find(spec.name))
    throw Error("parameter '" + spec.name + "' declared twice", ErrorKind::internal);
  if (!type_allowed(spec, toml_type_name(default_value)))
    throw Error("parameter '" + spec.name + "': default is a " + toml_type_name(default_value) +
                    ", not " + join(spec.types, " or "),
                ErrorKind::internal);
  defaults_.insert_or_assign(spec.name, default_value);
  params_.push_back(std::move(spec));
}

std::string ParamSchema::to_toml() const {
  // One table per parameter, in declaration order (toml++ would sort a table's keys).
  std::ostringstream s;
  for (const ParamSpec& p : params_) {
    toml::table t;
    t.insert("type", join(p.types, "|"));
    t.insert("default", *defaults_.get(p.name));
    if (p.min) t.insert("min", *p.min);
    if (p.max) t.insert("max", *p.max);
    if (p.above) t.insert("above", *p.above);
    if (p.per_dimension) t.insert("length", "dimension");
    if (p.stage != ParamStage::reproduction)
      t.insert("stage", p.stage == ParamStage::learning ? "learning" : "learning_and_reproduction");
    if (!p.choices.empty()) {
      toml::array c;
      for (const auto& name : p.choices) c.push_back(name);
      t.insert("choices", std::move(c));
    }
    if (!p.doc.empty()) t.insert("doc", p.doc);
    toml::table entry;
    entry.insert(p.name, std::move(t));
    s << toml::toml_formatter(entry) << "\n\n";
  }
  return s.str();
}

const ParamSpec* ParamSchema::find(std::string_view name) const {
  for (const ParamSpec& p : params_)
    if (p.name == name) return &p;
  return nullptr;
}

toml::table ParamSchema::resolve(const toml::table* section, const std::string& section_name,
                                 const std::string& file,
                                 const std::set<std::string>& extra_keys) const {
  toml::table out = defaults_;
  if (!section) return out;
  for (const auto& [key, node] : *section) {
    const std::string name(key.str());
    if (extra_keys.count(name)) continue;
    const std::string qualified = section_name + "." + name;
    const std::string at = where(node, file, qualified, &key) + ": [" + section_name + "] " + name;
    const ParamSpec* spec = find(name);
    if (!spec) {
      std::vector<std::string> known;
      for (const auto& p : params_) known.push_back(p.name);
      for (const auto& k : extra_keys) known.push_back(k);
      throw Error(
          at + ": unknown key (known keys: " + (known.empty() ? "none" : join(known, ", ")) + ")");
    }
    const std::string type = toml_type_name(node);
    if (!type_allowed(*spec, type))
      throw Error(at + ": expected " + join(spec->types, " or ") + ", got " + type + " " +
                  format_value(node));
    if (node.is_string() && !spec->choices.empty()) {
      const std::string v = *node.value<std::string>();
      bool ok = false;
      for (const auto& c : spec->choices) ok = ok || c == v;
      if (!ok) throw Error(at + ": \"" + v + "\" is not one of: " + join(spec->choices, ", "));
    }
    if (node.is_number()) {
      // An integer as it is (value<double>() refuses one that a double cannot hold exactly,
      // e.g. 2^63 - 1), compared in long double, which holds every int64 exactly.
      const long double v = node.is_integer()
                                ? static_cast<long double>(*node.value_exact<int64_t>())
                                : static_cast<long double>(*node.value_exact<double>());
      if (!std::isfinite(v))
        throw Error(at + ": expected a finite number, got " + format_value(node));
      if (spec->min && v < *spec->min)
        throw Error(at + ": " + format_value(node) + " is below the minimum " +
                    bound_text(*spec->min));
      if (spec->above && !(v > *spec->above))
        throw Error(at + ": expected a number above " + bound_text(*spec->above) + ", got " +
                    format_value(node));
      if (spec->max && v > *spec->max)
        throw Error(at + ": " + format_value(node) + " is above the maximum " +
                    bound_text(*spec->max));
    }
    // Keep the user's value; integers given where only floats are allowed become floats.
    bool integer_allowed = false;
    for (const auto& t : spec->types) integer_allowed = integer_allowed || t == "integer";
    if (node.is_integer() && !integer_allowed)
      out.insert_or_assign(name, static_cast<double>(*node.value<int64_t>()));
    else
      out.insert_or_assign(name, node);
  }
  return out;
}

void ParamSchema::check_dimension(const toml::table& resolved, const std::string& section_name,
                                  const std::string& file, int dim,
                                  const std::map<std::string, std::string>& given) const {
  for (const ParamSpec& p : params_) {
    if (!p.per_dimension) continue;
    const toml::array* a = resolved[p.name].as_array();
    if (!a || a->empty() || static_cast<int>(a->size()) == dim) continue;
    const std::string key = section_name + "." + p.name;
    const auto at = given.find(key);
    throw Error((at != given.end() ? at->second : where(*a, file, key)) + ": [" + section_name +
                "] " + p.name + " has " + std::to_string(a->size()) +
                " values but the data has D = " + std::to_string(dim));
  }
}

std::string ParamSchema::describe() const {
  std::ostringstream s;
  if (params_.empty()) s << "  (no parameters)\n";
  for (const ParamSpec& p : params_) {
    s << "  " << p.name << " = " << format_value(*defaults_.get(p.name)) << "\n";
    s << "      type: " << join(p.types, " | ");
    if (p.min) s << ", min " << *p.min;
    if (p.above) s << ", above " << *p.above;
    if (p.max) s << ", max " << *p.max;
    if (!p.choices.empty()) s << ", one of: " << join(p.choices, ", ");
    if (p.per_dimension) s << ", one value per dimension of the data";
    if (p.stage == ParamStage::learning) s << "; read when learning (a loaded model keeps its own)";
    if (p.stage == ParamStage::both)
      s << "; read when learning and when reproducing (a loaded model was learned with its own)";
    s << "\n";
    if (!p.doc.empty()) s << "      " << p.doc << "\n";
  }
  return s.str();
}

}  // namespace mimic
