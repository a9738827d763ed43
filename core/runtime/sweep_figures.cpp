#include "core/runtime/sweep_figures.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <iterator>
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
  std::vector<double> x, median, spread;
};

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
    for (const auto& split : splits)
      for (const auto& v2 : second) {
        Series s;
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
            const double sd = spread_of(it->second);
            s.x.push_back(static_cast<double>(swept ? i : m));
            s.median.push_back(median_of(it->second));
            s.spread.push_back(std::isfinite(sd) ? sd : 0.0);
          }
        out.push_back(std::move(s));
      }
  return out;
}

}  // namespace

std::vector<fs::path> write_sweep_figures(const Experiment& e,
                                          const std::vector<SummaryGroup>& groups,
                                          const fs::path& dir) {
  make_folder(dir);
  const bool swept = !e.sweeps.empty();
  std::vector<std::string> names;  // the metrics with at least one point
  for (const char* metric : kAttemptMetrics) {
    const std::string name = metric;
    const std::vector<Series> series = series_of(e, groups, name);
    std::error_code ec;
    for (const char* ext : {".png", ".svg"}) fs::remove(dir / (name + ext), ec);  // no stale one
    write_file_atomically(dir / (name + ".dat"), [&](std::ostream& os) {
      os << "# x (index of the value) median spread, one block per line of the figure\n";
      for (const auto& s : series) {
        os << "# " << s.title << "\n";
        for (std::size_t k = 0; k < s.x.size(); ++k)
          os << s.x[k] << ' ' << s.median[k] << ' ' << s.spread[k] << '\n';
        if (s.x.empty()) os << "nan nan nan\n";  // keeps the block, and its index, in the file
        os << "\n\n";
      }
    });
    std::ostringstream gp;
    const std::string axis = swept ? e.sweeps[0].key : "method";
    gp << "# " << name << " of experiment '" << e.name << "': the median over the completed "
       << "attempts (all datasets), error bars one sample standard deviation each way.\n"
       << "set terminal pngcairo size 900,600 noenhanced\nset output '" << name << ".png.tmp'\n"
       << "set title '" << gnuplot_text("experiment " + e.name + ": " + name + " against " + axis)
       << "'\nset xlabel '" << gnuplot_text(axis) << "'\nset ylabel '"
       << gnuplot_text(metric_label(name)) << "'\n"
       << "set key outside right top vertical\nset grid\nset offsets 0.3, 0.3, 0, 0\n"
       << "set xtics (";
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
      gp << (k ? ", \\\n     " : "") << "'" << name << ".dat' index " << k
         << " using 1:2:3 with yerrorlines lw 2 pt 7 title '" << gnuplot_text(series[k].title)
         << "'";
    gp << "\nset terminal svg size 900,600 noenhanced\nset output '" << name << ".svg.tmp'\n"
       << "replot\nset output\n";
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
  for (const auto& name : names) {
    std::error_code ec;
    if (render_gnuplot(dir, name)) {
      fs::rename(dir / (name + ".svg.tmp"), dir / (name + ".svg"), ec);
      rendered.push_back(dir / (name + ".png"));
    }
    fs::remove(dir / (name + ".svg.tmp"), ec);
  }
  return rendered;
}

}  // namespace mimic
