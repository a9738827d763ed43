// The reproduction loop's records (issue 13, item 4): every whole step goes to the stream as it
// runs, each attempt keeps evenly spaced samples up to kept_samples, and memory does not grow
// with the steps.
#include "core/runtime/reproduction.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "build_registry.hpp"
#include "core/common/error.hpp"
#include "core/data/vite.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/step_files.hpp"
#include "loader_support.hpp"

namespace {

namespace fs = std::filesystem;
using mimic::test::build_registry;

/// dmp + velocity + point_mass, fitted on VITE data: the cheapest whole loop.
struct Loop {
  mimic::EncoderHandle encoder{build_registry().find(MIMIC_KIND_ENCODER, "dmp"), ""};
  mimic::ControllerHandle controller{build_registry().find(MIMIC_KIND_CONTROLLER, "velocity"), ""};
  mimic::RobotHandle robot{build_registry().find(MIMIC_KIND_ROBOT, "point_mass"), ""};
  mimic::DemoSet demos = mimic::generate_vite(mimic::ViteOptions{});
  Loop() { encoder.fit(demos); }
  mimic::ReproductionOptions options(int64_t steps, int64_t kept) const {
    mimic::ReproductionOptions o;
    o.dt = 0.003;
    o.steps = steps;
    o.kept_samples = kept;
    for (std::size_t m = 0; m < 2; ++m)
      o.starts.push_back({demos.demos[m].position.col(0), Eigen::VectorXd(), static_cast<int>(m)});
    return o;
  }
};

/// Keeps what the loop streams.
struct Collect : mimic::StepStream {
  std::vector<std::size_t> attempt;
  std::vector<int64_t> step;
  std::vector<double> t;
  std::vector<Eigen::VectorXd> position;
  void record(const mimic::StepRecord& s) override {
    attempt.push_back(s.attempt);
    step.push_back(s.step);
    t.push_back(s.t);
    position.push_back(Eigen::Map<const Eigen::VectorXd>(s.position, s.dim));
  }
};

/// Counts what the loop streams, keeping nothing.
struct Count : mimic::StepStream {
  int64_t rows = 0;
  void record(const mimic::StepRecord&) override { ++rows; }
};

TEST(Reproduction, EveryStepIsStreamedAndTheRecordsKeepEvenlySpacedSamples) {
  Loop loop;
  Collect all;
  // 1000 steps, 64 kept: stride ⌈1000 / 64⌉ = 16, samples at steps 0, 16, ..., 992 (63 of them).
  const auto o = loop.options(1000, 64);
  const auto attempts = mimic::reproduce(loop.encoder, loop.controller, loop.robot, o, &all);
  ASSERT_EQ(attempts.size(), 2u);
  ASSERT_EQ(all.step.size(), 2000u);
  for (std::size_t a = 0; a < 2; ++a) {
    const mimic::Attempt& at = attempts[a];
    EXPECT_TRUE(at.failure.empty()) << at.failure;
    EXPECT_EQ(at.steps, 1000);
    EXPECT_EQ(at.stride, 16);
    ASSERT_EQ(at.position.cols(), 63);
    ASSERT_EQ(at.t.size(), 63);
    for (Eigen::Index j = 0; j < 63; ++j) {
      const std::size_t row = a * 1000 + static_cast<std::size_t>(j) * 16;
      ASSERT_EQ(all.attempt[row], a);
      ASSERT_EQ(all.step[row], j * 16);
      EXPECT_EQ(at.t(j), all.t[row]);
      EXPECT_EQ(at.position.col(j), all.position[row]) << "attempt " << a << ", sample " << j;
    }
  }
  // Fewer steps than kept_samples: every step is kept, as the stream has it.
  Collect few;
  const auto whole =
      mimic::reproduce(loop.encoder, loop.controller, loop.robot, loop.options(300, 65536), &few);
  ASSERT_EQ(whole[0].position.cols(), 300);
  EXPECT_EQ(whole[0].stride, 1);
  for (Eigen::Index k = 0; k < 300; ++k)
    EXPECT_EQ(whole[0].position.col(k), few.position[static_cast<std::size_t>(k)]);
}

TEST(Reproduction, KeptStrideIsTheCeilingOfStepsOverKeptSamples) {
  EXPECT_EQ(mimic::kept_stride(10, 65536), 1);
  EXPECT_EQ(mimic::kept_stride(65536, 65536), 1);
  EXPECT_EQ(mimic::kept_stride(65537, 65536), 2);
  EXPECT_EQ(mimic::kept_stride(10000000, 65536), 153);
  // The samples kept never exceed kept_samples.
  for (const int64_t steps : {2, 7, 100, 65537, 1000003, 9999999})
    for (const int64_t kept : {2, 3, 64, 65536})
      EXPECT_LE((steps - 1) / mimic::kept_stride(steps, kept) + 1, kept) << steps << " " << kept;
}

/// Resident set size of this process, bytes (/proc/self/statm).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGE_SIZE));
}

// A long reproduction's memory stays flat: 10⁶ steps allocate as often as 10⁴ (the buffers
// and records are allocated once per attempt, whatever the steps), the records hold at most
// kept_samples columns, and the resident set grows by less than the records of every step
// would take (10⁶ steps × 2 attempts × 15 doubles = 240 MB before issue 13).
TEST(Reproduction, MemoryStaysFlatOverAMillionSteps) {
  Loop loop;
  auto allocations = [&](int64_t steps, Count& rows) {
    const mimic::test::AllocationCounter counter;
    const auto attempts = mimic::reproduce(loop.encoder, loop.controller, loop.robot,
                                           loop.options(steps, 4096), &rows);
    for (const auto& a : attempts) {
      EXPECT_TRUE(a.failure.empty()) << a.failure;
      EXPECT_LE(a.position.cols(), 4096);
      EXPECT_EQ(a.steps, steps);
    }
    return counter.count();
  };
  Count short_rows, long_rows;
  const double before = resident_bytes();
  const int64_t short_run = allocations(10000, short_rows);
  const int64_t long_run = allocations(1000000, long_rows);
  const double growth = resident_bytes() - before;
  EXPECT_EQ(short_rows.rows, 20000);
  EXPECT_EQ(long_rows.rows, 2000000);
  if (mimic::test::allocation_counting_available()) {
    EXPECT_EQ(long_run, short_run);
  }
  EXPECT_LT(growth, 16.0 * (1 << 20)) << growth / (1 << 20) << " MiB";
}

/// A StepFiles folder's files, read back.
std::vector<std::vector<std::string>> rows_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

double parse(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(r.ptr, s.data() + s.size()) << s;
  return v;
}

// reproductions.csv and joints.csv: every number reads back as the same double, unknown κP, L
// and joints are empty fields, joint names are quoted where CSV needs it, and nothing is in
// place before commit().
TEST(StepFiles, RowsReadBackExactlyAndAppearOnlyOnCommit) {
  const fs::path dir = mimic::test::fresh_folder("mimic_step_files");
  mimic::RobotJoints joints;
  joints.joints.resize(2);
  joints.joints[0].name = "shoulder";
  joints.joints[1].name = "elbow, \"left\"";
  const double x[2] = {0.1 + 0.2, -1.0 / 3.0}, v[2] = {1e-300, 12345678.9};
  const double q[2] = {std::nan(""), 2.5};
  const double nan = std::nan("");
  {
    mimic::StepFiles files(dir, 2, &joints, 2);
    files.record({0, 0, 0.0, 2, x, v, 2000.0, -3.25, 2, q});
    files.record({0, 10000000, 30000.000000000004, 2, x, v, nan, nan, 2, q});
    EXPECT_FALSE(fs::exists(dir / "reproductions.csv"));
    files.commit();
  }
  const auto r = rows_of(dir / "reproductions.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0], (std::vector<std::string>{"attempt", "step", "t", "x1", "x2", "v1", "v2", "kp",
                                            "log_likelihood"}));
  EXPECT_EQ(r[1][0], "1");
  EXPECT_EQ(r[2][1], "10000000");  // steps are integers, never 1e+07
  EXPECT_EQ(parse(r[2][2]), 30000.000000000004);
  for (int d = 0; d < 2; ++d) {
    EXPECT_EQ(parse(r[1][3 + static_cast<std::size_t>(d)]), x[d]);
    EXPECT_EQ(parse(r[1][5 + static_cast<std::size_t>(d)]), v[d]);
  }
  EXPECT_EQ(parse(r[1][7]), 2000.0);
  EXPECT_EQ(parse(r[1][8]), -3.25);
  EXPECT_EQ(r[2][7], "");
  EXPECT_EQ(r[2][8], "");
  std::ifstream j(dir / "joints.csv");
  std::string header, first;
  std::getline(j, header);
  std::getline(j, first);
  EXPECT_EQ(header, "attempt,step,t,shoulder,\"elbow, \"\"left\"\"\"");
  EXPECT_EQ(first, "1,0,0,,2.5");
  // Not committed: nothing is left, not even the temporary files.
  const fs::path other = mimic::test::fresh_folder("mimic_step_files_abandoned");
  { mimic::StepFiles files(other, 2, nullptr, 1); }
  EXPECT_TRUE(fs::is_empty(other));
  fs::remove_all(dir);
  fs::remove_all(other);
}

TEST(StepFiles, RowsThatCannotFitOnTheDiskAreRefusedBeforeAnyIsWritten) {
  const fs::path dir = mimic::test::fresh_folder("mimic_step_files_full");
  try {
    mimic::StepFiles files(dir, 2, nullptr, 1e18);
    FAIL() << "10¹⁸ rows fit";
  } catch (const mimic::Error& e) {
    EXPECT_EQ(e.kind(), mimic::ErrorKind::io);
    EXPECT_NE(std::string(e.what()).find("[reproduction] steps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("GiB free in"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

}  // namespace
