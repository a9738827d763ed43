// Parameter schemas: the documented parameters of a plugin (its params_toml) or of a host
// section of a pipeline, and the validation of a section against them (unknown key, wrong
// type, out of range -> file:line message). A schema is built by a typed ParamTable
// (param_table.hpp) on the side that owns the parameters, and crosses the ABI as TOML text.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace mimic {

/// When an encoder reads a parameter: as it reproduces (the default); when it learns only, so
/// that a loaded model keeps its own value (its states, its fit); or both, so that a loaded model
/// was learned with its own value and reproduces with the one given.
enum class ParamStage { reproduction, learning, both };

/// One documented parameter.
struct ParamSpec {
  std::string name;
  std::vector<std::string> types;  ///< "integer", "float", "boolean", "string", "array", "table"
  std::optional<double> min, max;
  std::optional<double> above;       ///< exclusive lower bound (a width or a gain: > 0)
  std::vector<std::string> choices;  ///< allowed strings (when a string is given)
  /// An array of one value per dimension of the data (a workspace corner, joint limits):
  /// empty or of length D, which a host checks once the data are read, before any fit.
  bool per_dimension = false;
  /// A host says, when one is given beside a model file, that a learning parameter is ignored
  /// and that a both-stage one applies to the reproduction only.
  ParamStage stage = ParamStage::reproduction;
  std::string doc;
};

class ParamSchema {
 public:
  ParamSchema() = default;
  /// Parses a schema document (see mimic_plugin.params_toml); `origin` names it in errors.
  static ParamSchema parse(std::string_view toml_text, const std::string& origin);

  /// Appends a parameter; its default must be of one of its types (else Error(internal)).
  void add(ParamSpec spec, const toml::node& default_value);
  /// The schema as the TOML document parse() reads (a plugin's params_toml).
  std::string to_toml() const;

  const std::vector<ParamSpec>& params() const { return params_; }
  const ParamSpec* find(std::string_view name) const;
  const toml::node* default_of(std::string_view name) const { return defaults_.get(name); }

  /// Checks `section` (may be null = absent) of pipeline file `file` against the
  /// schema and returns it with every default filled in. Keys in `extra_keys`
  /// are left for the caller. Errors read "<file>:<line>:<col>: [<section>] <key>: ..."
  /// (or "--set <section>.<key>: ..." for command-line overrides).
  toml::table resolve(const toml::table* section, const std::string& section_name,
                      const std::string& file, const std::set<std::string>& extra_keys = {}) const;

  /// Text for `mimic describe`: one block per parameter.
  std::string describe() const;

  /// Checks every per-dimension array of a resolved section against the data's dimension D;
  /// Error: "<where>: [<section>] <key> has 3 values but the data has D = 2", <where> from
  /// `given` ("section.key" -> "file:line:col", as where() said when the section was read; a
  /// resolved copy has lost its positions) or else the file.
  void check_dimension(const toml::table& resolved, const std::string& section_name,
                       const std::string& file, int dim,
                       const std::map<std::string, std::string>& given = {}) const;

 private:
  std::vector<ParamSpec> params_;
  toml::table defaults_;
};

/// "file:line:col" of a node (of its key when given), or "--set section.key" for a
/// command-line override.
std::string where(const toml::node& node, const std::string& file, const std::string& qualified_key,
                  const toml::key* key = nullptr);

/// The TOML type name of a node: integer, float, boolean, string, array, table.
std::string toml_type_name(const toml::node& node);

/// A value as TOML writes it, with short floats (for messages and `mimic describe`).
std::string format_value(const toml::node& node);

}  // namespace mimic
