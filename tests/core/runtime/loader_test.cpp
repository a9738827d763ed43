// The loader: real plugins from the build tree, and fixtures built to be broken.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "core/common/error.hpp"
#include "core/data/vite.hpp"
#include "core/params/param_schema.hpp"
#include "core/runtime/cancellation.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/plugin_probe.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "core/runtime/reproduction.hpp"
#include "loader_support.hpp"
#include "log_capture.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;
using mimic::Error;

using mimic::test::error_of;
using mimic::test::kFixtures;
using mimic::test::load_error;

TEST(Loader, LoadsEveryRealPluginOfTheBuildTree) {
  const auto& registry = mimic::test::build_registry();
  EXPECT_GE(registry.plugins().size(), 11u);  // opens every file
  EXPECT_TRUE(registry.failures().empty()) << registry.failures().front().message;
  for (const char* id : {"velocity", "adaptive_pd"})
    EXPECT_EQ(registry.find(MIMIC_KIND_CONTROLLER, id)->id, id);
  EXPECT_EQ(registry.find(MIMIC_KIND_ROBOT, "point_mass")->abi_major, MIMIC_ABI_MAJOR);
}

// A plugin may be created by any host, not only one that resolved its section first: every
// shipped plugin with a parameter table checks its configuration itself against the schema it
// publishes (unknown key, bounds), naming the key, and reads the schema's defaults.
TEST(Loader, EveryShippedPluginChecksItsOwnConfigurationAgainstItsSchema) {
  const auto& registry = mimic::test::build_registry();
  const std::pair<mimic_kind, const char*> plugins[] = {
      {MIMIC_KIND_ENCODER, "hmm"},     {MIMIC_KIND_ENCODER, "tgmr"},
      {MIMIC_KIND_ENCODER, "dmp"},     {MIMIC_KIND_ENCODER, "lwr"},
      {MIMIC_KIND_ENCODER, "lwpr"},    {MIMIC_KIND_CONTROLLER, "adaptive_pd"},
      {MIMIC_KIND_ROBOT, "point_mass"}};
  for (const auto& entry : plugins) {
    // Named copies: a lambda may not capture a structured binding before clang 16.
    const mimic_kind kind = entry.first;
    const char* const id = entry.second;
    const auto plugin = registry.find(kind, id);
    auto create = [&](const std::string& config) {
      if (kind == MIMIC_KIND_ENCODER) mimic::EncoderHandle h(plugin, config);
      if (kind == MIMIC_KIND_CONTROLLER) mimic::ControllerHandle h(plugin, config);
      if (kind == MIMIC_KIND_ROBOT) mimic::RobotHandle h(plugin, config);
    };
    EXPECT_NO_THROW(create("")) << id;  // every default from the schema
    const std::string unknown = error_of([&] { create("no_such_key = 1\n"); });
    EXPECT_NE(unknown.find("no_such_key: unknown key (known keys: "), std::string::npos)
        << id << ": " << unknown;
    // The first numeric parameter with a lower bound, given below it.
    const auto schema = mimic::ParamSchema::parse(plugin->params_toml, id);
    for (const auto& p : schema.params()) {
      if (!p.min || p.types.front() == "array") continue;
      const bool integer = p.types.front() == "integer";
      const std::string below = p.name + " = " +
                                (integer ? std::to_string(static_cast<int64_t>(*p.min) - 1)
                                         : std::to_string(*p.min - 1.0)) +
                                "\n";
      const std::string m = error_of([&] { create(below); });
      EXPECT_NE(m.find(p.name + ": "), std::string::npos) << id << ": " << below << m;
      EXPECT_NE(m.find("below the minimum"), std::string::npos) << id << ": " << m;
      break;
    }
  }
}

TEST(Loader, AnExceptionInCreateBecomesAnErrorWithItsMessage) {
  auto plugin = mimic::load_plugin(kFixtures / "mimic_encoder_throws_in_create.so");
  try {
    mimic::EncoderHandle encoder(plugin, "");
    FAIL() << "create should have failed";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("_throws_in_create.so): create: deliberate failure in create"),
              std::string::npos)
        << m;
    EXPECT_EQ(e.kind(), mimic::ErrorKind::internal);
  }
}

TEST(Loader, AnErrorFromStepIsReportedWithItsStatusAndMessage) {
  auto plugin = mimic::load_plugin(kFixtures / "mimic_controller_step_error.so");
  mimic::ControllerHandle controller(plugin, "");
  controller.reset(2, 0.01);
  double x[2] = {0, 0}, v[2] = {0, 0}, acc[2];
  mimic_state now{sizeof(mimic_state), 2, x, v, 0.0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = 2;
  mimic_command command{sizeof(mimic_command), 2, acc, 0, 0};
  mimic_error err{};
  EXPECT_EQ(controller.step(now, target, 0.01, command, err), MIMIC_E_NUMERIC);
  EXPECT_STREQ(err.message, "step_error: step: deliberate numeric failure");
}

TEST(Loader, FindNamesWhatIsAvailableWhenAnIdIsUnknown) {
  try {
    mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, "no_such_controller");
    FAIL();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("no controller plugin 'no_such_controller'"), std::string::npos) << m;
    EXPECT_NE(m.find("adaptive_pd"), std::string::npos) << m;
  }
}

TEST(Loader, FindByPathChecksTheKind) {
  const fs::path path = fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_controller_velocity.so";
  EXPECT_EQ(mimic::test::build_registry().find(MIMIC_KIND_CONTROLLER, path.string())->id,
            "velocity");
  EXPECT_THROW(mimic::test::build_registry().find(MIMIC_KIND_ROBOT, path.string()), Error);
  // A library named by path is probed in a child process too.
  const std::string message = error_of([] {
    mimic::test::build_registry().find(
        MIMIC_KIND_ENCODER, (kFixtures / "misbehaving" / "mimic_encoder_exit_on_open.so").string());
  });
  EXPECT_NE(message.find("ended the process (exit status 0) while being opened"), std::string::npos)
      << message;
}

// Issue 14: the same plugin id in two different files is an error naming both, unless the host
// is told that the first on the search path wins; identical copies (an installed mimic and its
// build tree) are one plugin.
TEST(Loader, DuplicateIdsInDifferentFilesAreAConflictUnlessTheFirstIsToWin) {
  const fs::path a = fs::temp_directory_path() / "mimic_dup_a";
  const fs::path b = fs::temp_directory_path() / "mimic_dup_b";
  for (const auto& d : {a, b}) {
    fs::remove_all(d);
    fs::create_directories(d);
    fs::copy_file(fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_controller_velocity.so",
                  d / "mimic_controller_velocity.so");
  }
  // Identical files: one plugin, the first, and nothing to warn of.
  for (const auto& order : {std::vector<fs::path>{a, b}, std::vector<fs::path>{b, a}}) {
    const mimic::PluginRegistry registry(order);
    ASSERT_EQ(registry.plugins().size(), 1u);
    EXPECT_EQ(registry.plugins().front()->path.parent_path(), order.front());
    EXPECT_TRUE(registry.warnings().empty());
    EXPECT_TRUE(registry.conflicts().empty());
  }
  // b's copy differs (bytes appended after its last section: it still loads).
  std::ofstream(b / "mimic_controller_velocity.so", std::ios::binary | std::ios::app) << "x";
  const mimic::PluginRegistry registry({a, b});
  // find() opens the files named for the plugin on the whole path: the conflict is seen.
  const std::string message = error_of([&] { registry.find(MIMIC_KIND_CONTROLLER, "velocity"); });
  ASSERT_EQ(registry.conflicts().size(), 1u);
  EXPECT_EQ(message, registry.conflicts().front());
  for (const auto& d : {a, b})
    EXPECT_NE(message.find((d / "mimic_controller_velocity.so").string()), std::string::npos)
        << message;
  EXPECT_NE(message.find("--first-plugin-wins"), std::string::npos) << message;
  mimic::PluginLoadOptions first;
  first.first_plugin_wins = true;
  for (const auto& order : {std::vector<fs::path>{a, b}, std::vector<fs::path>{b, a}}) {
    const mimic::PluginRegistry r(order, first);
    EXPECT_EQ(r.find(MIMIC_KIND_CONTROLLER, "velocity")->path.parent_path(), order.front());
    ASSERT_EQ(r.warnings().size(), 1u);
    EXPECT_NE(r.warnings().front().find("shadowed"), std::string::npos);
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Loader, SearchPathPutsPluginDirsFirstThenTheEnvironment) {
  const fs::path a = fs::temp_directory_path() / "mimic_search_a";
  const fs::path b = fs::temp_directory_path() / "mimic_search_b";
  fs::create_directories(a);
  fs::create_directories(b);
  setenv("MIMIC_PLUGIN_PATH", (b.string() + ":/nonexistent").c_str(), 1);
  const auto path = mimic::plugin_search_path({a});
  unsetenv("MIMIC_PLUGIN_PATH");
  ASSERT_GE(path.size(), 3u);
  EXPECT_EQ(path[0], fs::weakly_canonical(a));
  EXPECT_EQ(path[1], fs::weakly_canonical(b));
  EXPECT_EQ(path[2], fs::weakly_canonical(MIMIC_BUILD_PLUGIN_DIR));
  fs::remove_all(a);
  fs::remove_all(b);
}

// ---- ABI 2.0: factories, capabilities, the host table, extensions ----

namespace {
const fs::path kLinearSystem = kFixtures / "linear_system" / "mimic_encoder_linear_system.so";

mimic::DemoSet two_line_demos() {
  mimic::DemoSet set;
  for (int m = 0; m < 2; ++m) {
    mimic::Demonstration d;
    d.t = Eigen::VectorXd::LinSpaced(50, 0.0, 0.49);
    d.position.resize(2, 50);
    d.velocity.resize(2, 50);
    for (int k = 0; k < 50; ++k) {
      d.position.col(k) << 1.0 - k / 49.0, 0.5 * m - 0.5 * m * k / 49.0;
      d.velocity.col(k) << -1.0 / 0.49, -0.5 * m / 0.49;
    }
    set.demos.push_back(d);
  }
  return set;
}
}  // namespace

TEST(Loader, OneLibraryMayHoldSeveralPluginsOfDifferentKinds) {
  const auto plugins = mimic::load_library(kLinearSystem);
  ASSERT_EQ(plugins.size(), 3u);
  EXPECT_EQ(plugins[0]->kind, MIMIC_KIND_ENCODER);
  EXPECT_EQ(plugins[0]->id, "linear_system");
  EXPECT_EQ(plugins[1]->kind, MIMIC_KIND_ENCODER);
  EXPECT_EQ(plugins[1]->id, "landmark_goal");
  EXPECT_EQ(plugins[2]->kind, MIMIC_KIND_CONTROLLER);
  EXPECT_EQ(plugins[2]->id, "fixed_gains");
  // The declared capabilities, extensions included, come with the descriptor.
  EXPECT_TRUE(plugins[0]->provides & MIMIC_CAP_STATE_SPACE);
  EXPECT_TRUE(plugins[0]->provides & MIMIC_CAP_SCORE);
  EXPECT_TRUE(plugins[2]->provides & MIMIC_CAP_GAIN_RANGE);
  // A registry over its folder finds all three; load_plugin asks which one.
  const mimic::PluginRegistry registry({kLinearSystem.parent_path()});
  EXPECT_EQ(registry.plugins().size(), 3u);
  EXPECT_EQ(registry.find(MIMIC_KIND_CONTROLLER, kLinearSystem.string())->id, "fixed_gains");
  const std::string message = load_error(kLinearSystem);
  EXPECT_NE(message.find("holds several plugins"), std::string::npos) << message;
}

TEST(Loader, AnInstanceKnowsItsPathThroughTheHostTableAndLogsIntoTheHostsLog) {
  const auto plugins = mimic::load_library(kLinearSystem);
  mimic::EncoderHandle encoder(plugins[0], "");
  mimic::test::LogCapture log;
  encoder.fit(two_line_demos());
  EXPECT_EQ(log.last_with("fitted"),
            "info: linear_system: fitted; loaded from " + fs::absolute(kLinearSystem).string());
}

// The controller's needs are checked against the encoder's provides, both with their
// configurations, and the message names both plugins and what is missing.
TEST(Capabilities, AMissingCapabilityNamesBothPluginsAndWhatIsMissing) {
  const auto& registry = mimic::test::build_registry();
  mimic::EncoderHandle dmp(registry.find(MIMIC_KIND_ENCODER, "dmp"), "");
  mimic::ControllerHandle needs(
      mimic::load_plugin(kFixtures / "mimic_controller_needs_covariance.so"), "");
  try {
    mimic::check_compatible(dmp, needs);
    FAIL() << "dmp gives no covariance";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("controller 'needs_covariance'"), std::string::npos) << m;
    EXPECT_NE(m.find("encoder 'dmp'"), std::string::npos) << m;
    EXPECT_NE(m.find("needs position_covariance"), std::string::npos) << m;
  }
  mimic::EncoderHandle hmm(registry.find(MIMIC_KIND_ENCODER, "hmm"), "");
  EXPECT_NO_THROW(mimic::check_compatible(hmm, needs));
}

TEST(Capabilities, AdaptivePdNeedsTheLikelihoodOnlyWithTheAdaptiveGain) {
  const auto& registry = mimic::test::build_registry();
  const auto pd = registry.find(MIMIC_KIND_CONTROLLER, "adaptive_pd");
  mimic::EncoderHandle dmp(registry.find(MIMIC_KIND_ENCODER, "dmp"), "");
  mimic::ControllerHandle adaptive(pd, "");
  EXPECT_TRUE(adaptive.capabilities().needs & MIMIC_CAP_LOG_LIKELIHOOD);
  EXPECT_THROW(mimic::check_compatible(dmp, adaptive), Error);
  mimic::ControllerHandle fixed(pd, "gain = \"fixed\"\nkp = 100.0");
  EXPECT_FALSE(fixed.capabilities().needs & MIMIC_CAP_LOG_LIKELIHOOD);
  EXPECT_NO_THROW(mimic::check_compatible(dmp, fixed));
}

// Ctrl-C during a fit: the host's progress answers "stop", the plugin unwinds, the handle
// throws a `cancelled` error, and the instance keeps what it had (here: no model).
TEST(Cancellation, AFitCancelledThroughTheHostTableStopsCleanly) {
  const auto plugins = mimic::load_library(kLinearSystem);
  mimic::EncoderHandle encoder(plugins[0], "iterations = 1000000");
  int reports = 0;
  mimic::clear_cancel();
  try {
    encoder.fit(two_line_demos(), [&](const char*, int64_t, int64_t, double) {
      if (++reports == 5) mimic::request_cancel();
    });
    FAIL() << "the fit ran to its end";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), mimic::ErrorKind::cancelled) << e.what();
    EXPECT_NE(std::string(e.what()).find("cancelled"), std::string::npos) << e.what();
  }
  mimic::clear_cancel();
  EXPECT_EQ(reports, 5);                // it stopped at the report that asked
  EXPECT_THROW(encoder.info(), Error);  // no half model
  mimic::EncoderHandle again(plugins[0], "iterations = 3");
  again.fit(two_line_demos());
  EXPECT_EQ(again.info().dim, 2);
}

// Every shipped encoder with a long fit stops the same way (they all report through the
// host table).
TEST(Cancellation, ShippedEncodersStopAtTheirFirstProgressReport) {
  for (const char* id : {"hmm", "tgmr", "dmp", "lwr", "lwpr"}) {
    mimic::EncoderHandle encoder(mimic::test::find_plugin(MIMIC_KIND_ENCODER, id), "");
    mimic::clear_cancel();
    mimic::request_cancel();
    try {
      encoder.fit(two_line_demos());
      ADD_FAILURE() << id << " ignored the stop";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), mimic::ErrorKind::cancelled) << id << ": " << e.what();
    }
    mimic::clear_cancel();
  }
}

TEST(Extensions, AMissingExtensionIsNull) {
  mimic::EncoderHandle dmp(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "dmp"), "");
  EXPECT_EQ(dmp.extension(MIMIC_EXT_ENCODER_STATE_SPACE), nullptr);
  EXPECT_EQ(dmp.extension("mimic.no_such/1"), nullptr);
  EXPECT_EQ(dmp.extension(nullptr), nullptr);
  mimic::ControllerHandle velocity(mimic::test::find_plugin(MIMIC_KIND_CONTROLLER, "velocity"), "");
  EXPECT_FALSE(velocity.gain_range(0.01).has_value());
  EXPECT_EQ(velocity.capabilities().needs, MIMIC_CAP_TARGET_VELOCITY);
}

TEST(Extensions, AFixtureEncodersStateSpaceAndScoreComeThroughTheLoader) {
  const auto plugins = mimic::load_library(kLinearSystem);
  mimic::EncoderHandle encoder(plugins[0], "rate = 3.0");
  const auto demos = two_line_demos();
  encoder.fit(demos);
  const auto states = encoder.linear_states();
  ASSERT_TRUE(states.has_value());
  ASSERT_EQ(states->size(), 1u);
  EXPECT_TRUE((*states)[0].A.isApprox(-3.0 * Eigen::MatrixXd::Identity(2, 2)));
  const Eigen::Vector2d x(0.3, 0.2);
  EXPECT_TRUE(encoder.field_velocity(x).isApprox(-3.0 * (x - demos.mean_end())));
  // The score ranks the trajectory the model describes above one going the other way.
  mimic::Demonstration backwards = demos.demos[0];
  backwards.velocity = -backwards.velocity;
  EXPECT_GT(*encoder.score(demos.demos[0]), *encoder.score(backwards));
}

// mimic.encoder.task_parameters/1: a goal learned relative to a landmark follows the landmark to
// a new place, and a moving landmark moves it between steps.
TEST(Extensions, TaskParametersCarryLandmarkFramesForFitResetAndMovingLandmarks) {
  const auto plugins = mimic::load_library(kLinearSystem);
  auto plugin = std::find_if(plugins.begin(), plugins.end(),
                             [](const auto& p) { return p->id == "landmark_goal"; });
  ASSERT_NE(plugin, plugins.end());
  EXPECT_TRUE((*plugin)->provides & MIMIC_CAP_TASK_PARAMETERS);
  mimic::EncoderHandle encoder(*plugin, "rate = 2.0");
  auto rotation = [](double a) {
    Eigen::Matrix2d R;
    R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
    return Eigen::MatrixXd(R);
  };
  const Eigen::Vector2d local(0.2, -0.1);  // the goal, seen from the landmark
  const auto demos = two_line_demos();
  std::vector<std::vector<mimic::EncoderHandle::Frame>> per_demo;
  for (std::size_t m = 0; m < demos.size(); ++m) {
    const Eigen::MatrixXd A = rotation(0.3 + 0.5 * static_cast<double>(m));
    per_demo.push_back({{A, demos.demos[m].position.rightCols(1) - A * local}});
  }
  EXPECT_THROW(encoder.fit(demos), Error);  // frames first
  {
    mimic_error early{};
    const mimic::EncoderHandle::Frame f{rotation(0.0), Eigen::Vector2d(0, 0)};
    EXPECT_EQ(encoder.update_frame(0, f, early), MIMIC_E_STATE);
    EXPECT_NE(std::string(early.message).find("landmark_goal: update_frame: call set_frames first"),
              std::string::npos)
        << early.message;
  }
  encoder.set_demo_frames(per_demo);
  encoder.fit(demos);
  // A new situation: the landmark elsewhere, turned.
  const Eigen::MatrixXd A = rotation(-1.0);
  const Eigen::Vector2d b(0.7, 0.4);
  encoder.set_frames({{A, b}});
  encoder.reset(demos.demos[0].position.col(0), Eigen::VectorXd(), 0.01);
  double x[2] = {0.5, 0.5}, v[2] = {0, 0}, x_hat[2], v_hat[2];
  const mimic_state now{sizeof(mimic_state), 2, x, v, 0.0};
  mimic_target target{};
  target.struct_size = sizeof target;
  target.dim = 2;
  target.position = x_hat;
  target.velocity = v_hat;
  mimic_error err{};
  ASSERT_EQ(encoder.step(now, 0.01, target, err), MIMIC_OK) << err.message;
  const Eigen::Vector2d goal = A * local + b;
  EXPECT_NEAR(v_hat[0], -2.0 * (x[0] - goal(0)), 1e-12);
  EXPECT_NEAR(v_hat[1], -2.0 * (x[1] - goal(1)), 1e-12);
  // The landmark moves during the reproduction.
  const mimic::EncoderHandle::Frame moved{rotation(0.0), Eigen::Vector2d(-0.3, 0.1)};
  ASSERT_EQ(encoder.update_frame(0, moved, err), MIMIC_OK) << err.message;
  ASSERT_EQ(encoder.step(now, 0.01, target, err), MIMIC_OK);
  const Eigen::Vector2d goal2 = local + moved.b;
  EXPECT_NEAR(v_hat[0], -2.0 * (x[0] - goal2(0)), 1e-12);
  EXPECT_NEAR(v_hat[1], -2.0 * (x[1] - goal2(1)), 1e-12);
  EXPECT_EQ(encoder.update_frame(3, moved, err), MIMIC_E_ARGUMENT);  // no frame 4
  // An encoder without the extension says so.
  mimic::EncoderHandle dmp(mimic::test::find_plugin(MIMIC_KIND_ENCODER, "dmp"), "");
  try {
    dmp.set_frames({{A, b}});
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), mimic::ErrorKind::unsupported);
  }
}

// mimic.robot.kinematics/1 from a robot written in plain C: joints and limits, frames, forward
// kinematics, a Jacobian that is the derivative of it, inverse kinematics with a status.
TEST(Extensions, RobotKinematicsOfAPlainCArm) {
  mimic::RobotHandle robot(mimic::load_plugin(kFixtures / "mimic_robot_planar_arm.so"), "");
  EXPECT_TRUE(robot.capabilities().provides & MIMIC_CAP_KINEMATICS);
  const auto* k =
      static_cast<const mimic_robot_kinematics*>(robot.extension(MIMIC_EXT_ROBOT_KINEMATICS));
  ASSERT_NE(k, nullptr);
  // An ABI 2.0 table: it ends at set_command_mode.
  ASSERT_EQ(k->struct_size, offsetof(mimic_robot_kinematics, command_mode));
  void* self = const_cast<void*>(robot.instance());
  ASSERT_EQ(k->num_joints(self), 2);
  mimic_joint j{};
  j.struct_size = sizeof j;
  mimic_error err{};
  ASSERT_EQ(k->joint(self, 1, &j, &err), MIMIC_OK);
  EXPECT_STREQ(j.name, "elbow");
  EXPECT_LT(j.position_min, j.position_max);
  EXPECT_EQ(k->joint(self, 2, &j, &err), MIMIC_E_ARGUMENT);
  ASSERT_EQ(k->num_frames(self), 2);
  EXPECT_STREQ(k->frame_name(self, 1), "tool");
  EXPECT_EQ(k->frame_name(self, 2), nullptr);

  mimic_pose pose{};
  pose.struct_size = sizeof pose;
  const double straight[2] = {0.0, 0.0};
  ASSERT_EQ(k->forward_kinematics(self, straight, 2, 1, &pose, &err), MIMIC_OK);
  EXPECT_NEAR(pose.position[0], 2.0, 1e-12);
  EXPECT_NEAR(pose.orientation[0], 1.0, 1e-12);  // identity quaternion
  // The Jacobian's linear rows are the derivative of the tool's position.
  const double q[2] = {0.4, -0.9};
  double J[12];
  ASSERT_EQ(k->jacobian(self, q, 2, 1, J, 6, 2, &err), MIMIC_OK);
  for (int c = 0; c < 2; ++c) {
    double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]};
    qp[c] += 1e-6;
    qm[c] -= 1e-6;
    mimic_pose pp{}, pm{};
    pp.struct_size = pm.struct_size = sizeof(mimic_pose);
    k->forward_kinematics(self, qp, 2, 1, &pp, &err);
    k->forward_kinematics(self, qm, 2, 1, &pm, &err);
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(J[c * 6 + r], (pp.position[r] - pm.position[r]) / 2e-6, 1e-6) << r << "," << c;
    EXPECT_NEAR(J[c * 6 + 5], 1.0, 1e-12);  // both joints turn about z
  }
  EXPECT_EQ(k->jacobian(self, q, 2, 1, J, 3, 2, &err), MIMIC_E_ARGUMENT);  // wrong rows
  EXPECT_EQ(k->jacobian(self, q, 3, 1, J, 6, 3, &err), MIMIC_E_ARGUMENT);  // wrong dof

  // Inverse kinematics: back to q from its pose, and an unreachable target said so.
  k->forward_kinematics(self, q, 2, 1, &pose, &err);
  double seed[2] = {0.3, -0.8}, solved[2];
  mimic_ik_result result{};
  result.struct_size = sizeof result;
  ASSERT_EQ(k->inverse_kinematics(self, 1, &pose, seed, solved, 2, &result, &err), MIMIC_OK);
  EXPECT_EQ(result.status, MIMIC_IK_CONVERGED);
  EXPECT_NEAR(solved[0], q[0], 1e-9);
  EXPECT_NEAR(solved[1], q[1], 1e-9);
  EXPECT_LT(result.position_residual, 1e-9);
  pose.position[0] = 3.0;
  pose.position[1] = 0.0;
  ASSERT_EQ(k->inverse_kinematics(self, 1, &pose, seed, solved, 2, &result, &err), MIMIC_OK);
  EXPECT_EQ(result.status, MIMIC_IK_UNREACHABLE);
  EXPECT_NEAR(result.position_residual, 1.0, 1e-9);

  // The state in joint and task space after a reset.
  robot.reset(Eigen::Vector2d(0.4, -0.9), Eigen::Vector2d(0.1, 0.0));
  double qs[2], qd[2], twist[6];
  ASSERT_EQ(k->joint_state(self, qs, qd, 2, &err), MIMIC_OK);
  EXPECT_DOUBLE_EQ(qs[0], 0.4);
  ASSERT_EQ(k->task_state(self, 1, &pose, twist, &err), MIMIC_OK);
  EXPECT_NEAR(twist[0], 0.1 * J[0], 1e-12);
  EXPECT_EQ(k->command_modes(self), MIMIC_COMMAND_JOINT_ACCELERATION);
  EXPECT_EQ(k->set_command_mode(self, MIMIC_COMMAND_TASK_ACCELERATION, 1, &err),
            MIMIC_E_UNSUPPORTED);
}

// Ctrl-C during a reproduction: the host's loop stops between steps with a `cancelled` error
// (a long rollout is not left to run to its end).
TEST(Cancellation, AReproductionStopsBetweenStepsWhenTheUserAsksForAStop) {
  const auto& registry = mimic::test::build_registry();
  mimic::EncoderHandle encoder(registry.find(MIMIC_KIND_ENCODER, "dmp"), "");
  mimic::ControllerHandle controller(registry.find(MIMIC_KIND_CONTROLLER, "velocity"), "");
  mimic::RobotHandle robot(registry.find(MIMIC_KIND_ROBOT, "point_mass"), "");
  mimic::ViteOptions vo;
  const mimic::DemoSet demos = mimic::generate_vite(vo);
  encoder.fit(demos);
  mimic::ReproductionOptions o;
  o.dt = 0.003;
  o.steps = 100000;
  o.starts.push_back({demos.demos[0].position.col(0), Eigen::VectorXd(), 0});
  mimic::request_cancel();
  try {
    mimic::reproduce(encoder, controller, robot, o);
    FAIL() << "the reproduction ran on";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), mimic::ErrorKind::cancelled) << e.what();
    EXPECT_NE(std::string(e.what()).find("stopped during reproduction 1"), std::string::npos);
  }
  mimic::clear_cancel();
}

// Issue 14: only the libraries a pipeline needs are opened. A library whose constructor runs
// code (here: leaves a mark) beside the plugin a pipeline names is not opened by finding that
// plugin, in this process or in the probe's child; listing every plugin opens it.
TEST(Loader, FindingAPluginOpensOnlyTheLibrariesItNeeds) {
  const fs::path dir = mimic::test::fresh_folder("mimic_lazy_loading");
  const fs::path mark = dir / "mark";
  fs::copy_file(fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_controller_velocity.so",
                dir / "mimic_controller_velocity.so");
  fs::copy_file(kFixtures / "marking" / "mimic_encoder_mark_on_open.so",
                dir / "mimic_encoder_mark_on_open.so");
  // A robot library holding a plugin not named by its file: found among the robots' files.
  fs::copy_file(fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_robot_arms.so",
                dir / "mimic_robot_arms.so");
  ::setenv("MIMIC_FIXTURE_MARK", mark.c_str(), 1);
  mimic::PluginLoadOptions options;
  options.probe_cache = "";  // probe every time: the child would leave the mark too
  const mimic::PluginRegistry registry({dir}, options);
  EXPECT_EQ(registry.find(MIMIC_KIND_CONTROLLER, "velocity")->id, "velocity");
  EXPECT_EQ(registry.find(MIMIC_KIND_ROBOT, "wam")->id, "wam");
  EXPECT_EQ(registry.opened(), (std::vector<fs::path>{dir / "mimic_controller_velocity.so",
                                                      dir / "mimic_robot_arms.so"}));
  EXPECT_FALSE(fs::exists(mark));
  EXPECT_TRUE(registry.failures().empty());
  // `mimic plugins`: every file, the marking one included (it holds no plugin: a failure).
  EXPECT_EQ(registry.plugins().size(), 4u);  // velocity, icub, wam, hoap3
  EXPECT_TRUE(fs::exists(mark));
  ASSERT_EQ(registry.failures().size(), 1u);
  EXPECT_NE(registry.failures().front().message.find("mimic_encoder_mark_on_open.so"),
            std::string::npos);
  ::unsetenv("MIMIC_FIXTURE_MARK");
  fs::remove_all(dir);
}

// Lazy opening keeps the search order's precedence: a plugin in an earlier folder takes
// precedence over one under its own file name in a later folder, whatever its file is named.
TEST(Loader, APluginInAnEarlierFolderPrecedesOneUnderItsOwnFileNameLater) {
  const fs::path early = mimic::test::fresh_folder("mimic_precedence_early");
  const fs::path late = mimic::test::fresh_folder("mimic_precedence_late");
  const fs::path velocity = fs::path(MIMIC_BUILD_PLUGIN_DIR) / "mimic_controller_velocity.so";
  fs::copy_file(velocity, early / "mimic_controller_bundle.so");
  fs::copy_file(velocity, late / "mimic_controller_velocity.so");
  std::ofstream(late / "mimic_controller_velocity.so", std::ios::binary | std::ios::app) << "x";
  const mimic::PluginRegistry registry({early, late});
  const std::string message = error_of([&] { registry.find(MIMIC_KIND_CONTROLLER, "velocity"); });
  EXPECT_NE(message.find("is provided by two different files"), std::string::npos) << message;
  mimic::PluginLoadOptions first;
  first.first_plugin_wins = true;
  const mimic::PluginRegistry wins({early, late}, first);
  EXPECT_EQ(wins.find(MIMIC_KIND_CONTROLLER, "velocity")->path,
            early / "mimic_controller_bundle.so");
  fs::remove_all(early);
  fs::remove_all(late);
}
