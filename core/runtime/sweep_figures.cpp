#include "core/runtime/sweep_figures.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/runtime/plots.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

/// What a metric measures (Sec. III-C, core/eval/metrics.hpp), for the y axis.
const char* metric_label(const std::string& m) {
  if (m == "M1") return "M1: mean distance to the demonstrations, time-aligned (data units)";
  if (m == "M2") return "M2: mean distance to the demonstrations after DTW (data units)";
  if (m == "M3") return "M3: mean jerk (data units / s^3)";
  if (m == "M4") return "M4: learning time (s)";
  if (m == "M5") return "M5: time per encoder + controller step (s)";
  if (m == "demo_M1") return "M1 against its own demonstration, over its duration (data units)";
  if (m == "demo_M2") return "M2 against its own demonstration, over its duration (data units)";
  if (m == "demo_M3") return "M3 over its demonstration's duration (data units / s^3)";
  if (m == "velocity_rmse") return "velocity RMSE on the demonstrations' points (data units / s)";
  if (m == "direction_error") return "direction error on the demonstrations' points (0-2)";
  if (m == "DTWD") return "DTW distance to its demonstration, summed along the path (data units)";
  if (m == "SEA") return "swept error area (data units^2)";
  if (m == "final_distance") return "final distance to the goal (data units)";
  if (m == "final_speed") return "final speed (data units / s)";
  if (m == "reached") return "fraction of rollouts that reached the goal at rest";
  return "";
}

/// One line of a figure: a method on one split (train, test, other starts) where there are
/// several, at one value of the second swept key when there is one.
struct Series {
  std::string title;
  bool reference = false;  ///< the demonstrations' own value: a dashed black line
  std::size_t method = 0, split = 0, second = 0;  ///< indices: its colour, point and dash
  std::vector<double> x, median, low, high;       ///< the median and its interquartile range
};

/// A colour per method (colour-blind safe, Wong 2011), a point type per split, a dash type per
/// value of the second swept key.
constexpr const char* kMethodColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7",
                                          "#e69f00", "#56b4e9", "#000000", "#f0e442"};
constexpr int kSplitPoints[] = {7, 5, 9, 13, 11};

std::vector<Series> series_of(const Experiment& e, const std::vector<SummaryGroup>& groups,
                              const std::string& metric) {
  std::vector<Series> out;
  const bool swept = !e.sweeps.empty();
  const std::vector<std::string> second =
      e.sweeps.size() > 1 ? e.sweeps[1].shown : std::vector<std::string>{""};
  std::vector<std::string> splits;  // in the order they first appear
  for (const auto& g : groups)
    if (std::find(splits.begin(), splits.end(), g.split) == splits.end()) splits.push_back(g.split);
  for (std::size_t m = 0; m < e.methods.size(); ++m)
    for (std::size_t k = 0; k < splits.size(); ++k)
      for (std::size_t j = 0; j < second.size(); ++j) {
        const std::string& split = splits[k];
        const std::string& v2 = second[j];
        Series s;
        s.method = m;
        s.split = k;
        s.second = j;
        // The splits side by side around each value, so their error bars do not hide each other.
        const double shift =
            0.12 * (static_cast<double>(k) - 0.5 * static_cast<double>(splits.size() - 1));
        s.title =
            e.methods[m].name + (e.sweeps.size() > 1 ? ", " + e.sweeps[1].key + " = " + v2 : "");
        if (splits.size() > 1) s.title += split.empty() ? " (other starts)" : " (" + split + ")";
        const std::size_t points = swept ? e.sweeps[0].shown.size() : 1;
        for (std::size_t i = 0; i < points; ++i)
          for (const auto& g : groups) {
            if (g.method != e.methods[m].name || g.split != split) continue;
            if (swept && g.values[0] != e.sweeps[0].shown[i]) continue;
            if (e.sweeps.size() > 1 && g.values[1] != v2) continue;
            const auto it = g.metrics.find(metric);
            if (it == g.metrics.end() || it->second.empty()) continue;
            s.x.push_back(static_cast<double>(swept ? i : m) + shift);
            s.median.push_back(median_of(it->second));
            s.low.push_back(quantile_of(it->second, 0.25));
            s.high.push_back(quantile_of(it->second, 0.75));
          }
        out.push_back(std::move(s));
      }
  return out;
}

}  // namespace

ReferenceLines demonstrations_references(const Experiment& e, const fs::path& out) {
  // metric of the figure <- key of metrics.json
  const std::pair<const char*, const char*> keys[] = {
      {"M1", "demos_M1"}, {"M2", "demos_M2"}, {"M3", "demos_M3"}, {"demo_M3", "demos_M3"}};
  const std::size_t points = e.sweeps.empty() ? 1 : e.sweeps[0].shown.size();
  ReferenceLines lines;
  for (const Cell& cell : experiment_cells(e)) {
    std::ifstream in(cell_folder(out, cell.index) / "metrics.json");
    if (!in) continue;  // a failed cell, or one not run yet
    const auto m = nlohmann::json::parse(in, nullptr, false);
    if (!m.is_object()) continue;
    std::size_t x = 0;
    if (!e.sweeps.empty())
      x = static_cast<std::size_t>(
          std::find(e.sweeps[0].shown.begin(), e.sweeps[0].shown.end(), cell.values[0]) -
          e.sweeps[0].shown.begin());
    for (const auto& [metric, key] : keys) {
      if (!m.contains(key) || !m[key].is_number()) continue;
      auto& line = lines[metric];
      line.resize(points);
      if (x < points) line[x].push_back(m[key].get<double>());
    }
  }
  return lines;
}

std::vector<fs::path> write_sweep_figures(const Experiment& e,
                                          const std::vector<SummaryGroup>& groups,
                                          const fs::path& dir, const ReferenceLines& references) {
  make_folder(dir);
  const bool swept = !e.sweeps.empty();
  std::vector<std::string> names;  // the metrics with at least one point
  for (const char* metric : kAttemptMetrics) {
    const std::string name = metric;
    std::vector<Series> series = series_of(e, groups, name);
    if (const auto it = references.find(name); it != references.end()) {
      Series r;
      r.title = "demonstrations";  // their own value of the metric
      r.reference = true;
      for (std::size_t i = 0; i < it->second.size(); ++i) {
        if (it->second[i].empty()) continue;
        const double m = median_of(it->second[i]);
        const std::vector<double> at =
            swept ? std::vector<double>{static_cast<double>(i)}
                  : std::vector<double>{-0.3, static_cast<double>(e.methods.size()) - 0.7};
        for (const double x : at) {
          r.x.push_back(x);
          r.median.push_back(m);
          r.low.push_back(quantile_of(it->second[i], 0.25));
          r.high.push_back(quantile_of(it->second[i], 0.75));
        }
      }
      if (!r.x.empty()) series.push_back(std::move(r));
    }
    std::error_code ec;
    for (const char* ext : {".png", ".svg"}) fs::remove(dir / (name + ext), ec);  // no stale one
    write_file_atomically(dir / (name + ".dat"), [&](std::ostream& os) {
      os << "# x (index of the value) median, first and third quartiles; one block per line of "
            "the figure\n";
      for (const auto& s : series) {
        os << "# " << s.title << "\n";
        for (std::size_t k = 0; k < s.x.size(); ++k)
          os << s.x[k] << ' ' << s.median[k] << ' ' << s.low[k] << ' ' << s.high[k] << '\n';
        if (s.x.empty()) os << "nan nan nan nan\n";  // keeps the block, and its index, in the file
        os << "\n\n";
      }
    });
    std::ostringstream gp;
    const std::string axis = swept ? e.sweeps[0].key : "method";
    // A metric whose medians and quartiles are all positive and span more than two decades
    // (jerk, times, DTW distances with a diverging method) is drawn on a log scale.
    double smallest = INFINITY, largest = 0.0;
    for (const auto& line : series)
      for (std::size_t k = 0; k < line.x.size(); ++k) {
        smallest = std::min({smallest, line.low[k], line.median[k]});
        largest = std::max({largest, line.high[k], line.median[k]});
      }
    const bool log_scale = smallest > 0.0 && largest > 100.0 * smallest;
    gp << "# " << name << " of experiment '" << e.name << "': the median over the completed "
       << "attempts (all datasets), error bars from the first to the third quartile"
       << (log_scale ? "; log scale (the values span more than two decades)" : "") << ".\n"
       << gnuplot_terminal(name, 900, 600) << "set title '"
       << gnuplot_text("experiment " + e.name + ": " + name + " against " + axis)
       << "'\nset xlabel '" << gnuplot_text(axis) << "'\nset ylabel '"
       << gnuplot_text(metric_label(name)) << "'\n"
       << "set key outside right top vertical\nset grid\nset offsets 0.3, 0.3, 0, 0\n"
       << (log_scale ? "set logscale y\n" : "") << "set xtics (";
    const std::vector<std::string> ticks = [&] {
      std::vector<std::string> t;
      if (swept) return e.sweeps[0].shown;
      for (const auto& m : e.methods) t.push_back(m.name);
      return t;
    }();
    for (std::size_t i = 0; i < ticks.size(); ++i)
      gp << (i ? ", " : "") << "'" << gnuplot_text(ticks[i]) << "' " << i;
    gp << ")\nplot ";
    for (std::size_t k = 0; k < series.size(); ++k)
      if (series[k].reference)
        gp << (k ? ", \\\n     " : "") << "'" << name << ".dat' index " << k
           << " using 1:2 with lines lw 2 dt 2 lc rgb '#000000' title '"
           << gnuplot_text(series[k].title) << "'";
      else
        gp << (k ? ", \\\n     " : "") << "'" << name << ".dat' index " << k
           << " using 1:2:3:4 with yerrorlines lw 2 lc rgb '"
           << kMethodColours[series[k].method % std::size(kMethodColours)] << "' pt "
           << kSplitPoints[series[k].split % std::size(kSplitPoints)] << " dt "
           << series[k].second % 5 + 1 << " title '" << gnuplot_text(series[k].title) << "'";
    gp << "\n";
    write_file_atomically(dir / (name + ".gp"), gp.str());
    bool any = false;
    for (const auto& line : series) any = any || !line.x.empty();
    if (any) names.push_back(name);  // gnuplot refuses a plot of no point at all
  }
  std::vector<fs::path> rendered;
  if (!gnuplot_available()) {
    spdlog::warn("gnuplot not found: wrote the figures' data and scripts to {} but no PNG or SVG",
                 dir.string());
    return rendered;
  }
  for (const auto& name : names)
    if (render_gnuplot(dir, name)) rendered.push_back(dir / (name + ".png"));
  return rendered;
}

}  // namespace mimic
