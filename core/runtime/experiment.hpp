// `mimic evaluate`'s experiments (issue 11): a base pipeline, the methods to compare (an
// encoder and controller with their parameters, as pipeline overrides), the datasets, and one or
// two swept pipeline keys, read from a TOML file; and the cells they span, each a pipeline with
// its overrides. The file:
//
//   [experiment]
//   name = "states"                          # default: the file's stem
//   pipeline = "../pipelines/fig3_hmm.toml"  # the base pipeline; omitted: the embedded default
//   set = ["reproduction.steps = 300"]       # overrides for every cell (optional)
//
//   [[method]]                               # at least one
//   name = "hmm"
//   set = ["encoder.plugin = \"hmm\"", "controller.plugin = \"adaptive_pd\""]
//
//   [[dataset]]                              # optional: without, one dataset, the base's
//   name = "seed 1"
//   set = ["data.seed = 1"]
//
//   [[dataset]]                              # or one dataset per file of a glob (relative to
//   files = "../../../shared/data/lasa/*.mat"  # this file), named by its stem, its path given
//   exclude = ["Multi_Models_*"]             # as data.path; names (stems) to leave out
//   set = ["data.source = \"lasa\""]
//
//   [[sweep]]                                # optional, at most two
//   key = "encoder.num_states"
//   values = [2, 4, 8]
//
// A sweep's key may also be a name without a dot (`key = "K"`): a parameter each method maps
// onto its own pipeline key (`[[method]] keys = { K = "encoder.num_basis" }`, or "" where it does
// not apply: that method then runs the same at every value). Every method must map it.
//
// An override is what `mimic run --set` takes (section.key=value, the value as TOML).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mimic {

/// A named set of pipeline overrides (a method or a dataset).
struct NamedOverrides {
  std::string name;
  std::vector<std::string> set;
  /// A method's pipeline key for each named sweep ("" where it does not apply).
  std::map<std::string, std::string> keys;
};

/// A swept pipeline key (or a named parameter the methods map, `named`) and its values, as
/// TOML literals (`4`, `0.5`, `"bic"`) and as shown (`4`, `0.5`, `bic`).
struct Sweep {
  std::string key;
  bool named = false;
  std::vector<std::string> literals, shown;
};

struct Experiment {
  std::string name;
  std::filesystem::path file;      ///< the experiment file, as given
  std::filesystem::path pipeline;  ///< the base pipeline, resolved against file's folder; empty:
                                   ///< the embedded default pipeline
  std::vector<std::string> set;    ///< overrides for every cell
  std::vector<NamedOverrides> methods, datasets;
  std::vector<Sweep> sweeps;  ///< 0, 1 or 2
};

/// One cell: a method on a dataset at one value of each swept key.
struct Cell {
  int index = 0;
  std::string method, dataset;
  std::vector<std::string> values;     ///< one per sweep, as shown
  std::vector<std::string> overrides;  ///< the experiment's, the method's, the dataset's, then
                                       ///< the swept keys'
  /// "hmm on seed 1, encoder.num_states = 4".
  std::string label(const Experiment& e) const;
};

/// At most this many cells in one experiment (a typo in a sweep should not queue a million runs).
inline constexpr int kMaxCells = 100000;

/// Reads and checks an experiment file. Throws mimic::Error naming the file, the table and the
/// key, and what was expected.
Experiment read_experiment(const std::filesystem::path& file);

/// The cells in a fixed order (their indices): methods outermost, then datasets, then the
/// first sweep's values, then the second's.
std::vector<Cell> experiment_cells(const Experiment& e);

}  // namespace mimic
