// A plugin's configuration: the pipeline section the host resolved against the plugin's
// parameter schema, handed over the ABI as a TOML document, checked again against the same
// schema here (a plugin may be created by any host) and read through the plugin's
// ParamTable into its typed settings.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "core/params/param_table.hpp"

namespace mimic::sdk {

/// A plugin's configuration. A parameter has one default, in the plugin's schema (its
/// params_toml, which a shipped plugin generates from its ParamTable), which fills every key
/// the document leaves out; an unknown key, a value of the wrong type, out of range or not one
/// of the choices is a mimic::Error naming `[<section>] <key>` and what was expected.
/// `read(table)` gives the typed settings; the getters (for plugins without a table) take no
/// default of their own, so none can drift from the schema's; a key without a value and
/// without a default is an internal error (a schema without it).
/// Throws mimic::Error: `<key>: "<value>" is not one of: <known>`.
[[noreturn]] void throw_invalid_choice(const std::string& key, const std::string& value,
                                       const std::string& known);

class Config {
 public:
  Config() = default;
  /// Parses `toml_text`; `section` ("encoder", "controller", "robot") prefixes messages.
  /// With a schema (the plugin's params_toml), the document is checked against it and keys it
  /// leaves out take their defaults, so a plugin behaves the same whether or not the host
  /// resolved its section.
  Config(std::string_view toml_text, std::string section, std::string_view schema_toml = {});

  /// The typed settings of a plugin, read through its parameter table (whose schema is the
  /// one this configuration was checked against).
  template <class S>
  S read(const ParamTable<S>& table) const {
    return table.read_resolved(table_, section_);
  }
  const std::string& section() const { return section_; }

  bool has(std::string_view key) const;
  bool is_string(std::string_view key) const;

  int64_t get_int(std::string_view key) const;
  /// Accepts integers too (2000 reads as 2000.0); NaN and ±inf are errors.
  double get_double(std::string_view key) const;
  bool get_bool(std::string_view key) const;
  std::string get_string(std::string_view key) const;
  /// An array of numbers; an empty vector when absent.
  std::vector<double> get_doubles(std::string_view key) const;
  /// The enumerator named by the string at `key`; an error lists the known names.
  template <class E>
  E get_choice(std::string_view key,
               std::initializer_list<std::pair<const char*, E>> options) const;

  /// Name as messages print it: "encoder.num_states".
  std::string qualified(std::string_view key) const;
  const toml::table& table() const { return table_; }

 private:
  const toml::node* find(std::string_view key) const;
  const toml::node& required(std::string_view key) const;
  toml::table table_;
  std::string section_ = "config";
};

/// The schema of a plugin's parameter table as its descriptor's params_toml (static storage,
/// made once: a plugin's settings type S has one table).
template <class S>
const char* params_toml(const ParamTable<S>& table) {
  static const std::string text = table.schema().to_toml();
  return text.c_str();
}

template <class E>
E Config::get_choice(std::string_view key,
                     std::initializer_list<std::pair<const char*, E>> options) const {
  const std::string v = get_string(key);
  std::string known;
  for (const auto& [name, value] : options) {
    if (v == name) return value;
    known += (known.empty() ? "" : ", ") + std::string(name);
  }
  throw_invalid_choice(qualified(key), v, known);
}

}  // namespace mimic::sdk
