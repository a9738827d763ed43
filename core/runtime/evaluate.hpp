// `mimic evaluate` (issue 11): an experiment's cells run as pipelines, one row per attempt.
//
// The output folder:
//   cells/NNNN/      the cell's run folder, as `mimic run` writes it
//   rows/NNNN.csv    the cell's rows, written atomically when the cell ends (failed or not):
//                    its presence is what marks the cell done, so a resumed sweep skips it and a
//                    scheduler's array tasks (`--cell N`) can run the cells anywhere
//   results.csv      every row, in cell order (merge_rows)
//   summary.csv      median, mean and spread per method and swept values
//   results.md       the summary as a Markdown table
//   ranking.csv/.md  the methods ranked per dataset and overall, per split (ranking.hpp)
//   figures/         each metric against the first swept key, a line per method (PNG and SVG)
// A row: cell, method, dataset, one column per swept key, attempt, split ("train", "test", or
// empty for an explicit start), demo (its number in the source, empty for a start that is not a
// demonstration's), status (an attempt's, or "failed" for a cell that did not run: then error
// says why), the per-attempt metrics (kAttemptMetrics, M4 the cell's learning time), seconds
// (the cell's wall time), error.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "core/runtime/experiment.hpp"
#include "core/runtime/plugin_registry.hpp"

namespace mimic {

/// The pipeline every cell starts from, as `mimic run` reads it.
struct BasePipeline {
  toml::table doc;
  std::string origin;              ///< the file, or "<default pipeline>"
  std::filesystem::path base_dir;  ///< relative data paths are tried here first
  std::string default_name;
};

/// Creates `dir` and its parents; throws mimic::Error (io) naming it when that fails.
void make_folder(const std::filesystem::path& dir);

std::filesystem::path cell_folder(const std::filesystem::path& out, int index);
std::filesystem::path cell_rows_file(const std::filesystem::path& out, int index);
/// A cell's rows in the output folder: none yet (to run), this cell's (done, successfully or
/// not), or another cell's at that index (stale: the experiment changed since they were written;
/// the cell runs again).
enum class CellState { to_run, done, stale };
CellState cell_state(const Experiment& e, const Cell& cell, const std::filesystem::path& out);

/// The columns of a row file, results.csv included.
std::vector<std::string> row_columns(const Experiment& e);

/// Runs one cell in this process: its pipeline (base + the cell's overrides) into
/// cell_folder(out, index), then its rows into cell_rows_file. A cell whose pipeline cannot be
/// resolved or run gets one row with status "failed" and the error. Returns whether it ran.
/// Throws mimic::Error only if the rows cannot be written, or (cancelled) on Ctrl-C.
bool run_cell(const Experiment& e, const Cell& cell, const BasePipeline& base,
              const std::filesystem::path& out, const PluginRegistry& registry);

/// Writes a cell's failed row (for a cell whose process ended without writing its rows).
void write_failed_cell(const Experiment& e, const Cell& cell, const std::filesystem::path& out,
                       const std::string& error, double seconds);

/// The per-attempt metrics of a row, in column order: the paper's M1-M3 and M5 (against all
/// training demonstrations, metrics.hpp) and M4 (the cell's learning time, on each of its rows);
/// for an attempt from a demonstration's start, M1-M3, velocity RMSE, ė, DTWD and SEA against
/// that demonstration alone (demo_comparison.hpp, split_metrics.hpp); for every completed
/// attempt its final distance to the goal, final speed and whether it reached the goal at rest
/// (1 or 0: its mean is the fraction that reached).
// clang-format off
inline constexpr const char* kAttemptMetrics[] = {
    "M1", "M2", "M3", "M4", "M5",
    "demo_M1", "demo_M2", "demo_M3", "velocity_rmse", "direction_error", "DTWD", "SEA",
    "final_distance", "final_speed", "reached"};
// clang-format on

/// One line of summary.csv: a method at one value of each swept key, over the datasets and the
/// attempts that completed.
struct SummaryGroup {
  std::string method;
  std::string split;                ///< "train", "test", or "" (attempts from explicit starts)
  std::vector<std::string> values;  ///< one per sweep, as shown
  int attempts = 0, failed_cells = 0;
  std::map<std::string, std::vector<double>> metrics;  ///< metric -> one value per attempt
};

double median_of(std::vector<double> v);  ///< NaN for none
/// The q-quantile (0 <= q <= 1), linear between the order statistics (NaN for none).
double quantile_of(std::vector<double> v, double q);
double mean_of(const std::vector<double>& v);
double spread_of(const std::vector<double>& v);  ///< the sample standard deviation (n - 1)

struct MergeReport {
  int cells = 0;    ///< in the experiment
  int missing = 0;  ///< without rows yet
  int failed = 0;   ///< cells that did not run
  int rows = 0;
  std::filesystem::path results, summary, table;
  std::filesystem::path ranking;  ///< ranking.md (ranking.hpp), empty with a single method
  std::vector<std::filesystem::path> figures;  ///< the PNG of each metric (sweep_figures.hpp)
};

/// Combines the rows of every cell into results.csv, summary.csv, results.md and the figures of
/// sweep_figures.hpp (each file written atomically). Cells without rows are left out (and
/// counted). Throws mimic::Error (io) naming a row file that cannot be read, does not have the
/// experiment's columns or holds another cell's rows.
MergeReport merge_rows(const Experiment& e, const std::filesystem::path& out);

}  // namespace mimic
