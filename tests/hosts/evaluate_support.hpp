// What the end-to-end tests of `mimic evaluate` share: a tiny experiment, and its results read
// back as rows.
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "host_support.hpp"

namespace mimic::test {

/// Two methods x two seeds on the default pipeline (2-D VITE data, 4 attempts a cell), no plots.
inline const char* const kTiny = R"(
[experiment]
name = "tiny"
set = ["output.plots = false", "output.save_model = false"]

[[method]]
name = "hmm"
set = ["encoder.plugin = \"hmm\"", "encoder.num_states = 3"]

[[method]]
name = "dmp"
set = ["encoder.plugin = \"dmp\"", "controller.gain = \"fixed\"", "controller.kp = 156.25",
       "controller.kv = 25.0"]

[[sweep]]
key = "data.seed"
values = [3, 5]
)";

inline fs::path write_experiment(const fs::path& dir, const std::string& text) {
  fs::create_directories(dir);
  const fs::path file = dir / "experiment.toml";
  std::ofstream(file) << text;
  return file;
}

/// results.csv as rows of named fields (the writer quotes only the error column's text, which
/// these experiments leave empty or free of commas where compared).
inline std::vector<std::map<std::string, std::string>> read_results(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  const auto split = [](const std::string& l) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (const char c : l) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        f.emplace_back();
      else
        f.back() += c;
    }
    return f;
  };
  if (!std::getline(in, line)) return rows;
  header = split(line);
  while (std::getline(in, line)) {
    const auto f = split(line);
    std::map<std::string, std::string> r;
    for (std::size_t i = 0; i < header.size() && i < f.size(); ++i) r[header[i]] = f[i];
    rows.push_back(r);
  }
  return rows;
}

/// A row without the columns that are times (M4, M5, seconds).
inline std::map<std::string, std::string> without_times(std::map<std::string, std::string> r) {
  for (const char* k : {"M4", "M5", "seconds"}) r.erase(k);
  return r;
}

}  // namespace mimic::test
