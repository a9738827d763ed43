// CSV demonstrations: parsing, velocities by differences, errors with file:line, round trip.
#include "core/data/csv_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/core/data/test_support.hpp"

namespace mimic {
namespace {

using test::expect_error;
using test::ScratchDir;

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// x1 = 3 t^2 - 2 t + 1, x2 = 5 - t^2: velocities 6 t - 2 and -2 t.
double x1(double t) { return 3 * t * t - 2 * t + 1; }
double x2(double t) { return 5 - t * t; }

TEST(CsvLoader, PositionsOnlyGetTheExactDerivativeOfAQuadratic) {
  ScratchDir dir;
  const std::vector<double> times = {0.0, 0.1, 0.25, 0.3, 0.5, 0.9};  // non-uniform
  std::string csv = "demo,t,x1,x2\n";
  for (double t : times) csv += "7," + number(t) + "," + number(x1(t)) + "," + number(x2(t)) + "\n";
  for (double t : times) csv += "3," + number(t) + "," + number(x2(t)) + "," + number(x1(t)) + "\n";
  const DemoSet set = load_csv(dir.write("quad.csv", csv));

  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.dim(), 2);
  EXPECT_EQ(set.demos[0].label, "quad.csv demo 7");  // order of first appearance
  EXPECT_EQ(set.demos[1].label, "quad.csv demo 3");
  const Demonstration& d = set.demos[0];
  ASSERT_EQ(d.length(), 6);
  for (Eigen::Index k = 0; k < d.length(); ++k) {
    const double t = times[static_cast<std::size_t>(k)];
    EXPECT_DOUBLE_EQ(d.t(k), t);
    EXPECT_DOUBLE_EQ(d.position(0, k), x1(t));
    EXPECT_NEAR(d.velocity(0, k), 6 * t - 2, 1e-11) << "sample " << k;
    EXPECT_NEAR(d.velocity(1, k), -2 * t, 1e-11) << "sample " << k;
    EXPECT_NEAR(set.demos[1].velocity(1, k), 6 * t - 2, 1e-11) << "sample " << k;
  }
}

TEST(CsvLoader, VelocityColumnsAreTakenAsGiven) {
  ScratchDir dir;
  const DemoSet set = load_csv(dir.write("v.csv",
                                         "demo,t,x1,v1\n"
                                         "1,0,0,10\n"
                                         "1,1,1,20\n"
                                         "1,2,4,-30.5\n"));
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set.dim(), 1);
  EXPECT_EQ(set.demos[0].velocity(0, 0), 10.0);  // not the slope 1 of the positions
  EXPECT_EQ(set.demos[0].velocity(0, 1), 20.0);
  EXPECT_EQ(set.demos[0].velocity(0, 2), -30.5);
}

TEST(CsvLoader, SkipsBlankLinesAndToleratesCrlfAndSpaces) {
  ScratchDir dir;
  const DemoSet set = load_csv(dir.write("crlf.csv",
                                         "demo, t, x1\r\n"
                                         "\r\n"
                                         "1, 0, 1\r\n"
                                         "1, 1, 2\r\n"
                                         "1, 2, +3\r\n"));
  ASSERT_EQ(set.size(), 1u);
  EXPECT_EQ(set.demos[0].position(0, 2), 3.0);
}

TEST(CsvLoader, RaggedRowNamesFileAndLine) {
  ScratchDir dir;
  const auto path = dir.write("ragged.csv",
                              "demo,t,x1,x2\n"
                              "1,0,0,0\n"
                              "1,1,1\n"
                              "1,2,2,2\n");
  expect_error([&] { load_csv(path); }, {"ragged.csv:3:", "expected 4 fields", "got 3"});
}

TEST(CsvLoader, NonNumericFieldNamesFileLineAndColumn) {
  ScratchDir dir;
  const auto path = dir.write("text.csv",
                              "demo,t,x1\n"
                              "1,0,0\n"
                              "1,1,1\n"
                              "1,2,abc\n");
  expect_error([&] { load_csv(path); },
               {"text.csv:4:", "column 3 ('x1')", "'abc' is not a number"});
}

TEST(CsvLoader, BadHeaderSaysWhatWasExpected) {
  ScratchDir dir;
  const auto path = dir.write("header.csv", "demo,time,x1\n1,0,0\n1,1,1\n1,2,2\n");
  expect_error([&] { load_csv(path); },
               {"header.csv:1:", "bad header", "column 2 is 'time' but 't' was expected",
                "demo,t,x1,...,xD"});
  const auto short_header = dir.write("short.csv", "demo,t\n");
  expect_error([&] { load_csv(short_header); }, {"short.csv:1:", "bad header"});
  const auto empty = dir.write("empty.csv", "");
  expect_error([&] { load_csv(empty); }, {"empty.csv:1:", "empty"});
}

// Data in robot terms: 'demo,t,<name>,...' with any distinct names, positions only.
TEST(CsvLoader, NamedColumnsAreReadWithTheirNamesAndChecked) {
  ScratchDir dir;
  std::string text = "demo,t,elbow,shoulder\n";
  for (int k = 0; k < 5; ++k)
    text += "7," + number(0.1 * k) + "," + number(x1(0.1 * k)) + "," + number(x2(0.1 * k)) + "\n";
  const NamedDemoSet named = load_named_csv(dir.write("joints.csv", text));
  ASSERT_EQ(named.columns, (std::vector<std::string>{"elbow", "shoulder"}));
  ASSERT_EQ(named.set.size(), 1u);
  EXPECT_DOUBLE_EQ(named.set.demos[0].position(1, 3), x2(0.3));
  EXPECT_NEAR(named.set.demos[0].velocity(0, 2), 6 * 0.2 - 2, 1e-9);  // central differences
  expect_error([&] { load_named_csv(dir.write("twice.csv", "demo,t,x,x\n1,0,0,0\n")); },
               {"twice.csv:1:", "column 4 ('x') appears twice"});
  expect_error([&] { load_named_csv(dir.write("unnamed.csv", "demo,t,x,\n1,0,0,0\n")); },
               {"unnamed.csv:1:", "column 4 has no name"});
  expect_error([&] { load_named_csv(dir.write("start.csv", "id,t,x\n1,0,0\n")); },
               {"start.csv:1:", "must start with 'demo,t'"});
}

TEST(CsvLoader, NanValueNamesFileAndLine) {
  ScratchDir dir;
  const auto path = dir.write("nan.csv",
                              "demo,t,x1\n"
                              "1,0,0\n"
                              "1,1,nan\n"
                              "1,2,2\n");
  expect_error([&] { load_csv(path); }, {"nan.csv:3:", "column 3 ('x1')", "finite"});
  const auto inf = dir.write("inf.csv", "demo,t,x1\n1,0,0\n1,inf,1\n1,2,2\n");
  expect_error([&] { load_csv(inf); }, {"inf.csv:3:", "column 2 ('t')", "finite"});
}

TEST(CsvLoader, DemoWithTwoSamplesNamesFileAndItsLines) {
  ScratchDir dir;
  const auto path = dir.write("short_demo.csv",
                              "demo,t,x1\n"
                              "1,0,0\n"
                              "1,1,1\n"
                              "1,2,2\n"
                              "2,0,0\n"
                              "2,1,1\n");
  expect_error([&] { load_csv(path); },
               {"short_demo.csv:5:", "demo 2", "lines 5-6", "2 samples", "at least 3"});
}

TEST(CsvLoader, NonIncreasingTimeAndNonContiguousDemoAreRejected) {
  ScratchDir dir;
  const auto repeated_t = dir.write("t.csv", "demo,t,x1\n1,0,0\n1,1,1\n1,1,2\n");
  expect_error([&] { load_csv(repeated_t); }, {"t.csv:4:", "strictly increasing"});
  const auto split =
      dir.write("split.csv", "demo,t,x1\n1,0,0\n1,1,1\n1,2,2\n2,0,0\n2,1,1\n2,2,2\n1,3,3\n");
  expect_error([&] { load_csv(split); }, {"split.csv:8:", "demo 1 appears again"});
  const auto bad_id = dir.write("id.csv", "demo,t,x1\n1.5,0,0\n");
  expect_error([&] { load_csv(bad_id); }, {"id.csv:2:", "not an integer demo id"});
}

TEST(CsvLoader, MissingFileIsAnIoError) {
  ScratchDir dir;
  const auto path = dir / "absent.csv";
  try {
    load_csv(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(std::string(e.what()).find("absent.csv"), std::string::npos) << e.what();
  }
}

TEST(CsvLoader, HeaderOnlyHasNoDemonstrations) {
  ScratchDir dir;
  const auto path = dir.write("none.csv", "demo,t,x1\n");
  expect_error([&] { load_csv(path); }, {"none.csv", "no demonstrations"});
}

TEST(CsvLoader, WriteThenLoadRoundTripsBitExactly) {
  ScratchDir dir;
  DemoSet set;
  set.source = "test";
  for (int m = 0; m < 2; ++m) {
    Demonstration d;
    const Eigen::Index T = 5 + m;
    d.t = Eigen::VectorXd::LinSpaced(T, 0.0, 1.0 / 3.0);
    d.position = Eigen::MatrixXd::Random(3, T) * 1e3;
    d.velocity = Eigen::MatrixXd::Random(3, T) / 7.0;
    d.position(1, 2) = -0.0;
    d.position(2, 3) = 1e-300;
    set.demos.push_back(d);
  }
  const auto path = dir / "round.csv";
  write_csv(path, set);
  const DemoSet back = load_csv(path);
  ASSERT_EQ(back.size(), set.size());
  for (std::size_t m = 0; m < set.size(); ++m) {
    EXPECT_EQ(back.demos[m].t, set.demos[m].t);
    EXPECT_EQ(back.demos[m].position, set.demos[m].position);
    EXPECT_EQ(back.demos[m].velocity, set.demos[m].velocity);
    EXPECT_EQ(back.demos[m].label, "round.csv demo " + std::to_string(m + 1));
  }
  // Only the target is left in the folder: the temporary file was renamed.
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path()))
    ++files;
  EXPECT_EQ(files, 1);
}

TEST(CsvLoader, WriteRefusesAnInvalidSet) {
  ScratchDir dir;
  DemoSet empty;
  expect_error([&] { write_csv(dir / "x.csv", empty); }, {"no demonstrations"});
  EXPECT_FALSE(std::filesystem::exists(dir / "x.csv"));
}

}  // namespace
}  // namespace mimic
