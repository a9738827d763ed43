// The methods ranked per dataset and overall (ranking.hpp).
#include "core/runtime/ranking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <tuple>

#include "core/common/atomic_file.hpp"
#include "core/runtime/evaluate.hpp"
#include "core/runtime/table_text.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

/// A case: one split of one dataset at one value of each swept key.
using CaseKey = std::tuple<std::string, std::vector<std::string>, std::string>;  // split, values,
                                                                                 // dataset
struct Case {
  CaseKey key;
  /// metric -> method -> the attempts' values
  std::map<std::string, std::map<std::string, std::vector<double>>> values;
};

bool higher_is_better(const std::string& metric) { return metric == "reached"; }

/// Ranks 1..n of `medians` (method -> median), ties sharing their mean rank.
std::map<std::string, double> ranks_of(const std::map<std::string, double>& medians,
                                       bool higher_better) {
  std::vector<std::pair<double, std::string>> order;
  for (const auto& [method, m] : medians) order.emplace_back(higher_better ? -m : m, method);
  std::sort(order.begin(), order.end());
  std::map<std::string, double> ranks;
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && order[j].first == order[i].first) ++j;
    const double shared = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) ranks[order[k].second] = shared;
    i = j;
  }
  return ranks;
}

std::string shown(double v) { return short_number(v); }

}  // namespace

RankingFiles write_ranking(const Experiment& e, const std::vector<AttemptScores>& attempts,
                           const fs::path& out) {
  RankingFiles files;
  if (e.methods.size() < 2) return files;
  std::vector<Case> cases;  // in the order they first appear (cell order)
  for (const AttemptScores& a : attempts) {
    const CaseKey key{a.split, a.values, a.dataset};
    auto c = std::find_if(cases.begin(), cases.end(), [&](const Case& x) { return x.key == key; });
    if (c == cases.end()) c = cases.insert(cases.end(), Case{key, {}});
    for (const auto& [metric, v] : a.metrics) c->values[metric][a.method].push_back(v);
  }

  // Per case and metric: medians and ranks.
  struct Ranked {
    std::map<std::string, double> median, rank;
  };
  std::vector<std::map<std::string, Ranked>> ranked(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (const char* metric : kRankedMetrics) {
      const auto it = cases[i].values.find(metric);
      if (it == cases[i].values.end()) continue;
      Ranked r;
      for (const auto& [method, v] : it->second) r.median[method] = median_of(v);
      r.rank = ranks_of(r.median, higher_is_better(metric));
      ranked[i][metric] = std::move(r);
    }

  files.csv = out / "ranking.csv";
  write_file_atomically(files.csv, [&](std::ostream& os) {
    os << "split,dataset";
    for (const auto& s : e.sweeps) os << "," << csv_field(s.key);
    os << ",metric,method,median,rank\n";
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const auto& [split, values, dataset] = cases[i].key;
      for (const char* metric : kRankedMetrics) {
        const auto r = ranked[i].find(metric);
        if (r == ranked[i].end()) continue;
        for (const auto& m : e.methods) {
          const auto med = r->second.median.find(m.name);
          if (med == r->second.median.end()) continue;
          os << csv_field(split) << "," << csv_field(dataset);
          for (const auto& v : values) os << "," << csv_field(v);
          os << "," << metric << "," << csv_field(m.name) << "," << shown(med->second) << ","
             << r->second.rank.at(m.name) << "\n";
        }
      }
    }
  });

  // The splits, in the order they appear, and the values of the swept keys.
  std::vector<std::string> splits;
  for (const auto& c : cases)
    if (std::find(splits.begin(), splits.end(), std::get<0>(c.key)) == splits.end())
      splits.push_back(std::get<0>(c.key));
  files.markdown = out / "ranking.md";
  write_file_atomically(files.markdown, [&](std::ostream& os) {
    os << "# " << markdown_cell(e.name) << ": the methods ranked\n\n"
       << "Each method's rank on each case (a dataset at each value of the swept keys) by the "
          "median over its completed attempts (1 = best; lower is better but for `reached`; tied "
          "medians share their mean rank), then the mean over the cases it has, with its first "
          "places, shared ones included, in brackets.\n";
    for (const auto& split : splits) {
      int n = 0;
      for (const auto& c : cases) n += std::get<0>(c.key) == split ? 1 : 0;
      os << "\n## " << (split.empty() ? "attempts from other starts" : split + " split") << ": "
         << n << " case" << (n == 1 ? "" : "s") << "\n\n| method |";
      std::vector<std::string> shown_metrics;
      for (const char* metric : kRankedMetrics) {
        bool any = false;
        for (std::size_t i = 0; i < cases.size(); ++i)
          any = any || (std::get<0>(cases[i].key) == split && ranked[i].count(metric));
        if (any) shown_metrics.push_back(metric);
      }
      for (const auto& m : shown_metrics) os << " " << m << " |";
      os << "\n|---|";
      for (std::size_t k = 0; k < shown_metrics.size(); ++k) os << "---|";
      os << "\n";
      for (const auto& method : e.methods) {
        os << "| " << markdown_cell(method.name) << " |";
        for (const auto& metric : shown_metrics) {
          double sum = 0.0;
          int count = 0, first = 0;
          for (std::size_t i = 0; i < cases.size(); ++i) {
            if (std::get<0>(cases[i].key) != split) continue;
            const auto r = ranked[i].find(metric);
            if (r == ranked[i].end()) continue;
            const auto it = r->second.rank.find(method.name);
            if (it == r->second.rank.end()) continue;
            sum += it->second;
            ++count;
            // First, alone or tied (a shared first place counts for each who shares it).
            double best = it->second;
            for (const auto& other : r->second.rank) best = std::min(best, other.second);
            first += it->second == best ? 1 : 0;
          }
          if (count == 0)
            os << " - |";
          else
            os << " " << shown(sum / count) << " (" << first << ") |";
        }
        os << "\n";
      }
      // One metric's medians per case, the best in bold.
      os << "\n" << kPerDatasetMetric << " (median) per case:\n\n| dataset |";
      for (const auto& s : e.sweeps) os << " " << markdown_cell(s.key) << " |";
      for (const auto& m : e.methods) os << " " << markdown_cell(m.name) << " |";
      os << "\n|---|";
      for (std::size_t k = 0; k < e.sweeps.size() + e.methods.size(); ++k) os << "---|";
      os << "\n";
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& [case_split, values, dataset] = cases[i].key;
        if (case_split != split) continue;
        os << "| " << markdown_cell(dataset) << " |";
        for (const auto& v : values) os << " " << markdown_cell(v) << " |";
        const auto r = ranked[i].find(kPerDatasetMetric);
        for (const auto& m : e.methods) {
          if (r == ranked[i].end() || !r->second.median.count(m.name)) {
            os << " - |";
            continue;
          }
          const bool best = r->second.rank.at(m.name) == 1.0;
          os << " " << (best ? "**" : "") << shown(r->second.median.at(m.name))
             << (best ? "**" : "") << " |";
        }
        os << "\n";
      }
    }
  });
  return files;
}

}  // namespace mimic
