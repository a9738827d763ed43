// Validation of demonstration sets: every rejected case, with source, demo and row named.
#include "core/data/validate.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "tests/core/data/test_support.hpp"

namespace mimic {
namespace {

using test::expect_error;

Demonstration make_demo(int D, Eigen::Index T) {
  Demonstration d;
  d.t = Eigen::VectorXd::LinSpaced(T, 0.0, static_cast<double>(T - 1) * 0.1);
  d.position = Eigen::MatrixXd::Zero(D, T);
  d.velocity = Eigen::MatrixXd::Zero(D, T);
  return d;
}

DemoSet two_demos() {
  DemoSet set;
  set.demos = {make_demo(2, 5), make_demo(2, 4)};
  set.demos[1].label = "file.mat demo 7";
  return set;
}

TEST(Validate, AcceptsAConsistentSet) { EXPECT_NO_THROW(validate_demo_set(two_demos(), "src")); }

TEST(Validate, RejectsAnEmptySet) {
  expect_error([] { validate_demo_set(DemoSet{}, "empty.csv"); },
               {"empty.csv", "no demonstrations"});
}

TEST(Validate, RejectsADemoShorterThanThreeSamples) {
  DemoSet set = two_demos();
  set.demos[1] = make_demo(2, 2);
  expect_error([&] { validate_demo_set(set, "src.csv"); },
               {"src.csv: demo 2", "has 2 samples", "at least 3"});
}

TEST(Validate, RejectsNonFiniteValuesNamingDemoAndRow) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  DemoSet a = two_demos();
  a.demos[1].position(1, 2) = nan;
  expect_error([&] { validate_demo_set(a, "src"); },
               {"src: demo 2 (file.mat demo 7): row 3: position[2] is NaN", "finite"});
  DemoSet b = two_demos();
  b.demos[0].velocity(0, 4) = -inf;
  expect_error([&] { validate_demo_set(b, "src"); }, {"demo 1", "row 5", "velocity[1] is -inf"});
  DemoSet c = two_demos();
  c.demos[0].t(1) = inf;
  expect_error([&] { validate_demo_set(c, "src"); }, {"demo 1", "row 2", "t is +inf"});
}

TEST(Validate, RejectsShapeMismatches) {
  DemoSet a = two_demos();
  a.demos[0].velocity = Eigen::MatrixXd::Zero(2, 4);
  expect_error([&] { validate_demo_set(a, "src"); },
               {"demo 1", "velocity is 2 x 4 but position is 2 x 5"});
  DemoSet b = two_demos();
  b.demos[0].t = Eigen::VectorXd::LinSpaced(4, 0, 1);
  expect_error([&] { validate_demo_set(b, "src"); }, {"demo 1", "t has 4 entries", "5 samples"});
  DemoSet c = two_demos();
  c.demos[1] = make_demo(3, 4);
  expect_error([&] { validate_demo_set(c, "src"); }, {"demo 2", "D = 3", "demo 1 has D = 2"});
  DemoSet d = two_demos();
  d.demos[0] = make_demo(0, 4);
  expect_error([&] { validate_demo_set(d, "src"); }, {"demo 1", "0 dimensions"});
}

TEST(Validate, RejectsTimesThatDoNotIncreaseStrictly) {
  DemoSet set = two_demos();
  set.demos[0].t(3) = set.demos[0].t(2);
  expect_error([&] { validate_demo_set(set, "src"); }, {"demo 1", "row 4", "strictly increasing"});
  set.demos[0].t(3) = set.demos[0].t(2) - 1.0;
  expect_error([&] { validate_demo_set(set, "src"); }, {"row 4"});
}

TEST(Validate, CheckDimensionNamesBothDimensions) {
  DemoSet set;
  set.demos = {make_demo(3, 4)};
  set.source = "data.csv";
  EXPECT_NO_THROW(check_dimension(set, 3, "hmm: reset"));
  expect_error([&] { check_dimension(set, 2, "hmm: reset"); },
               {"hmm: reset", "data.csv", "data has D = 3 but the model was learned on D = 2"});
}

}  // namespace
}  // namespace mimic
