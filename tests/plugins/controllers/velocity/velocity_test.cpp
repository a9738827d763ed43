// velocity (the plain-C plugin), loaded through the loader: the basic model.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "core/common/error.hpp"
#include "core/runtime/handles.hpp"
#include "plugins.hpp"

namespace {
mimic::ControllerHandle make() {
  return mimic::ControllerHandle(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "velocity"), "");
}
}  // namespace

TEST(Velocity, IsWrittenAgainstTheAbiWithNoParameters) {
  auto p = mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "velocity");
  EXPECT_EQ(p->params_toml, "");
  EXPECT_EQ(p->abi_major, MIMIC_ABI_MAJOR);
}

TEST(Velocity, NextVelocityIsTheDesiredVelocity) {
  auto c = make();
  const double dt = 0.003;
  c.reset(2, dt);
  double x[2] = {1, 2}, v[2] = {0.3, -0.4}, v_hat[2] = {1.5, 0.5}, acc[2];
  mimic_state now{sizeof(mimic_state), 2, x, v, 0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = 2;
  target.velocity = v_hat;
  target.valid = MIMIC_TARGET_VELOCITY;
  mimic_command command{sizeof command, 2, acc, 0, 0};
  mimic_error err{};
  ASSERT_EQ(c.step(now, target, dt, command, err), MIMIC_OK) << err.message;
  // One Euler step of the robot then gives exactly ẋ̂ (Eq. 1).
  for (int d = 0; d < 2; ++d) EXPECT_NEAR(v[d] + acc[d] * dt, v_hat[d], 1e-12);
  EXPECT_DOUBLE_EQ(command.kp, 0.0);
  EXPECT_DOUBLE_EQ(command.kv, 1.0 / dt);
}

TEST(Velocity, RejectsATargetWithoutVelocityAndAWrongDimension) {
  auto c = make();
  c.reset(2, 0.01);
  double x[2] = {}, v[2] = {}, acc[2];
  mimic_state now{sizeof(mimic_state), 2, x, v, 0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = 2;
  mimic_command command{sizeof command, 2, acc, 0, 0};
  mimic_error err{};
  EXPECT_EQ(c.step(now, target, 0.01, command, err), MIMIC_E_ARGUMENT);
  EXPECT_NE(std::string(err.message).find("no desired velocity"), std::string::npos);
  now.dim = 3;
  EXPECT_EQ(c.step(now, target, 0.01, command, err), MIMIC_E_ARGUMENT);
  EXPECT_THROW(c.reset(0, 0.01), mimic::Error);
}

TEST(Velocity, StepAllocatesNothing) {
  auto c = make();
  c.reset(2, 0.01);
  double x[2] = {}, v[2] = {}, v_hat[2] = {1, 1}, acc[2];
  mimic_state now{sizeof(mimic_state), 2, x, v, 0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = 2;
  target.velocity = v_hat;
  target.valid = MIMIC_TARGET_VELOCITY;
  mimic_command command{sizeof command, 2, acc, 0, 0};
  mimic_error err{};
  std::int64_t allocations = 0;
  mimic_status status = MIMIC_OK;
  {
    mimic::test::AllocationCounter counter;
    for (int k = 0; k < 1000; ++k) status |= c.step(now, target, 0.01, command, err);
    allocations = counter.count();
  }
  EXPECT_EQ(status, MIMIC_OK);
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  EXPECT_EQ(allocations, 0);
}
