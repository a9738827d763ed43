// The host's commands. Each returns the process exit code; errors are thrown as
// mimic::Error and printed by main as one line.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mimic::host {

/// What every command that loads plugins shares.
struct PluginArgs {
  std::vector<std::filesystem::path> plugin_dirs;
  bool allow_unsafe_plugins = false;  ///< --allow-unsafe-plugins
  bool first_plugin_wins = false;     ///< --first-plugin-wins
};

struct RunArgs {
  std::string pipeline;  ///< empty = the embedded default pipeline
  std::string out;       ///< empty = [output] dir, else runs/<name>
  PluginArgs plugin;
  std::vector<std::string> overrides;  ///< section.key=value
};

/// `mimic evaluate` (core/runtime/evaluate.hpp): an experiment's cells, each in a child process.
struct EvaluateArgs {
  std::string experiment;  ///< the experiment TOML file
  std::string out;         ///< empty = evaluations/<name>
  int jobs = 0;            ///< cells at once; 0 = the machine's cores
  bool list = false;       ///< print the cells and stop
  int cell = -1;           ///< >= 0: run this cell alone, in this process
  bool merge = false;      ///< only merge the rows written so far
  bool slurm = false;      ///< write the Slurm job array of the cells to run (slurm_job.hpp)
  bool submit = false;     ///< and submit it with sbatch
  std::vector<std::string> sbatch;  ///< more #SBATCH options
  PluginArgs plugin;
};

int run(const RunArgs& args);
int evaluate(const EvaluateArgs& args);
int plugins(const PluginArgs& args);
int analyze(const std::filesystem::path& run_dir);
/// `mimic compare RUN_DIR... [--out DIR]`: the runs' metrics side by side and one figure.
int compare(const std::vector<std::string>& runs, const std::string& out);
int describe(const std::string& id, bool as_schema, const PluginArgs& args);

}  // namespace mimic::host
