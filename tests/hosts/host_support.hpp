// Helpers of the end-to-end tests: run the host binary as a user does, read what it wrote.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include "core/data/csv_loader.hpp"
#include "demo_path.hpp"

namespace fs = std::filesystem;

namespace mimic::test {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

/// Runs the host binary `mimic` with args.
inline Result host(const std::string& args) {
  const std::string cmd = std::string(MIMIC_HOST_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) r.output += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("mimic_e2e_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

/// The last position of every attempt in a run's reproductions.csv (attempts numbered from 1).
inline std::vector<Eigen::VectorXd> last_positions(const fs::path& csv_path) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  std::vector<int> columns;  // the indices of x1, x2, ...
  {
    std::stringstream header(line);
    int index = 0;
    for (std::string name; std::getline(header, name, ','); ++index)
      if (name.size() > 1 && name[0] == 'x' && std::isdigit(static_cast<unsigned char>(name[1])))
        columns.push_back(index);
  }
  std::vector<Eigen::VectorXd> last;
  while (std::getline(in, line)) {
    std::vector<double> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');) fields.push_back(std::stod(f));
    const auto attempt = static_cast<std::size_t>(fields.at(0));
    if (last.size() < attempt) last.resize(attempt);
    last[attempt - 1].resize(static_cast<Eigen::Index>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      last[attempt - 1](static_cast<Eigen::Index>(c)) =
          fields.at(static_cast<std::size_t>(columns[c]));
  }
  return last;
}

/// The rows of a CSV file after its header, each as numbers (an empty field: NaN).
inline std::vector<std::vector<double>> csv_rows(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> fields;
    std::stringstream row(line);
    for (std::string f; std::getline(row, f, ',');)
      fields.push_back(f.empty() ? std::nan("") : std::stod(f));
    rows.push_back(std::move(fields));
  }
  return rows;
}

/// Runs a shipped pipeline and returns how far each attempt ends from the demonstrated path,
/// and the path's width.
struct EndsOfAttempts {
  std::vector<double> end;
  double width = 0;
};

inline EndsOfAttempts run_and_measure_ends(const std::string& pipeline, const fs::path& out,
                                           const std::string& extra = "") {
  const Result r =
      host("run -q " +
           (fs::path(MIMIC_SOURCE_DIR) / "configs/pipelines" / (pipeline + ".toml")).string() +
           " --out " + out.string() + extra);
  EXPECT_EQ(r.code, 0) << r.output;
  EndsOfAttempts e;
  if (r.code != 0) return e;
  const mimic::DemoSet demos = mimic::load_csv(out / "demos.csv");
  e.width = mimic::test::path_width(demos);
  for (const Eigen::VectorXd& x : last_positions(out / "reproductions.csv"))
    e.end.push_back(mimic::test::distance_to_demonstrations(demos, x));
  return e;
}

}  // namespace mimic::test
