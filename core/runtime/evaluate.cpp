#include "core/runtime/evaluate.hpp"

#include <spdlog/spdlog.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/runtime/pipeline.hpp"
#include "core/runtime/ranking.hpp"
#include "core/runtime/run.hpp"
#include "core/runtime/sweep_figures.hpp"
#include "core/runtime/table_text.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

std::string cell_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d", index);
  return name;
}

std::string number(double v) { return std::isfinite(v) ? exact_number(v) : ""; }

std::string number_of(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? number(j[key].get<double>()) : "";
}

/// The fields every row of a cell starts with: cell, method, dataset, the swept values.
std::vector<std::string> cell_fields(const Cell& cell) {
  std::vector<std::string> f = {std::to_string(cell.index), cell.method, cell.dataset};
  f.insert(f.end(), cell.values.begin(), cell.values.end());
  return f;
}

/// rows (with the header `columns`) as CSV, one line each.
void write_csv(std::ostream& os, const std::vector<std::string>& columns,
               const std::vector<std::vector<std::string>>& rows) {
  for (std::size_t c = 0; c < columns.size(); ++c) os << (c ? "," : "") << csv_field(columns[c]);
  os << "\n";
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c) os << (c ? "," : "") << csv_field(r[c]);
    os << "\n";
  }
}

void write_rows(const Experiment& e, const fs::path& out, int index,
                const std::vector<std::vector<std::string>>& rows) {
  make_folder(out / "rows");
  write_file_atomically(cell_rows_file(out, index),
                        [&](std::ostream& os) { write_csv(os, row_columns(e), rows); });
}

/// The rows of a row file, checked against the experiment's columns. Throws mimic::Error (io).
std::vector<std::vector<std::string>> read_rows(const Experiment& e, const fs::path& file) {
  const auto columns = row_columns(e);
  std::ifstream in(file);
  std::string line;
  if (!in || !std::getline(in, line))
    throw Error(file.string() + ": cannot be read (a row file of this experiment)", ErrorKind::io);
  if (csv_split(line, file.string()) != columns) {
    std::string expected;
    for (const auto& c : columns) {
      if (!expected.empty()) expected += ',';
      expected += c;
    }
    throw Error(file.string() + ": its header is not this experiment's columns (expected '" +
                    expected +
                    "'; a damaged file, or another experiment's rows in the same "
                    "folder?)",
                ErrorKind::io);
  }
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto r = csv_split(line, file.string());
    if (r.size() != columns.size())
      throw Error(file.string() + ": a row of " + std::to_string(r.size()) + " fields (expected " +
                      std::to_string(columns.size()) + ")",
                  ErrorKind::io);
    rows.push_back(std::move(r));
  }
  if (rows.empty()) throw Error(file.string() + ": no rows", ErrorKind::io);
  return rows;
}

/// Whether every row is this cell's: its index, method, dataset and swept values.
bool rows_are_cells(const std::vector<std::vector<std::string>>& rows, const Cell& cell) {
  const auto fields = cell_fields(cell);
  for (const auto& r : rows)
    if (!std::equal(fields.begin(), fields.end(), r.begin())) return false;
  return true;
}

/// A metric of an attempt of metrics.json as a row field (kAttemptMetrics): "" where it has none.
std::string attempt_metric(const nlohmann::json& a, const std::string& name) {
  if (name == "reached")
    return a.contains("reached") && a["reached"].is_boolean()
               ? (a["reached"].get<bool>() ? "1" : "0")
               : "";
  const bool own = name.rfind("demo_", 0) == 0 || name == "velocity_rmse" ||
                   name == "direction_error" || name == "DTWD" || name == "SEA";
  if (!own) return number_of(a, name.c_str());
  if (!a.contains("own") || !a["own"].is_object()) return "";
  return number_of(a["own"], (name.rfind("demo_", 0) == 0 ? name.substr(5) : name).c_str());
}

std::vector<std::string> failed_row(const Cell& cell, const std::string& error, double seconds) {
  auto r = cell_fields(cell);
  r.insert(r.end(), {"", "", "", "failed"});
  for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m) r.emplace_back();
  r.insert(r.end(), {number(seconds), error});
  return r;
}

/// A metric field of a row file: a number, or mimic::Error (io) naming it by `where`.
double metric_value(const std::string& field, const std::string& where) {
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size() || !std::isfinite(v))
    throw Error(where + ": '" + field + "' is not a metric value", ErrorKind::io);
  return v;
}

}  // namespace

double median_of(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double quantile_of(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (at - static_cast<double>(below)) * (v[above] - v[below]);
}

double mean_of(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

double spread_of(const std::vector<double>& v) {
  if (v.size() < 2) return NAN;
  const double m = mean_of(v);
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

void make_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string() + ": cannot create the folder: " + ec.message(), ErrorKind::io);
}

fs::path cell_folder(const fs::path& out, int index) { return out / "cells" / cell_name(index); }

fs::path cell_rows_file(const fs::path& out, int index) {
  return out / "rows" / (cell_name(index) + ".csv");
}

CellState cell_state(const Experiment& e, const Cell& cell, const fs::path& out) {
  const fs::path file = cell_rows_file(out, cell.index);
  std::error_code ec;
  if (!fs::exists(file, ec)) return CellState::to_run;
  try {
    return rows_are_cells(read_rows(e, file), cell) ? CellState::done : CellState::stale;
  } catch (const Error&) {
    return CellState::stale;
  }
}

std::vector<std::string> row_columns(const Experiment& e) {
  std::vector<std::string> c = {"cell", "method", "dataset"};
  for (const auto& s : e.sweeps) c.push_back(s.key);
  c.insert(c.end(), {"attempt", "split", "demo", "status"});
  for (const char* m : kAttemptMetrics) c.emplace_back(m);
  c.insert(c.end(), {"seconds", "error"});
  return c;
}

void write_failed_cell(const Experiment& e, const Cell& cell, const fs::path& out,
                       const std::string& error, double seconds) {
  write_rows(e, out, cell.index, {failed_row(cell, error, seconds)});
}

bool run_cell(const Experiment& e, const Cell& cell, const BasePipeline& base, const fs::path& out,
              const PluginRegistry& registry) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::vector<std::vector<std::string>> rows;
  try {
    toml::table doc = base.doc;
    // What mimic run would say of the same overrides and pipeline, in the cell's log.
    for (const auto& notice : apply_overrides(doc, cell.overrides)) spdlog::info("{}", notice);
    const Pipeline pipeline =
        resolve_pipeline(doc, base.origin, base.base_dir, base.default_name, registry);
    for (const auto& w : pipeline.warnings) spdlog::warn("{}", w);
    // A killed earlier run of this cell left its half-written folder: nothing will finish it.
    std::string killed(".");  // appended (GCC 12 warns, wrongly, on "." + string)
    killed.append(cell_name(cell.index)).append(".incomplete-");
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(out / "cells", ec))
      if (e.path().filename().string().rfind(killed, 0) == 0) fs::remove_all(e.path(), ec);
    const RunResult result = run_pipeline(pipeline, cell_folder(out, cell.index));
    const auto m = nlohmann::json::parse(result.metrics_json);
    const std::string wall = number(seconds());
    int attempt = 0;
    for (const auto& a : m.at("attempts")) {
      auto r = cell_fields(cell);
      r.push_back(std::to_string(++attempt));
      r.push_back(a.contains("split") && a["split"].is_string() ? a["split"].get<std::string>()
                                                                : "");
      r.push_back(a.contains("demo") && a["demo"].is_number_integer()
                      ? std::to_string(a["demo"].get<int>())
                      : "");
      r.push_back(a.value("status", ""));
      for (const char* metric : kAttemptMetrics)  // M4 is the cell's learning time
        r.push_back(std::string(metric) == "M4" ? number_of(m, "M4") : attempt_metric(a, metric));
      r.insert(r.end(), {wall, a.value("error", "")});
      rows.push_back(std::move(r));
    }
  } catch (const Error& ex) {
    if (ex.kind() == ErrorKind::cancelled) throw;  // not a result: the cell runs again on resume
    rows = {failed_row(cell, ex.what(), seconds())};
  } catch (const std::exception& ex) {
    rows = {failed_row(cell, ex.what(), seconds())};
  }
  write_rows(e, out, cell.index, rows);
  return rows.empty() || rows.front()[cell_fields(cell).size() + 3] != "failed";
}

MergeReport merge_rows(const Experiment& e, const fs::path& out) {
  const std::vector<Cell> cells = experiment_cells(e);
  const auto columns = row_columns(e);
  const std::size_t split_at = 3 + e.sweeps.size() + 1, status_at = split_at + 2,
                    metrics_at = status_at + 1;
  MergeReport report;
  report.cells = static_cast<int>(cells.size());
  std::vector<std::vector<std::string>> rows;
  for (const Cell& cell : cells) {
    const fs::path file = cell_rows_file(out, cell.index);
    std::error_code ec;
    if (!fs::exists(file, ec)) {
      ++report.missing;
      continue;
    }
    auto cell_rows = read_rows(e, file);
    if (!rows_are_cells(cell_rows, cell))
      throw Error(file.string() + ": rows of another cell than " + std::to_string(cell.index) +
                      " (" + cell.label(e) +
                      "): the experiment changed since they were written; run it again "
                      "(without --merge) to redo such cells",
                  ErrorKind::io);
    bool failed = false;
    for (auto& r : cell_rows) {
      for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m)  // named with their file
        if (!r[metrics_at + m].empty())
          metric_value(r[metrics_at + m], file.string() + ": " + kAttemptMetrics[m]);
      failed = failed || r[status_at] == "failed";
      rows.push_back(std::move(r));
    }
    report.failed += failed ? 1 : 0;
  }
  report.rows = static_cast<int>(rows.size());

  report.results = out / "results.csv";
  write_file_atomically(report.results, [&](std::ostream& os) { write_csv(os, columns, rows); });

  // Per method and swept values (over datasets and attempts): the attempts that completed.
  std::vector<SummaryGroup> groups;
  std::vector<AttemptScores> completed;  // for the ranking
  for (const auto& r : rows) {
    const std::vector<std::string> values(
        r.begin() + 3, r.begin() + 3 + static_cast<std::ptrdiff_t>(e.sweeps.size()));
    auto g = std::find_if(groups.begin(), groups.end(), [&](const SummaryGroup& x) {
      return x.method == r[1] && x.split == r[split_at] && x.values == values;
    });
    if (g == groups.end())
      g = groups.insert(groups.end(), SummaryGroup{r[1], r[split_at], values, 0, 0, {}});
    if (r[status_at] == "failed") {
      ++g->failed_cells;
      continue;
    }
    if (r[status_at] != "completed") continue;
    ++g->attempts;
    AttemptScores scores{r[1], r[split_at], r[2], values, {}};
    for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m)
      if (!r[metrics_at + m].empty()) {
        const double v = metric_value(r[metrics_at + m], std::string("rows of cell ") + r[0]);
        g->metrics[kAttemptMetrics[m]].push_back(v);
        scores.metrics[kAttemptMetrics[m]] = v;
      }
    completed.push_back(std::move(scores));
  }
  const RankingFiles ranking = write_ranking(e, completed, out);
  report.ranking = ranking.markdown;
  report.summary = out / "summary.csv";
  write_file_atomically(report.summary, [&](std::ostream& os) {
    os << "method,split";
    for (const auto& sweep : e.sweeps) os << "," << csv_field(sweep.key);
    os << ",attempts,failed_cells";
    for (const char* m : kAttemptMetrics)
      os << "," << m << "_median," << m << "_mean," << m << "_spread";
    os << "\n";
    for (const auto& g : groups) {
      os << csv_field(g.method) << "," << csv_field(g.split);
      for (const auto& v : g.values) os << "," << csv_field(v);
      os << "," << g.attempts << "," << g.failed_cells;
      for (const char* m : kAttemptMetrics) {
        const auto it = g.metrics.find(m);
        const std::vector<double> v = it == g.metrics.end() ? std::vector<double>{} : it->second;
        os << "," << number(median_of(v)) << "," << number(mean_of(v)) << ","
           << number(spread_of(v));
      }
      os << "\n";
    }
  });
  report.table = out / "results.md";
  write_file_atomically(report.table, [&](std::ostream& os) {
    os << "| method | split |";
    for (const auto& sweep : e.sweeps) os << " " << markdown_cell(sweep.key) << " |";
    os << " attempts | failed cells |";
    for (const char* m : kAttemptMetrics) os << " " << m << " (median ± spread) |";
    os << "\n|---|---|";
    for (std::size_t s = 0; s < e.sweeps.size(); ++s) os << "---|";
    os << "---|---|";
    for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m) os << "---|";
    os << "\n";
    for (const auto& g : groups) {
      os << "| " << markdown_cell(g.method) << " | " << (g.split.empty() ? "-" : g.split) << " |";
      for (const auto& v : g.values) os << " " << markdown_cell(v) << " |";
      os << " " << g.attempts << " | " << g.failed_cells << " |";
      for (const char* m : kAttemptMetrics) {
        const auto it = g.metrics.find(m);
        if (it == g.metrics.end()) {
          os << " - |";
          continue;
        }
        char cell[64];
        const double sd = spread_of(it->second);
        if (std::isfinite(sd))
          std::snprintf(cell, sizeof cell, " %.4g ± %.2g |", median_of(it->second), sd);
        else
          std::snprintf(cell, sizeof cell, " %.4g |", median_of(it->second));
        os << cell;
      }
      os << "\n";
    }
  });
  report.figures =
      write_sweep_figures(e, groups, out / "figures", demonstrations_references(e, out));
  return report;
}

}  // namespace mimic
