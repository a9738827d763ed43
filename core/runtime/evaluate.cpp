#include "core/runtime/evaluate.hpp"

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
#include "core/runtime/run.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

/// The per-attempt metrics of a row, in column order.
const char* const kAttemptMetrics[] = {"M1", "M2", "M3", "M5"};

std::string cell_name(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d", index);
  return name;
}

/// A CSV field: quoted (quotes doubled) where it holds a comma, a quote or a line end; line ends
/// become spaces, so a row is one line.
std::string csv_field(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// One line of CSV as written by csv_field. Throws on an unterminated quote.
std::vector<std::string> csv_split(const std::string& line, const std::string& where) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  if (quoted) throw Error(where + ": a quoted field does not end", ErrorKind::io);
  return out;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

std::string number_of(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? number(j[key].get<double>()) : "";
}

/// The fields every row of a cell starts with: cell, method, dataset, the swept values.
std::vector<std::string> cell_fields(const Cell& cell) {
  std::vector<std::string> f = {std::to_string(cell.index), cell.method, cell.dataset};
  f.insert(f.end(), cell.values.begin(), cell.values.end());
  return f;
}

void write_rows(const Experiment& e, const fs::path& out, int index,
                const std::vector<std::vector<std::string>>& rows) {
  fs::create_directories(out / "rows");
  write_file_atomically(cell_rows_file(out, index), [&](std::ostream& os) {
    const auto columns = row_columns(e);
    for (std::size_t c = 0; c < columns.size(); ++c) os << (c ? "," : "") << columns[c];
    os << "\n";
    for (const auto& r : rows) {
      for (std::size_t c = 0; c < r.size(); ++c) os << (c ? "," : "") << csv_field(r[c]);
      os << "\n";
    }
  });
}

std::vector<std::string> failed_row(const Cell& cell, const std::string& error, double seconds) {
  auto r = cell_fields(cell);
  r.insert(r.end(), {"", "", "failed"});
  for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m) r.emplace_back();
  r.insert(r.end(), {"", number(seconds), error});
  return r;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0.0;
  for (const double x : v) s += x;
  return s / static_cast<double>(v.size());
}

/// The sample standard deviation (n - 1), NaN below two values.
double spread(const std::vector<double>& v) {
  if (v.size() < 2) return NAN;
  const double m = mean(v);
  double s = 0.0;
  for (const double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

/// A metric field of a row file (cell `cell`): a number, or mimic::Error (io).
double metric_value(const std::string& field, const std::string& cell) {
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != field.size() || !std::isfinite(v))
    throw Error("rows of cell " + cell + ": '" + field + "' is not a metric value", ErrorKind::io);
  return v;
}

}  // namespace

fs::path cell_folder(const fs::path& out, int index) { return out / "cells" / cell_name(index); }

fs::path cell_rows_file(const fs::path& out, int index) {
  return out / "rows" / (cell_name(index) + ".csv");
}

bool cell_done(const fs::path& out, int index) {
  std::error_code ec;
  return fs::is_regular_file(cell_rows_file(out, index), ec);
}

std::vector<std::string> row_columns(const Experiment& e) {
  std::vector<std::string> c = {"cell", "method", "dataset"};
  for (const auto& s : e.sweeps) c.push_back(s.key);
  c.insert(c.end(), {"attempt", "demo", "status"});
  for (const char* m : kAttemptMetrics) c.emplace_back(m);
  c.insert(c.end(), {"M4", "seconds", "error"});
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
    apply_overrides(doc, cell.overrides);
    const Pipeline pipeline =
        resolve_pipeline(doc, base.origin, base.base_dir, base.default_name, registry);
    const RunResult result = run_pipeline(pipeline, cell_folder(out, cell.index));
    const auto m = nlohmann::json::parse(result.metrics_json);
    const std::string M4 = number_of(m, "M4"), wall = number(seconds());
    int attempt = 0;
    for (const auto& a : m.at("attempts")) {
      auto r = cell_fields(cell);
      r.push_back(std::to_string(++attempt));
      r.push_back(a.contains("demo") && a["demo"].is_number_integer()
                      ? std::to_string(a["demo"].get<int>())
                      : "");
      r.push_back(a.value("status", ""));
      for (const char* metric : kAttemptMetrics) r.push_back(number_of(a, metric));
      r.insert(r.end(), {M4, wall, a.value("error", "")});
      rows.push_back(std::move(r));
    }
  } catch (const Error& ex) {
    if (ex.kind() == ErrorKind::cancelled) throw;  // not a result: the cell runs again on resume
    rows = {failed_row(cell, ex.what(), seconds())};
  } catch (const std::exception& ex) {
    rows = {failed_row(cell, ex.what(), seconds())};
  }
  write_rows(e, out, cell.index, rows);
  return rows.empty() || rows.front()[cell_fields(cell).size() + 2] != "failed";
}

MergeReport merge_rows(const Experiment& e, const fs::path& out) {
  const std::vector<Cell> cells = experiment_cells(e);
  const auto columns = row_columns(e);
  const std::size_t status_at = 3 + e.sweeps.size() + 2, metrics_at = status_at + 1;
  MergeReport report;
  report.cells = static_cast<int>(cells.size());
  std::vector<std::vector<std::string>> rows;
  for (const Cell& cell : cells) {
    const fs::path file = cell_rows_file(out, cell.index);
    if (!cell_done(out, cell.index)) {
      ++report.missing;
      continue;
    }
    std::ifstream in(file);
    std::string line;
    if (!in || !std::getline(in, line))
      throw Error(file.string() + ": cannot be read (a row file of this experiment)",
                  ErrorKind::io);
    if (csv_split(line, file.string()) != columns)
      throw Error(file.string() +
                      ": its columns are not this experiment's (another experiment's "
                      "rows in the same folder?)",
                  ErrorKind::io);
    bool failed = false;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      auto r = csv_split(line, file.string());
      if (r.size() != columns.size())
        throw Error(file.string() + ": a row of " + std::to_string(r.size()) +
                        " fields (expected " + std::to_string(columns.size()) + ")",
                    ErrorKind::io);
      failed = failed || r[status_at] == "failed";
      rows.push_back(std::move(r));
    }
    report.failed += failed ? 1 : 0;
  }
  report.rows = static_cast<int>(rows.size());

  report.results = out / "results.csv";
  write_file_atomically(report.results, [&](std::ostream& os) {
    for (std::size_t c = 0; c < columns.size(); ++c) os << (c ? "," : "") << columns[c];
    os << "\n";
    for (const auto& r : rows) {
      for (std::size_t c = 0; c < r.size(); ++c) os << (c ? "," : "") << csv_field(r[c]);
      os << "\n";
    }
  });

  // Per method and swept values (over datasets and attempts): the attempts that completed.
  struct Group {
    std::vector<std::string> key;  // method, then the swept values
    std::map<std::string, std::vector<double>> values;
    int attempts = 0, failed_cells = 0;
  };
  std::vector<Group> groups;
  for (const auto& r : rows) {
    std::vector<std::string> key = {r[1]};
    for (std::size_t s = 0; s < e.sweeps.size(); ++s) key.push_back(r[3 + s]);
    auto g =
        std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.key == key; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{key, {}, 0, 0});
    if (r[status_at] == "failed") {
      ++g->failed_cells;
      continue;
    }
    if (r[status_at] != "completed") continue;
    ++g->attempts;
    for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m)
      if (!r[metrics_at + m].empty())
        g->values[kAttemptMetrics[m]].push_back(metric_value(r[metrics_at + m], r[0]));
  }
  report.summary = out / "summary.csv";
  write_file_atomically(report.summary, [&](std::ostream& os) {
    os << "method";
    for (const auto& s : e.sweeps) os << "," << csv_field(s.key);
    os << ",attempts,failed_cells";
    for (const char* m : kAttemptMetrics)
      os << "," << m << "_median," << m << "_mean," << m << "_spread";
    os << "\n";
    for (const auto& g : groups) {
      for (std::size_t k = 0; k < g.key.size(); ++k) os << (k ? "," : "") << csv_field(g.key[k]);
      os << "," << g.attempts << "," << g.failed_cells;
      for (const char* m : kAttemptMetrics) {
        const auto it = g.values.find(m);
        const std::vector<double> v = it == g.values.end() ? std::vector<double>{} : it->second;
        os << "," << number(median(v)) << "," << number(mean(v)) << "," << number(spread(v));
      }
      os << "\n";
    }
  });
  report.table = out / "results.md";
  write_file_atomically(report.table, [&](std::ostream& os) {
    os << "| method |";
    for (const auto& s : e.sweeps) os << " " << s.key << " |";
    os << " attempts | failed cells |";
    for (const char* m : kAttemptMetrics) os << " " << m << " (median ± spread) |";
    os << "\n|---|";
    for (std::size_t s = 0; s < e.sweeps.size(); ++s) os << "---|";
    os << "---|---|";
    for (std::size_t m = 0; m < std::size(kAttemptMetrics); ++m) os << "---|";
    os << "\n";
    for (const auto& g : groups) {
      os << "|";
      for (const auto& k : g.key) os << " " << k << " |";
      os << " " << g.attempts << " | " << g.failed_cells << " |";
      for (const char* m : kAttemptMetrics) {
        const auto it = g.values.find(m);
        if (it == g.values.end()) {
          os << " - |";
          continue;
        }
        char cell[64];
        const double sd = spread(it->second);
        if (std::isfinite(sd))
          std::snprintf(cell, sizeof cell, " %.4g ± %.2g |", median(it->second), sd);
        else
          std::snprintf(cell, sizeof cell, " %.4g |", median(it->second));
        os << cell;
      }
      os << "\n";
    }
  });
  return report;
}

}  // namespace mimic
