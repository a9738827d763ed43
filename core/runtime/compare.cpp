// Runs side by side (compare.hpp).
#include "core/runtime/compare.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/data/csv_loader.hpp"
#include "core/runtime/plots.hpp"
#include "core/runtime/table_text.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

/// The metrics shown for each run: the paper's means, then each block's.
constexpr const char* kMeanMetrics[] = {"M1", "M2", "M3", "M5"};
constexpr const char* kBlockMetrics[] = {
    "M1", "DTWD", "SEA", "velocity_rmse", "direction_error", "final_distance"};

struct Run {
  fs::path dir;
  std::string name, encoder, controller, demos_text;
  nlohmann::json metrics;
  int dim = 0;
  /// Per attempt, its kept rows: t x1 x2 (x2 = 0 for D = 1).
  std::vector<std::vector<std::array<double, 3>>> paths;
  std::vector<long> rows;  ///< per attempt, its rows in reproductions.csv
};

std::string shown(const nlohmann::json& v) {
  return v.is_number() ? short_number(v.get<double>()) : "-";
}

/// A table cell: as comparison.md shows it (4 significant digits, "-" where there is none) and
/// as comparison.csv holds it (the value itself, to the last digit; empty where there is none).
struct TableCell {
  std::string shown, exact;
};

TableCell cell(const nlohmann::json& v) {
  if (!v.is_number()) return {"-", ""};
  return {shown(v), exact_number(v.get<double>())};
}

TableCell text_cell(const std::string& s) { return {s, s}; }

std::vector<std::string> split_csv(const std::string& line, const std::string& where) {
  std::string text = line;
  if (!text.empty() && text.back() == '\r') text.pop_back();
  return csv_split(text, where);
}

/// reproductions.csv's rows per attempt (attempt,step,t,x1..xD,...), thinned to at most
/// kMaxComparedRows per attempt.
void read_paths(Run& run) {
  const fs::path file = run.dir / "reproductions.csv";
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line))
    throw Error(file.string() + ": cannot read it (a run folder of mimic run?)", ErrorKind::io);
  const auto header = split_csv(line, file.string());
  if (header.size() < 4 || header[0] != "attempt" || header[2] != "t" || header[3] != "x1")
    throw Error(file.string() + ": expected the header attempt,step,t,x1,...", ErrorKind::io);
  run.dim = static_cast<int>(std::count_if(header.begin(), header.end(), [](const std::string& h) {
    return h.size() > 1 && h[0] == 'x';
  }));
  std::vector<std::vector<std::array<double, 3>>> all;
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    const auto f = split_csv(line, file.string() + ":" + std::to_string(row + 1));
    if (f.size() < header.size())
      throw Error(file.string() + ":" + std::to_string(row) + ": expected " +
                      std::to_string(header.size()) + " fields",
                  ErrorKind::io);
    char* end = nullptr;
    const long attempt = std::strtol(f[0].c_str(), &end, 10);
    if (attempt < 1 || attempt > 1000000)
      throw Error(file.string() + ":" + std::to_string(row) + ": attempt '" + f[0] + "'",
                  ErrorKind::io);
    if (static_cast<long>(all.size()) < attempt) all.resize(static_cast<std::size_t>(attempt));
    all[static_cast<std::size_t>(attempt - 1)].push_back(
        {std::strtod(f[2].c_str(), nullptr), std::strtod(f[3].c_str(), nullptr),
         run.dim > 1 ? std::strtod(f[4].c_str(), nullptr) : 0.0});
  }
  for (auto& path : all) {
    const long n = static_cast<long>(path.size());
    run.rows.push_back(n);
    const long every = std::max<long>(1, (n + kMaxComparedRows - 1) / kMaxComparedRows);
    std::vector<std::array<double, 3>> kept;
    for (long k = 0; k < n; k += every) kept.push_back(path[static_cast<std::size_t>(k)]);
    if (n > 0 && (n - 1) % every != 0) kept.push_back(path.back());  // the end, where it rests
    run.paths.push_back(std::move(kept));
  }
}

/// The fields of metrics.json that compare reads, with the types mimic run writes them in.
void check_metrics(const nlohmann::json& m, const fs::path& file) {
  const auto wrong = [&](const std::string& key, const char* expected) {
    return Error(
        file.string() + ": " + key + " is not " + expected + " (a run folder of mimic run?)",
        ErrorKind::io);
  };
  for (const char* key : {"encoder", "controller"})
    if (m.contains(key) && !m[key].is_string()) throw wrong(key, "a string");
  for (const char* key : {"mean", "train", "test"})
    if (m.contains(key) && !m[key].is_object()) throw wrong(key, "an object");
  if (m.contains("test") && m["test"].contains("completed") &&
      !m["test"]["completed"].is_number_integer())
    throw wrong("test.completed", "an integer");
  if (!m.contains("attempts") || !m["attempts"].is_array()) throw wrong("attempts", "an array");
  if (!m.contains("record_stride") || !m["record_stride"].is_number_integer() ||
      m["record_stride"].get<int64_t>() < 1)
    throw wrong("record_stride", "an integer >= 1");
  for (std::size_t a = 0; a < m["attempts"].size(); ++a) {
    const auto& at = m["attempts"][a];
    if (!at.is_object() || !at.contains("steps") || !at["steps"].is_number_integer() ||
        at["steps"].get<int64_t>() < 0)
      throw wrong("attempts[" + std::to_string(a) + "].steps", "an integer >= 0");
  }
}

/// Every attempt of metrics.json has its rows in reproductions.csv, (steps - 1) / stride + 1
/// of them: a file cut at a line boundary, or one from another run, is refused.
void check_rows(Run& run) {
  const auto& attempts = run.metrics["attempts"];
  const int64_t stride = run.metrics["record_stride"].get<int64_t>();
  const fs::path file = run.dir / "reproductions.csv";
  if (run.rows.size() > attempts.size())
    throw Error(file.string() + ": " + std::to_string(run.rows.size()) + " attempts, " +
                    (run.dir / "metrics.json").string() + " lists " +
                    std::to_string(attempts.size()) + " (files of two runs?)",
                ErrorKind::io);
  for (std::size_t a = 0; a < attempts.size(); ++a) {
    const int64_t steps = attempts[a]["steps"].get<int64_t>();
    const int64_t expected = steps > 0 ? (steps - 1) / stride + 1 : 0;
    const long have = a < run.rows.size() ? run.rows[a] : 0;
    if (have != expected)
      throw Error(file.string() + ": attempt " + std::to_string(a + 1) + " has " +
                      std::to_string(have) + " rows where its " + std::to_string(steps) +
                      " steps in metrics.json make " + std::to_string(expected) +
                      " (a cut or mixed run folder?)",
                  ErrorKind::io);
  }
}

/// "runs/x/" as "runs/x" (lexically normal), so that its name is x.
fs::path without_trailing_slash(const fs::path& p) {
  const fs::path n = p.lexically_normal();
  return n.has_filename() || !n.has_parent_path() ? n : n.parent_path();
}

Run read_run(const fs::path& dir) {
  Run run;
  run.dir = dir;
  run.name = without_trailing_slash(fs::absolute(dir)).filename().string();
  if (run.name.empty()) run.name = dir.string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(dir.string() + ": not a run folder (expected the folder mimic run wrote)",
                ErrorKind::io);
  const std::string metrics = read_input_file(dir / "metrics.json", kMaxModelBytes, "metrics file");
  run.metrics = nlohmann::json::parse(metrics, nullptr, false);
  if (!run.metrics.is_object())
    throw Error((dir / "metrics.json").string() + ": not JSON (a run folder of mimic run?)",
                ErrorKind::io);
  check_metrics(run.metrics, dir / "metrics.json");
  run.encoder = run.metrics.value("encoder", "?");
  run.controller = run.metrics.value("controller", "?");
  run.demos_text = read_input_file(dir / "demos.csv", kMaxModelBytes, "demonstrations file");
  read_paths(run);
  check_rows(run);
  return run;
}

}  // namespace

ComparisonFiles compare_runs(const std::vector<fs::path>& dirs, const fs::path& out) {
  if (dirs.empty()) throw Error("mimic compare: no run folder given");
  std::vector<Run> runs;
  for (const auto& d : dirs) runs.push_back(read_run(d));
  ComparisonFiles files;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (std::error_code same; fs::equivalent(runs[i].dir, runs[j].dir, same))
        spdlog::warn("{} and {} are the same run folder: it is compared with itself",
                     runs[j].dir.string(), runs[i].dir.string());
  for (const auto& r : runs)
    if (r.demos_text != runs.front().demos_text) {
      files.same_data = false;
      spdlog::warn("{} and {} were not run on the same demonstrations (demos.csv differs)",
                   runs.front().dir.string(), r.dir.string());
    }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw Error(out.string() + ": cannot create the folder: " + ec.message(), ErrorKind::io);
  const std::vector<std::string> blocks = [&] {
    std::vector<std::string> b;
    for (const char* name : {"train", "test"})
      for (const auto& r : runs)
        if (r.metrics.contains(name)) {
          b.push_back(name);
          break;
        }
    return b;
  }();

  // The table. A run is named by its folder, or by the path given where two folders share a
  // name (runs/a/x and runs/b/x).
  for (const auto& r : runs)
    if (std::count_if(runs.begin(), runs.end(), [&](const Run& o) { return o.name == r.name; }) >
        1) {
      for (auto& each : runs) each.name = without_trailing_slash(each.dir).string();
      break;
    }
  std::vector<std::string> header = {"run", "encoder", "controller", "M4"};
  for (const char* m : kMeanMetrics) header.push_back(std::string(m) + " (mean)");
  std::vector<std::string> csv_header = header;
  for (const auto& b : blocks) {
    for (const char* m : kBlockMetrics) {
      header.push_back(b + " " + m);
      csv_header.push_back(b + " " + m);
    }
    header.push_back(b + " reached");  // "3/3" in the table, two columns in the CSV
    csv_header.push_back(b + " reached");
    csv_header.push_back(b + " completed");
  }
  std::vector<std::vector<TableCell>> rows;
  for (const auto& r : runs) {
    std::vector<TableCell> row = {text_cell(r.name), text_cell(r.encoder), text_cell(r.controller),
                                  cell(r.metrics["M4"])};
    for (const char* m : kMeanMetrics)
      row.push_back(r.metrics.contains("mean") ? cell(r.metrics["mean"][m]) : TableCell{"-", ""});
    for (const auto& b : blocks) {
      const nlohmann::json block = r.metrics.contains(b) ? r.metrics[b] : nlohmann::json::object();
      for (const char* m : kBlockMetrics)
        row.push_back(block.contains(m) ? cell(block[m]) : TableCell{"-", ""});
      if (block.contains("reached")) {
        const std::string reached = std::to_string(block["reached"].get<int>()),
                          completed = std::to_string(block.value("completed", 0));
        row.push_back({reached + "/" + completed, reached});
        row.push_back({"", completed});  // CSV only
      } else {
        row.push_back({"-", ""});
        row.push_back({"", ""});
      }
    }
    rows.push_back(std::move(row));
  }
  files.csv = out / "comparison.csv";
  write_file_atomically(files.csv, [&](std::ostream& os) {
    for (std::size_t i = 0; i < csv_header.size(); ++i)
      os << (i ? "," : "") << csv_field(csv_header[i]);
    os << "\n";
    for (const auto& row : rows) {
      for (std::size_t i = 0; i < row.size(); ++i) os << (i ? "," : "") << csv_field(row[i].exact);
      os << "\n";
    }
  });
  files.markdown = out / "comparison.md";
  write_file_atomically(files.markdown, [&](std::ostream& os) {
    os << "# " << runs.size() << " runs side by side\n\n";
    if (!files.same_data)
      os << "**Not the same demonstrations**: the runs' demos.csv differ; the metrics compare "
            "different data.\n\n";
    os << "M1-M5 are the paper's (the means over each run's attempts); the train and test "
          "columns are each rollout against its own demonstration (metrics.json's blocks).\n\n|";
    for (const auto& h : header) os << " " << markdown_cell(h) << " |";
    os << "\n|";
    for (std::size_t i = 0; i < header.size(); ++i) os << "---|";
    os << "\n";
    for (const auto& row : rows) {
      os << "|";
      for (std::size_t i = 0; i < row.size(); ++i)
        if (!csv_header[i].ends_with(" completed"))  // shown with "reached"
          os << " " << markdown_cell(row[i].shown) << " |";
      os << "\n";
    }
  });

  // The figure: a panel per run, on common axes.
  const fs::path data = out / "comparison.dat";
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  const bool planar = runs.front().dim >= 2;
  const auto extend = [&](double a, double b) {
    if (!std::isfinite(a) || !std::isfinite(b)) return;
    lo[0] = std::min(lo[0], a), hi[0] = std::max(hi[0], a);
    lo[1] = std::min(lo[1], b), hi[1] = std::max(hi[1], b);
  };
  write_file_atomically(data, [&](std::ostream& os) {
    os << "# for each run: index 2r its demonstrations (t x1 x2), index 2r + 1 its attempts\n";
    for (const auto& r : runs) {
      // demos.csv: demo,t,x1,x2,... (the format write_csv writes)
      std::istringstream demos(r.demos_text);
      std::string line, last;
      std::getline(demos, line);
      bool any = false;
      while (std::getline(demos, line)) {
        const auto f = split_csv(line, (r.dir / "demos.csv").string());
        if (f.size() < 3) continue;
        if (any && f[0] != last) os << "\n";
        last = f[0];
        const double t = std::strtod(f[1].c_str(), nullptr),
                     x1 = std::strtod(f[2].c_str(), nullptr);
        const double x2 = f.size() > 3 && r.dim > 1 ? std::strtod(f[3].c_str(), nullptr) : 0.0;
        os << t << ' ' << x1 << ' ' << x2 << "\n";
        planar ? extend(x1, x2) : extend(t, x1);
        any = true;
      }
      if (!any) os << "nan nan nan\n";
      os << "\n\n";
      any = false;
      for (const auto& path : r.paths) {
        for (const auto& p : path) {
          os << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
          planar ? extend(p[1], p[2]) : extend(p[0], p[1]);
          any = true;
        }
        os << "\n";
      }
      if (!any) os << "nan nan nan\n";
      os << "\n\n";
    }
  });
  const int n = static_cast<int>(runs.size());
  const int cols = std::min(n, 3), rows_of_panels = (n + cols - 1) / cols;
  std::ostringstream gp;
  const double pad[2] = {0.05 * (hi[0] - lo[0]) + 1e-12, 0.05 * (hi[1] - lo[1]) + 1e-12};
  gp << "# " << n << " runs side by side: demonstrations grey, reproductions in the run's colour.\n"
     << gnuplot_terminal("comparison", 480 * cols, 440 * rows_of_panels + 60)
     << "set multiplot layout " << rows_of_panels << "," << cols << " title '"
     << gnuplot_text(std::to_string(n) + " runs on " +
                     (files.same_data ? std::string("the same demonstrations")
                                      : std::string("DIFFERENT demonstrations")))
     << "'\nset grid\nset key bottom right\n"
     << "set xrange [" << lo[0] - pad[0] << ":" << hi[0] + pad[0] << "]\nset yrange ["
     << lo[1] - pad[1] << ":" << hi[1] + pad[1] << "]\n"
     << (planar ? "set size ratio -1\nset xlabel 'x1'\nset ylabel 'x2'\n"
                : "set xlabel 't (s)'\nset ylabel 'x1'\n");
  constexpr const char* colours[] = {"#0072b2", "#d55e00", "#009e73",
                                     "#cc79a7", "#e69f00", "#56b4e9"};
  const std::string u = planar ? "2:3" : "1:2";
  for (int i = 0; i < n; ++i) {
    const Run& r = runs[static_cast<std::size_t>(i)];
    const nlohmann::json m1 = r.metrics.contains("mean") ? r.metrics["mean"]["M1"] : nullptr;
    gp << "set title '"
       << gnuplot_text(r.name + ": " + r.encoder + " + " + r.controller + ", M1 = " + shown(m1))
       << "'\nplot 'comparison.dat' index " << 2 * i << " using " << u
       << " with lines lc rgb '#aaaaaa' lw 2 title 'demonstrations', \\\n     '' index "
       << 2 * i + 1 << " using " << u << " with lines lc rgb '" << colours[i % 6]
       << "' lw 2 title 'reproductions'\n";
  }
  gp << "unset multiplot\n";
  write_file_atomically(out / "comparison.gp", gp.str());
  if (gnuplot_available() && render_gnuplot(out, "comparison"))
    files.figure = out / "comparison.png";
  return files;
}

}  // namespace mimic
