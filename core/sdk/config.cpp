#include "core/sdk/config.hpp"

#include "core/common/error.hpp"

namespace mimic::sdk {

Config::Config(std::string_view toml_text, std::string section) : section_(std::move(section)) {
  try {
    table_ = toml::parse(toml_text);
  } catch (const toml::parse_error& e) {
    throw Error(section_ + ": configuration is not valid TOML: " + std::string(e.description()));
  }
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

int64_t Config::get_int(std::string_view key, int64_t fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<int64_t>()) return *v;
  throw Error(qualified(key) + ": expected an integer");
}

double Config::get_double(std::string_view key, double fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<double>()) return *v;
  if (auto v = n->value_exact<int64_t>()) return static_cast<double>(*v);
  throw Error(qualified(key) + ": expected a number");
}

bool Config::get_bool(std::string_view key, bool fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (auto v = n->value_exact<bool>()) return *v;
  throw Error(qualified(key) + ": expected true or false");
}

std::string Config::get_string(std::string_view key, std::string_view fallback) const {
  const toml::node* n = find(key);
  if (!n) return std::string(fallback);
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
    if (auto v = e.value<double>()) {
      out.push_back(*v);
    } else {
      throw Error(qualified(key) + ": expected an array of numbers");
    }
  }
  return out;
}

}  // namespace mimic::sdk
