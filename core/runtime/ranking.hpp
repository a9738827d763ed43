// `mimic evaluate`'s ranking (issue 11): the methods ranked on every dataset (at each value of the
// swept keys) and overall, for each split, by the median of each ranked metric over that case's
// completed attempts. ranking.csv holds every case's medians and ranks; ranking.md the overall
// table (each method's mean rank, its first places) and, per split, one metric's medians per
// dataset with the best marked.
//
// Choices:
// - Lower is better for every ranked metric but `reached` (the fraction that reached the goal,
//   higher is better).
// - Tied medians share the mean of the ranks they span (1 and 2 tied: 1.5 each); a method with
//   no value on a case (its cell failed, or the metric does not apply: dmp's velocity RMSE) is
//   not ranked there, and its mean rank is over the cases it has.
// - First places count shared ones (three methods that all reached the goal are all first).
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/runtime/experiment.hpp"

namespace mimic {

/// The metrics ranked, in the order they are shown, and the one tabulated per dataset.
inline constexpr const char* kRankedMetrics[] = {
    "DTWD", "SEA", "velocity_rmse", "direction_error", "demo_M1", "final_distance", "reached", "M1",
    "M2",   "M3"};
inline constexpr const char* kPerDatasetMetric = "DTWD";

/// One completed attempt's metrics, as results.csv holds them.
struct AttemptScores {
  std::string method, split, dataset;
  std::vector<std::string> values;  ///< one per sweep, as shown
  std::map<std::string, double> metrics;
};

struct RankingFiles {
  std::filesystem::path csv, markdown;  ///< empty when not written (fewer than two methods)
};

/// Writes ranking.csv and ranking.md into `out` (atomically) when the experiment has two methods
/// or more.
RankingFiles write_ranking(const Experiment& e, const std::vector<AttemptScores>& attempts,
                           const std::filesystem::path& out);

}  // namespace mimic
