// A plugin's configuration: the pipeline section the host resolved against the
// plugin's parameter schema, handed over the ABI as a TOML document.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace mimic::sdk {

/// Typed read access to a plugin's configuration. A parameter has one default, in the plugin's
/// schema (its params_toml: type, default, bounds, choices, doc), which fills every key the
/// document leaves out; the getters take no default of their own, so none can drift from it.
/// A value of the wrong type is a mimic::Error naming `<section>.<key>` and the expected type;
/// a key without a value and without a default is an internal error (a schema without it).
/// Throws mimic::Error: `<key>: "<value>" is not one of: <known>`.
[[noreturn]] void throw_invalid_choice(const std::string& key, const std::string& value,
                                       const std::string& known);

class Config {
 public:
  Config() = default;
  /// Parses `toml_text`; `section` ("encoder", "controller", "robot") prefixes messages.
  /// Keys absent from `toml_text` take their default from `schema_toml` (the plugin's
  /// params_toml), so a plugin behaves the same whether or not the host resolved its section.
  Config(std::string_view toml_text, std::string section, std::string_view schema_toml = {});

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
