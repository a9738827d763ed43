// `mimic compare RUN_DIR...` (issue 11): methods side by side on the same data. Each run folder
// (as `mimic run` or a `mimic evaluate` cell writes it) gives its pipeline's plugins, its
// metrics.json and its trajectories; the comparison is a table of their metrics
// (comparison.csv, comparison.md) and one figure with a panel per run on common axes
// (comparison.png and .svg beside its script and data).
//
// Choices:
// - Runs whose demonstrations differ (demos.csv not the same text) are still compared, with a
//   warning in the log and in comparison.md: the point of the figure is the same data.
// - The figure shows x1-x2 (x1 against time for D = 1), every attempt's kept samples from
//   reproductions.csv read at most kMaxComparedRows rows per attempt (evenly spaced).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mimic {

inline constexpr long kMaxComparedRows = 4000;

struct ComparisonFiles {
  std::filesystem::path csv, markdown, figure;  ///< figure empty without gnuplot
  bool same_data = true;
};

/// Throws mimic::Error naming the folder and the file for a run folder that is not one (no
/// metrics.json, pipeline.toml, demos.csv or reproductions.csv, or one that does not parse), and
/// for fewer than one run.
ComparisonFiles compare_runs(const std::vector<std::filesystem::path>& runs,
                             const std::filesystem::path& out);

}  // namespace mimic
