// The arms' MuJoCo backend (backend = "mujoco"): computed-torque control holds a posture under
// gravity and tracks commanded joint accelerations as the kinematic backend integrates them,
// its torques respect the effort limits, and MuJoCo's kinematics of the shipped URDF agree with
// core/kinematics (KDL). (A simulated step allocates nothing: arms_plugin_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "core/kinematics/robot_description.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/robot_joints.hpp"
#include "log_capture.hpp"
#include "mujoco_simulation.hpp"
#include "plugins.hpp"

namespace {

using mimic::test::make_robot;

Eigen::VectorXd joint_state(mimic::RobotHandle& r) {
  double x[32], v[32];
  mimic_state_buffer b{sizeof(mimic_state_buffer), 32, 0, x, v, 0};
  mimic_error err{};
  EXPECT_EQ(r.read_state(b, err), MIMIC_OK) << err.message;
  return Eigen::Map<Eigen::VectorXd>(x, b.dim);
}

std::string urdf_path(const std::string& robot) {
  return std::string(MIMIC_SOURCE_DIR) + "/configs/robots/" + robot + ".urdf";
}

}  // namespace

TEST(MujocoBackend, ComputedTorqueHoldsAPostureUnderGravity) {
  auto r = make_robot("wam", "backend = \"mujoco\"");
  Eigen::VectorXd q0(7);
  q0 << 0.0, 0.8, 0.0, 1.2, 0.0, 0.4, 0.0;  // the arm reaching forward: gravity pulls it down
  r.reset(q0, Eigen::VectorXd());
  const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
  mimic_error err{};
  for (int s = 0; s < 1000; ++s) ASSERT_EQ(r.apply(zero, 7, 0.002, err), MIMIC_OK) << err.message;
  // 2 s later it has not moved: the torques cancel gravity (the kinematic model would stay put
  // without any, so only a simulation can fail this).
  EXPECT_LT((joint_state(r) - q0).cwiseAbs().maxCoeff(), 1e-6) << joint_state(r).transpose();
}

TEST(MujocoBackend, WithoutEnoughTorqueTheArmSagsAndTheClampIsReported) {
  // The same posture with the WAM's URDF efforts scaled down a hundredfold: computed torque
  // asks for more than the motors give, the shoulder sags, and the log says so.
  std::ifstream in(urdf_path("wam"));
  std::stringstream text;
  text << in.rdbuf();
  std::string weak = text.str();
  for (const char* e : {"effort=\"60.0\"", "effort=\"45.0\"", "effort=\"30.0\""}) {
    for (auto p = weak.find(e); p != std::string::npos; p = weak.find(e))
      weak.replace(p, std::string(e).size(), "effort=\"0.5\"");
  }
  const std::string path = testing::TempDir() + "/weak_wam.urdf";
  std::ofstream(path) << weak;
  {
    auto r = make_robot("wam", "backend = \"mujoco\"\nurdf = \"" + path + "\"");
    Eigen::VectorXd q0(7);
    q0 << 0.0, 0.8, 0.0, 1.2, 0.0, 0.4, 0.0;
    r.reset(q0, Eigen::VectorXd());
    const double zero[7] = {0, 0, 0, 0, 0, 0, 0};
    mimic_error err{};
    for (int s = 0; s < 200; ++s) ASSERT_EQ(r.apply(zero, 7, 0.002, err), MIMIC_OK);
    EXPECT_GT((joint_state(r) - q0).norm(), 1e-2);
    const auto clamps = mimic::robot_clamps(r);  // what the host reports per attempt
    ASSERT_TRUE(clamps);
    const std::string line = mimic::describe_clamps(*clamps, *mimic::robot_joints(r));
    EXPECT_NE(line.find("shoulder_pitch held at its effort limit in 200 steps"), std::string::npos)
        << line;
  }
}

TEST(MujocoBackend, TracksASmoothJointTrajectoryAsTheKinematicBackendIntegratesIt) {
  for (const char* robot : {"wam", "hoap3", "icub"}) {
    auto sim = make_robot(robot, "backend = \"mujoco\"");
    auto kin = make_robot(robot, "");
    const int n = sim.info().dof;
    Eigen::VectorXd q0(n);
    const auto description = mimic::kinematics::RobotDescription::from_file(urdf_path(robot));
    for (int j = 0; j < n; ++j) {
      const auto& l = description.joints()[static_cast<std::size_t>(j)].limits;
      q0(j) = 0.5 * (l.lower + l.upper);
    }
    sim.reset(q0, Eigen::VectorXd());
    kin.reset(q0, Eigen::VectorXd());
    // q̈_j(t) = ±A ω² cos(ω t) from rest: q_j = q0_j ± A (1 - cos ω t), swings of 0.2 rad at
    // 1 Hz for 1 s, inside every joint's range (no limit constraint).
    const double dt = 0.002, A = 0.1, w = 2 * M_PI;
    std::vector<double> a(static_cast<std::size_t>(n));
    double worst = 0;
    mimic_error err{};
    for (int s = 0; s < 500; ++s) {
      for (int j = 0; j < n; ++j)
        a[static_cast<std::size_t>(j)] = (j % 2 ? -1 : 1) * A * w * w * std::cos(w * s * dt);
      ASSERT_EQ(sim.apply(a.data(), n, dt, err), MIMIC_OK) << err.message;
      ASSERT_EQ(kin.apply(a.data(), n, dt, err), MIMIC_OK) << err.message;
      worst = std::max(worst, (joint_state(sim) - joint_state(kin)).cwiseAbs().maxCoeff());
    }
    std::printf("%s: largest joint difference from the kinematic integration %.3g rad\n", robot,
                worst);
    EXPECT_LT(worst, 1e-6) << robot;
  }
}

TEST(MujocoBackend, MujocosKinematicsOfTheShippedUrdfAgreeWithKdl) {
  const std::pair<const char*, std::vector<std::string>> robots[] = {
      {"wam", {"wam_tool", "wam_link_4"}},
      {"icub", {"r_hand", "l_hand", "chest"}},
      {"hoap3", {"r_hand", "l_hand", "r_elbow"}}};
  std::mt19937_64 rng(61);
  for (const auto& [robot, frames] : robots) {
    const auto description = mimic::kinematics::RobotDescription::from_file(urdf_path(robot));
    std::ifstream in(urdf_path(robot));
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::string> names;
    Eigen::VectorXd effort(static_cast<Eigen::Index>(description.joints().size()));
    for (const auto& j : description.joints()) names.push_back(j.name);
    effort.setConstant(1e9);
    mimic::arms::MujocoSimulation sim(text.str(), robot, names, frames, effort);
    for (std::size_t f = 0; f < frames.size(); ++f) {
      const auto chain = description.chain(description.root(), frames[f]);
      for (int k = 0; k < 20; ++k) {
        Eigen::VectorXd q(static_cast<Eigen::Index>(names.size()));
        for (Eigen::Index j = 0; j < q.size(); ++j) {
          const auto& l = description.joints()[static_cast<std::size_t>(j)].limits;
          q(j) = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
        }
        Eigen::VectorXd qc(chain.num_joints());
        for (int c = 0; c < chain.num_joints(); ++c)
          qc(c) = q(chain.joint_indices()[static_cast<std::size_t>(c)]);
        EXPECT_LT(
            (sim.frame_position(q, static_cast<int>(f)) - chain.forward(qc).translation()).norm(),
            1e-9)
            << robot << " " << frames[f];
      }
    }
  }
}
