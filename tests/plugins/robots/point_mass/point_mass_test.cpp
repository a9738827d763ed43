// point_mass, loaded through the loader: Euler integration and limits.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "core/common/error.hpp"
#include "core/runtime/handles.hpp"
#include "plugins.hpp"

namespace {
mimic::RobotHandle make(const std::string& config = "") {
  return mimic::RobotHandle(mimic::test::find_plugin(MIMIC_KIND_ROBOT, "point_mass"), config);
}
struct Buffer {
  double x[4], v[4];
  mimic_state_buffer b{sizeof(mimic_state_buffer), 4, 0, x, v, 0};
};
}  // namespace

TEST(PointMass, SemiImplicitEulerAsInFootnote4) {
  auto r = make();
  r.reset(Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d(0.5, 0.0));
  const double a[2] = {2.0, -1.0};
  mimic_error err{};
  ASSERT_EQ(r.apply(a, 2, 0.1, err), MIMIC_OK);
  Buffer s;
  ASSERT_EQ(r.read_state(s.b, err), MIMIC_OK);
  ASSERT_EQ(s.b.dim, 2);
  EXPECT_DOUBLE_EQ(s.v[0], 0.5 + 0.2);
  EXPECT_DOUBLE_EQ(s.x[0], 1.0 + 0.7 * 0.1);  // position uses the new velocity
  EXPECT_DOUBLE_EQ(s.v[1], -0.1);
  EXPECT_DOUBLE_EQ(s.x[1], 2.0 - 0.01);
  EXPECT_NEAR(s.b.t, 0.1, 1e-15);
}

TEST(PointMass, ExplicitEulerUsesTheOldVelocity) {
  auto r = make("integrator = \"explicit_euler\"");
  r.reset(Eigen::VectorXd::Zero(1), Eigen::VectorXd::Ones(1));
  const double a[1] = {10.0};
  mimic_error err{};
  ASSERT_EQ(r.apply(a, 1, 0.1, err), MIMIC_OK);
  Buffer s;
  ASSERT_EQ(r.read_state(s.b, err), MIMIC_OK);
  EXPECT_DOUBLE_EQ(s.x[0], 0.1);
  EXPECT_DOUBLE_EQ(s.v[0], 2.0);
}

TEST(PointMass, LimitsClampThePositionAndStopTheOutwardVelocity) {
  auto r = make("lower = [-1.0, -1.0]\nupper = [1.0, 1.0]");
  r.reset(Eigen::Vector2d(0.95, 0.0), Eigen::VectorXd());
  const double a[2] = {100.0, 0.0};
  mimic_error err{};
  ASSERT_EQ(r.apply(a, 2, 0.1, err), MIMIC_OK);
  Buffer s;
  ASSERT_EQ(r.read_state(s.b, err), MIMIC_OK);
  EXPECT_DOUBLE_EQ(s.x[0], 1.0);
  EXPECT_DOUBLE_EQ(s.v[0], 0.0);
  EXPECT_THROW(r.reset(Eigen::Vector3d::Zero(), Eigen::VectorXd()),
               mimic::Error);  // limits are 2-D
}

TEST(PointMass, RejectsNonFiniteCommandsAndBadConfigurations) {
  auto r = make();
  r.reset(Eigen::Vector2d::Zero(), Eigen::VectorXd());
  const double a[2] = {std::numeric_limits<double>::quiet_NaN(), 0.0};
  mimic_error err{};
  EXPECT_EQ(r.apply(a, 2, 0.1, err), MIMIC_E_NUMERIC);
  EXPECT_EQ(r.apply(a, 3, 0.1, err), MIMIC_E_ARGUMENT);
  EXPECT_THROW(make("lower = [1.0]\nupper = [0.0]"), mimic::Error);
  EXPECT_THROW(make("integrator = \"rk4\""), mimic::Error);
  EXPECT_THROW(make("dim = 3").reset(Eigen::Vector2d::Zero(), Eigen::VectorXd()), mimic::Error);
}

TEST(PointMass, ReadAndApplyAllocateNothing) {
  auto r = make();
  r.reset(Eigen::Vector2d::Zero(), Eigen::VectorXd());
  const double a[2] = {0.1, 0.2};
  mimic_error err{};
  Buffer s;
  mimic_status status = MIMIC_OK;
  std::int64_t allocations = 0;
  {
    mimic::test::AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) {
      status |= r.read_state(s.b, err);
      status |= r.apply(a, 2, 0.001, err);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(status, MIMIC_OK);
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  EXPECT_EQ(allocations, 0);
}
