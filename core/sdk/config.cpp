#include "core/sdk/config.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/params/toml_nesting.hpp"

namespace mimic::sdk {

Config::Config(std::string_view toml_text, std::string section, std::string_view schema_toml)
    : section_(std::move(section)) {
  check_toml_nesting(toml_text, section_ + " configuration");
  try {
    table_ = toml::parse(toml_text);
  } catch (const toml::parse_error& e) {
    throw Error(section_ + ": configuration is not valid TOML: " + std::string(e.description()));
  }
  if (schema_toml.empty()) return;
  const ParamSchema schema = ParamSchema::parse(schema_toml, section_ + " parameter schema");
  table_ = schema.resolve(&table_, section_, section_ + " configuration");
}

const toml::node* Config::find(std::string_view key) const { return table_.get(key); }

bool Config::has(std::string_view key) const { return find(key) != nullptr; }

bool Config::is_string(std::string_view key) const {
  const toml::node* n = find(key);
  return n && n->is_string();
}

std::string Config::qualified(std::string_view key) const {
  return section_ + "." + std::string(key);
}

const toml::node& Config::required(std::string_view key) const {
  if (const toml::node* n = find(key)) return *n;
  throw Error(qualified(key) + ": absent, and the plugin's parameter schema gives no default",
              ErrorKind::internal);
}

int64_t Config::get_int(std::string_view key) const {
  const toml::node* n = &required(key);
  if (auto v = n->value_exact<int64_t>()) return *v;
  throw Error(qualified(key) + ": expected an integer");
}

double Config::get_double(std::string_view key) const {
  const toml::node* n = &required(key);
  double v = 0.0;
  if (auto d = n->value_exact<double>()) {
    v = *d;
  } else if (auto i = n->value_exact<int64_t>()) {
    v = static_cast<double>(*i);
  } else {
    throw Error(qualified(key) + ": expected a number");
  }
  if (!std::isfinite(v)) throw Error(qualified(key) + ": expected a finite number");
  return v;
}

bool Config::get_bool(std::string_view key) const {
  const toml::node* n = &required(key);
  if (auto v = n->value_exact<bool>()) return *v;
  throw Error(qualified(key) + ": expected true or false");
}

std::string Config::get_string(std::string_view key) const {
  const toml::node* n = &required(key);
  if (auto v = n->value_exact<std::string>()) return *v;
  throw Error(qualified(key) + ": expected a string");
}

std::vector<double> Config::get_doubles(std::string_view key) const {
  std::vector<double> out;
  const toml::node* n = find(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) throw Error(qualified(key) + ": expected an array of numbers");
  for (const toml::node& e : *a) {
    if (auto v = e.value<double>(); v && std::isfinite(*v)) {
      out.push_back(*v);
    } else {
      throw Error(qualified(key) + ": expected an array of finite numbers");
    }
  }
  return out;
}

void throw_invalid_choice(const std::string& key, const std::string& value,
                          const std::string& known) {
  throw Error(key + ": \"" + value + "\" is not one of: " + known);
}

}  // namespace mimic::sdk
