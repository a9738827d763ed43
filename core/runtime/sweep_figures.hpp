// The figures of an experiment (`mimic evaluate`, issue 11): one per metric, the metric's median
// over the completed attempts against the first swept key's values, a line per method (and per
// value of the second swept key, and per split, when there are several), error bars from the
// first to the third quartile (a standard deviation would reach below zero on a positive metric
// with one diverging attempt), a log scale where the values span more than two decades. For
// each metric in <out>/figures/: the data (<metric>.dat), the
// gnuplot script (<metric>.gp) and the figure as PNG and SVG. Without a swept key the methods
// stand side by side at one point each.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/runtime/evaluate.hpp"
#include "core/runtime/experiment.hpp"

namespace mimic {

/// The demonstrations' own value of a metric (metrics.json's demos_M1, demos_M2, demos_M3: each
/// demonstration against the others, their jerk), per value of the first swept key (one entry
/// without a sweep): the dashed reference line of the paper's Fig. 4 (M3), drawn in the figure of
/// that metric as the median over the cells.
using ReferenceLines = std::map<std::string, std::vector<std::vector<double>>>;

/// The demonstrations' references of every cell with a run folder (cells/NNNN/metrics.json).
ReferenceLines demonstrations_references(const Experiment& e, const std::filesystem::path& out);

/// Writes the figures of `groups` (merge_rows' summary) into `dir`; returns the PNGs rendered
/// (none where gnuplot is absent or fails: the data and scripts are written all the same, with a
/// warning; a metric without any point has its data and script but no figure).
std::vector<std::filesystem::path> write_sweep_figures(const Experiment& e,
                                                       const std::vector<SummaryGroup>& groups,
                                                       const std::filesystem::path& dir,
                                                       const ReferenceLines& references = {});

}  // namespace mimic
