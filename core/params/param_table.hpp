// A typed parameter table: the one place a set of parameters is declared. Each entry binds a
// name to a member of a settings struct S, with its type, its single default, its bounds or
// choices and its documentation. From it come the schema `mimic describe` prints and the ABI
// carries (a plugin's params_toml), the validation of a configuration against that schema
// (unknown key, wrong type, out of range: one message naming the key), and the typed S itself.
//
//   const ParamTable<PdSettings>& pd_table() {
//     static const ParamTable<PdSettings> t = [] {
//       ParamTable<PdSettings> t;
//       t.number("kv", &PdSettings::kv, 20.0).min(0).doc("Damping κV (1/s)");
//       t.choice("gain", &PdSettings::gain, "adaptive",
//                {{"adaptive", Gain::adaptive}, {"fixed", Gain::fixed}}).doc("...");
//       return t;
//     }();
//     return t;
//   }
//   PdSettings s = pd_table().read(&section, "controller", "pipeline.toml");  // checks, reads
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <functional>
#include <list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "core/common/error.hpp"
#include "core/params/param_schema.hpp"

namespace mimic {

namespace param_detail {
template <class M>
struct optional_of : std::false_type {
  using type = M;
};
template <class V>
struct optional_of<std::optional<V>> : std::true_type {
  using type = V;
};
}  // namespace param_detail

template <class S>
class ParamTable {
  struct Item;

 public:
  /// How an entry's node (already checked against its spec) becomes the member; `key` is the
  /// qualified name ("encoder.num_states") for messages.
  using Reader = std::function<void(S&, const toml::node&, const std::string& key)>;

  /// The entry being declared: chained calls add its bounds, keywords and documentation.
  class Entry {
   public:
    Entry& min(double v) {
      e_->spec.min = v;
      return *this;
    }
    /// An exclusive lower bound: the value must be greater (a width, a gain).
    Entry& above(double v) {
      e_->spec.above = v;
      return *this;
    }
    Entry& max(double v) {
      e_->spec.max = v;
      return *this;
    }
    Entry& doc(std::string text) {
      e_->spec.doc = std::move(text);
      return *this;
    }
    /// A string accepted in place of a number (num_states = "bic"); it reads as `value`
    /// (for a std::optional member: as empty when no value is given).
    Entry& keyword(std::string name, std::optional<double> value = std::nullopt) {
      if (std::find(e_->spec.types.begin(), e_->spec.types.end(), "string") == e_->spec.types.end())
        e_->spec.types.push_back("string");
      e_->spec.choices.push_back(name);
      e_->keywords.emplace_back(std::move(name), value);
      return *this;
    }
    /// An array of one value per dimension of the data, checked by the host before any fit.
    Entry& per_dimension() {
      e_->spec.per_dimension = true;
      return *this;
    }
    /// Read when the model is learned only (ParamStage::learning).
    Entry& learning_only() {
      e_->spec.stage = ParamStage::learning;
      return *this;
    }
    /// Read when the model is learned and when it reproduces (ParamStage::both).
    Entry& learning_and_reproduction() {
      e_->spec.stage = ParamStage::both;
      return *this;
    }
    /// The strings a custom entry accepts (checked before its reader runs).
    Entry& choices(std::vector<std::string> names) {
      for (auto& n : names) e_->spec.choices.push_back(std::move(n));
      return *this;
    }
    /// The default is this keyword rather than the number given.
    Entry& default_keyword(std::string name) {
      if (std::find(e_->spec.choices.begin(), e_->spec.choices.end(), name) ==
          e_->spec.choices.end())
        keyword(name);
      e_->default_value.insert_or_assign("v", std::move(name));
      return *this;
    }

   private:
    friend class ParamTable;
    explicit Entry(Item* e) : e_(e) {}
    Item* e_;
  };

  /// An integer or floating-point member (int, int64_t, uint64_t, double, or std::optional of
  /// one, which reads a keyword as empty). Integral members take integers only and are range
  /// checked against their type.
  template <class M>
  Entry number(std::string name, M S::*member, double default_value) {
    using V = value_type<M>;
    static_assert(std::is_arithmetic_v<V>, "number(): an arithmetic member");
    Item& e = std::integral<V>
                  ? add(std::move(name), {"integer"},
                        toml::value<int64_t>(static_cast<int64_t>(default_value)))
                  : add(std::move(name), {"float"}, toml::value<double>(default_value));
    e.read = [member](S& s, const Item& item, const toml::node& n, const std::string& key) {
      if (!n.is_string()) {
        s.*member = to_number<V>(n, key);
        return;
      }
      const std::string word = *n.value<std::string>();
      for (const auto& [name, value] : item.keywords) {
        if (name != word) continue;
        if constexpr (is_optional<M>) {
          s.*member = value ? std::optional<V>(static_cast<V>(*value)) : std::nullopt;
        } else {
          if (!value)
            throw Error(key + ": keyword \"" + word + "\" has no value", ErrorKind::internal);
          s.*member = static_cast<V>(*value);
        }
        return;
      }
      throw Error(key + ": \"" + word + "\" is not one of: " + join(item.spec.choices));
    };
    return Entry(&e);
  }

  Entry flag(std::string name, bool S::*member, bool default_value) {
    Item& e = add(std::move(name), {"boolean"}, toml::value<bool>(default_value));
    e.read = [member](S& s, const Item&, const toml::node& n, const std::string&) {
      s.*member = *n.value<bool>();
    };
    return Entry(&e);
  }

  /// A free string (a path, a name).
  Entry text(std::string name, std::string S::*member, std::string default_value) {
    Item& e = add(std::move(name), {"string"}, toml::value<std::string>(std::move(default_value)));
    e.read = [member](S& s, const Item&, const toml::node& n, const std::string&) {
      s.*member = *n.value<std::string>();
    };
    return Entry(&e);
  }

  /// One of named values, read into an enumerator (or any member type).
  template <class E>
  Entry choice(std::string name, E S::*member, std::string default_name,
               std::vector<std::pair<std::string, E>> options) {
    Item& e = add(std::move(name), {"string"}, toml::value<std::string>(std::move(default_name)));
    for (const auto& o : options) e.spec.choices.push_back(o.first);
    e.read = [member, options = std::move(options)](S& s, const Item& item, const toml::node& n,
                                                    const std::string& key) {
      const std::string v = *n.value<std::string>();
      for (const auto& [name, value] : options)
        if (name == v) {
          s.*member = value;
          return;
        }
      throw Error(key + ": \"" + v + "\" is not one of: " + join(item.spec.choices));
    };
    return Entry(&e);
  }

  /// An array of finite numbers (default empty), e.g. a workspace corner.
  Entry numbers(std::string name, std::vector<double> S::*member) {
    Item& e = add(std::move(name), {"array"}, toml::array{});
    e.read = [member](S& s, const Item&, const toml::node& n, const std::string& key) {
      s.*member = finite_numbers(*n.as_array(), key);
    };
    return Entry(&e);
  }

  /// Anything else: a value of the given types ("array|string"), read by `read`.
  Entry custom(std::string name, std::vector<std::string> types, const toml::node& default_value,
               Reader read) {
    Item& e = add(std::move(name), std::move(types), default_value);
    e.read = [read = std::move(read)](S& s, const Item&, const toml::node& n,
                                      const std::string& key) { read(s, n, key); };
    return Entry(&e);
  }

  /// Every entry of `group` (shared by several tables: the EM options), read into `member`
  /// (of G's type, or derived from it).
  template <class G, class M>
  requires std::derived_from<M, G>
  void include(M S::*member, const ParamTable<G>& group) {
    for (const auto& g : group.items_) {
      Item& e = add(g.spec.name, g.spec.types, *g.default_value.get("v"));
      e.spec = g.spec;
      e.keywords = g.keywords;
      e.read = [member, read = g.read](S& s, const Item& item, const toml::node& n,
                                       const std::string& key) {
        typename ParamTable<G>::Item
            as_group;  // the same spec and keywords, for the group's reader
        as_group.spec = item.spec;
        as_group.keywords = item.keywords;
        read(static_cast<G&>(s.*member), as_group, n, key);
      };
    }
    for (const auto& c : group.checks_)
      checks_.push_back([member, c](const S& s, const std::string& section) {
        c(static_cast<const G&>(s.*member), section);
      });
  }

  /// Marks every entry declared so far as read when learning only (ParamStage::learning): a
  /// table of fitting options, or an encoder whose step reads its model alone.
  void all_learning_only() {
    for (Item& e : items_) e.spec.stage = ParamStage::learning;
  }

  /// A check across entries, run after all are read (workspace_lower below workspace_upper);
  /// it throws Error naming the keys, `section` ("encoder") qualifying them.
  void check(std::function<void(const S&, const std::string& section)> f) {
    checks_.push_back(std::move(f));
  }

  /// The schema: for `mimic describe`, for validating a pipeline section, and (to_toml())
  /// for a plugin's params_toml.
  ParamSchema schema() const {
    ParamSchema s;
    for (const auto& e : items_) s.add(e.spec, *e.default_value.get("v"));
    return s;
  }

  /// Reads a section already resolved against schema() (every key present and checked).
  /// A key also in `given` (the section as written, already checked) is read from there, so
  /// that messages can point at its file and line (a resolved copy has lost them).
  S read_resolved(const toml::table& resolved, const std::string& section,
                  const toml::table* given = nullptr) const {
    S s{};
    for (const auto& e : items_) {
      const toml::node* n = given ? given->get(e.spec.name) : nullptr;
      if (!n) n = resolved.get(e.spec.name);
      if (!n) n = e.default_value.get("v");
      e.read(s, e, *n, section + "." + e.spec.name);
    }
    for (const auto& c : checks_) c(s, section);
    return s;
  }

  /// Checks `section` (null = absent) of `file` against the schema, then reads it; errors
  /// read "<file>:<line>:<col>: [<section>] <key>: ...".
  S read(const toml::table* section, const std::string& section_name,
         const std::string& file) const {
    return read_resolved(schema().resolve(section, section_name, file), section_name, section);
  }

  /// An array of finite numbers, or an error naming `key`.
  static std::vector<double> finite_numbers(const toml::array& a, const std::string& key) {
    std::vector<double> out;
    for (const toml::node& x : a) {
      auto v = x.value<double>();
      if (!v || !std::isfinite(*v)) throw Error(key + ": expected an array of finite numbers");
      out.push_back(*v);
    }
    return out;
  }

 private:
  template <class>
  friend class ParamTable;

  template <class M>
  static constexpr bool is_optional = param_detail::optional_of<M>::value;
  template <class M>
  using value_type = typename param_detail::optional_of<M>::type;

  struct Item {
    ParamSpec spec;
    toml::table default_value;  ///< {"v": default}: a node of any type, owned
    std::vector<std::pair<std::string, std::optional<double>>> keywords;
    std::function<void(S&, const Item&, const toml::node&, const std::string&)> read;
  };

  static std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  Item& add(std::string name, std::vector<std::string> types, const toml::node& default_value) {
    Item e;
    e.spec.name = std::move(name);
    e.spec.types = std::move(types);
    e.default_value.insert("v", default_value);
    items_.push_back(std::move(e));
    return items_.back();
  }

  template <class V>
  static V to_number(const toml::node& n, const std::string& key) {
    if constexpr (std::integral<V>) {
      const auto v = n.value_exact<int64_t>();
      if (!v) throw Error(key + ": expected an integer");
      if (!std::in_range<V>(*v)) throw Error(key + ": " + std::to_string(*v) + " is out of range");
      return static_cast<V>(*v);
    } else {
      const auto v = n.value<double>();
      if (!v || !std::isfinite(*v)) throw Error(key + ": expected a finite number");
      return static_cast<V>(*v);
    }
  }

  std::list<Item> items_;  ///< a list: an Entry's pointer stays valid as entries are added
  std::vector<std::function<void(const S&, const std::string&)>> checks_;
};

}  // namespace mimic
