// Demonstrations in robot terms (core/runtime/robot_terms.hpp) through the real arms: joint
// angles become the commanded frame's pose with the rate its Jacobian gives, a frame's path
// becomes joint angles whose forward kinematics retrace it, named columns are matched in any
// order, and data that do not fit the robot are refused naming the column, frame or sample.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/common/error.hpp"
#include "core/data/csv_loader.hpp"
#include "core/data/vite.hpp"
#include "core/kinematics/robot_description.hpp"
#include "core/math/orientation.hpp"
#include "core/runtime/robot_joints.hpp"
#include "core/runtime/robot_terms.hpp"
#include "core/signal/differentiation.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;

namespace {

using mimic::test::make_robot;

mimic::kinematics::KinematicChain wam_chain() {
  return mimic::kinematics::RobotDescription::from_file(std::string(MIMIC_SOURCE_DIR) +
                                                        "/configs/robots/wam.urdf")
      .chain("wam_base", "wam_tool");
}

/// Smooth joint motions of the WAM inside its limits: a 7-D demonstration set.
mimic::DemoSet wam_joint_demos(int demos = 2, int T = 120) {
  mimic::DemoSet set;
  set.source = "test";
  for (int m = 0; m < demos; ++m) {
    mimic::Demonstration d;
    d.t = Eigen::VectorXd::LinSpaced(T, 0.0, 1.2);
    d.position.resize(7, T);
    for (int k = 0; k < T; ++k) {
      const double s = 0.5 - 0.5 * std::cos(M_PI * d.t(k) / 1.2);  // 0 -> 1, at rest at both ends
      for (int j = 0; j < 7; ++j)
        d.position(j, k) = 0.3 * std::sin(0.7 * j + m) + (0.4 + 0.1 * j) * s * (j % 2 ? -1 : 1);
      d.position(3, k) += 1.5;  // the elbow bent, away from the stretched singularity
    }
    d.velocity = mimic::central_differences(d.position, d.t);
    d.label = "demo " + std::to_string(m + 1);
    set.demos.push_back(d);
  }
  return set;
}

mimic::DataSettings space(mimic::DataSettings::Space s, const std::string& name,
                          const std::string& frame = "") {
  mimic::DataSettings d;
  d.source = mimic::DataSettings::Source::csv;
  d.source_name = "csv";
  d.space = s;
  d.space_name = name;
  d.frame = frame;
  return d;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const mimic::Error& e) {
    return e.what();
  }
  return "";
}

const auto kJoint = mimic::DataSettings::Space::joint;
const auto kTask = mimic::DataSettings::Space::task;

}  // namespace

TEST(RobotTerms, JointAnglesBecomeTheCommandedFramesPoseWithItsJacobiansRate) {
  const auto chain = wam_chain();
  for (const bool orientation : {false, true}) {
    auto robot = make_robot(
        "wam", std::string("space = \"task\"\norientation = ") + (orientation ? "true" : "false"));
    const mimic::DemoSet joints = wam_joint_demos();
    const mimic::DemoSet task =
        mimic::in_robot_terms(joints, {}, space(kJoint, "joint"), robot, "[data]");
    ASSERT_EQ(task.dim(), orientation ? 6 : 3);
    for (std::size_t m = 0; m < task.size(); ++m) {
      const auto& d = task.demos[m];
      for (Eigen::Index k = 0; k < d.length(); k += 17) {
        const Eigen::Isometry3d T = chain.forward(joints.demos[m].position.col(k));
        EXPECT_LT((d.position.col(k).head<3>() - T.translation()).norm(), 1e-12);
        if (orientation) {
          EXPECT_LT((d.position.col(k).tail<3>() -
                     mimic::math::quaternion_vector(Eigen::Quaterniond(T.linear())))
                        .norm(),
                    1e-12);
        }
      }
      // ẏ = J q̇ is the rate of y itself: it matches y's own differences.
      const Eigen::MatrixXd rate = mimic::central_differences(d.position, d.t);
      for (Eigen::Index k = 1; k + 1 < d.length(); ++k)
        EXPECT_LT((rate.col(k) - d.velocity.col(k)).norm(), 2e-3 * (1 + d.velocity.col(k).norm()))
            << k;
    }
  }
}

TEST(RobotTerms, NamedJointColumnsAreMatchedInAnyOrderAndChecked) {
  auto robot = make_robot("wam");
  const auto joints = mimic::robot_joints(robot);
  ASSERT_TRUE(joints);
  const fs::path csv = fs::temp_directory_path() / "mimic_robot_terms_joints.csv";
  const mimic::DemoSet demos = wam_joint_demos(1, 20);
  // The columns in reverse order.
  {
    std::ofstream out(csv);
    out << "demo,t";
    for (int j = 6; j >= 0; --j) out << ',' << joints->joints[static_cast<std::size_t>(j)].name;
    out << '\n';
    out.precision(17);
    for (Eigen::Index k = 0; k < demos.demos[0].length(); ++k) {
      out << "1," << demos.demos[0].t(k);
      for (int j = 6; j >= 0; --j) out << ',' << demos.demos[0].position(j, k);
      out << '\n';
    }
  }
  mimic::NamedDemoSet named = mimic::load_named_csv(csv);
  const mimic::DemoSet back =
      mimic::in_robot_terms(named.set, named.columns, space(kJoint, "joint"), robot, "[data]");
  EXPECT_LT((back.demos[0].position - demos.demos[0].position).cwiseAbs().maxCoeff(), 1e-15);
  // A missing joint and an unknown column are named.
  auto columns = named.columns;
  columns[0] = "wrist_roll";
  const std::string m = error_of(
      [&] { mimic::in_robot_terms(named.set, columns, space(kJoint, "joint"), robot, "[data]"); });
  EXPECT_NE(m.find("missing: palm_yaw"), std::string::npos) << m;
  EXPECT_NE(m.find("wrist_roll"), std::string::npos) << m;
  fs::remove(csv);
}

TEST(RobotTerms, AFramesPathBecomesJointAnglesWhoseKinematicsRetraceIt) {
  const auto chain = wam_chain();
  for (const bool orientation : {false, true}) {
    // The path: the tool's poses along joint motions, in columns x,y,z(,qw,qx,qy,qz).
    const mimic::DemoSet joints = wam_joint_demos(2, 60);
    mimic::DemoSet poses = joints;
    for (auto& d : poses.demos) {
      Eigen::MatrixXd p(orientation ? 7 : 3, d.length());
      for (Eigen::Index k = 0; k < d.length(); ++k) {
        const Eigen::Isometry3d T = chain.forward(d.position.col(k));
        p.col(k).head<3>() = T.translation();
        if (orientation) {
          const Eigen::Quaterniond q(T.linear());
          p.col(k).tail<4>() << q.w(), q.x(), q.y(), q.z();
        }
      }
      d.position = p;
      d.velocity = mimic::central_differences(p, d.t);
    }
    const std::vector<std::string> columns =
        orientation ? std::vector<std::string>{"x", "y", "z", "qw", "qx", "qy", "qz"}
                    : std::vector<std::string>{"x", "y", "z"};
    auto robot = make_robot("wam");
    const mimic::DemoSet q =
        mimic::in_robot_terms(poses, columns, space(kTask, "task"), robot, "[data]");
    ASSERT_EQ(q.dim(), 7);
    for (std::size_t m = 0; m < q.size(); ++m) {
      const auto& d = q.demos[m];
      for (Eigen::Index k = 0; k < d.length(); ++k) {
        const Eigen::Isometry3d T = chain.forward(d.position.col(k));
        EXPECT_LT((T.translation() - poses.demos[m].position.col(k).head<3>()).norm(), 1e-6);
        if (orientation) {
          const Eigen::Vector4d w = poses.demos[m].position.col(k).tail<4>();
          const Eigen::Quaterniond want(w(0), w(1), w(2), w(3));
          EXPECT_LT(Eigen::Quaterniond(T.linear()).angularDistance(want), 1e-5);
        }
        // Each sample from the previous one's solution: the joints move continuously.
        if (k > 0) {
          EXPECT_LT((d.position.col(k) - d.position.col(k - 1)).cwiseAbs().maxCoeff(), 0.2) << k;
        }
      }
    }
  }
}

TEST(RobotTerms, DataThatDoNotFitTheRobotAreRefusedNamingWhy) {
  const mimic::DemoSet joints = wam_joint_demos(1, 10);
  // Task data for a robot commanding another frame, or orientation without it.
  auto elbow = make_robot("wam", "space = \"task\"\nframe = \"wam_link_4\"");
  mimic::DemoSet xyz = joints;  // the tool's path
  const auto chain = wam_chain();
  for (auto& d : xyz.demos) {
    Eigen::MatrixXd p(3, d.length());
    for (Eigen::Index k = 0; k < d.length(); ++k)
      p.col(k) = chain.forward(d.position.col(k)).translation();
    d.position = p;
    d.velocity = mimic::central_differences(p, d.t);
  }
  std::string m = error_of([&] {
    mimic::in_robot_terms(xyz, {"x", "y", "z"}, space(kTask, "task", "wam_tool"), elbow, "[data]");
  });
  EXPECT_NE(m.find("hold frame 'wam_tool' but robot 'wam' commands frame 'wam_link_4'"),
            std::string::npos)
      << m;
  auto posed = make_robot("wam", "space = \"task\"\norientation = true");
  m = error_of([&] {
    mimic::in_robot_terms(xyz, {"x", "y", "z"}, space(kTask, "task"), posed, "[data]");
  });
  EXPECT_NE(m.find("x,y,z,qw,qx,qy,qz"), std::string::npos) << m;
  m = error_of([&] {
    mimic::in_robot_terms(xyz, {"x", "y", "z"}, space(kTask, "task", "nose"), posed, "[data]");
  });
  EXPECT_NE(m.find("frame = \"nose\": robot 'wam' has no such frame"), std::string::npos) << m;
  // A point out of reach is named with its sample and the residual.
  mimic::DemoSet far = xyz;
  far.demos[0].position.col(4) << 3.0, 0.0, 0.5;
  auto wam = make_robot("wam");
  m = error_of([&] {
    mimic::in_robot_terms(far, {"x", "y", "z"}, space(kTask, "task"), wam, "[data]");
  });
  EXPECT_NE(m.find("demo 1, sample 5: frame 'wam_tool' of robot 'wam' cannot reach it"),
            std::string::npos)
      << m;
  // Joint data of the wrong size; a robot without joints.
  m = error_of([&] { mimic::in_robot_terms(xyz, {}, space(kJoint, "joint"), wam, "[data]"); });
  EXPECT_NE(m.find("D = 3 but robot 'wam' has 7 joints"), std::string::npos) << m;
  auto point = make_robot("point_mass");
  m = error_of([&] { mimic::in_robot_terms(xyz, {}, space(kTask, "task"), point, "[data]"); });
  EXPECT_NE(m.find("needs a robot with joints and frames"), std::string::npos) << m;
}

// Checks along the whole path, not only at the start: joint data within the joints' limits, a
// task path the frame can follow (in task space too), one IK solution from sample to sample, an
// orientation that stays clear of the three-component quaternion's fold, and columns and
// quaternions that say what is wrong.
TEST(RobotTerms, EverySampleIsCheckedAgainstTheRobot) {
  const auto chain = wam_chain();
  auto wam = make_robot("wam");
  auto wam_task = make_robot("wam", "space = \"task\"");
  auto wam_pose = make_robot("wam", "space = \"task\"\norientation = true");
  const mimic::DemoSet joints = wam_joint_demos(1, 40);
  // A joint past its stop (the elbow's upper limit is 3.1 rad) at sample 7.
  mimic::DemoSet past = joints;
  past.demos[0].position(3, 6) = 3.5;
  std::string m = error_of(
      [&] { mimic::in_robot_terms(past, {}, space(kJoint, "joint"), wam_task, "[data]"); });
  EXPECT_NE(m.find("demo 1, sample 7: joint 'elbow' at 3.500000 rad, outside its limits"),
            std::string::npos)
      << m;
  // The tool's path, with one sample 0.8 m off: refused in task space as in joint space.
  mimic::DemoSet path = joints;
  for (auto& d : path.demos) {
    Eigen::MatrixXd p(3, d.length());
    for (Eigen::Index k = 0; k < d.length(); ++k)
      p.col(k) = chain.forward(d.position.col(k)).translation();
    d.position = p;
  }
  path.demos[0].position(0, 20) += 0.8;
  for (auto* robot : {&wam, &wam_task}) {
    m = error_of([&] {
      mimic::in_robot_terms(path, {"x", "y", "z"}, space(kTask, "task"), *robot, "[data]");
    });
    EXPECT_NE(m.find("demo 1, sample 21: frame 'wam_tool' of robot 'wam' cannot reach it"),
              std::string::npos)
        << m;
  }
  // The palm turning through 180° from the base frame's orientation: v flips to -v there.
  mimic::DemoSet turn = joints;
  for (auto& d : turn.demos)
    for (Eigen::Index k = 0; k < d.length(); ++k) {
      d.position.col(k) << 0.3, 0.5, 0.0, 1.4, 0.0, -0.9,
          -2.95 + 5.9 * static_cast<double>(k) / static_cast<double>(d.length() - 1);
      d.velocity.col(k).setZero();
    }
  m = error_of(
      [&] { mimic::in_robot_terms(turn, {}, space(kJoint, "joint"), wam_pose, "[data]"); });
  EXPECT_NE(m.find("passes 180° from the base frame's"), std::string::npos) << m;
  // A quaternion without qz; a quaternion of norm 1.9.
  mimic::DemoSet poses = path;
  poses.demos[0].position(0, 20) -= 0.8;
  for (auto& d : poses.demos) {
    Eigen::MatrixXd p(7, d.length());
    p.topRows(3) = d.position;
    p.bottomRows(4).setZero();
    p.row(3).setOnes();
    d.position = p;
  }
  m = error_of([&] {
    mimic::in_robot_terms(poses, {"x", "y", "z", "qw", "qx", "qy", "qz"}, space(kTask, "task"),
                          wam_pose, "[data]");
  });
  EXPECT_EQ(m.find("no unit quaternion"), std::string::npos) << m;  // (1, 0, 0, 0) is fine
  mimic::DemoSet six = poses;
  for (auto& d : six.demos) d.position.conservativeResize(6, Eigen::NoChange);
  m = error_of([&] {
    mimic::in_robot_terms(six, {"x", "y", "z", "qw", "qx", "qy"}, space(kTask, "task"), wam_pose,
                          "[data]");
  });
  EXPECT_NE(m.find("missing: qz"), std::string::npos) << m;
  poses.demos[0].position(3, 9) = 1.9;
  m = error_of([&] {
    mimic::in_robot_terms(poses, {"x", "y", "z", "qw", "qx", "qy", "qz"}, space(kTask, "task"),
                          wam_pose, "[data]");
  });
  EXPECT_NE(m.find("demo 1, sample 10: qw,qx,qy,qz is no unit quaternion (its norm is 1.9"),
            std::string::npos)
      << m;
}

// A hand path the HOAP-3's four-joint arm follows only by switching IK solutions (VITE data of
// seed 1 with noise 0.3 in a box at the edge of its reach, found by an attack on the build):
// refused at the sample where a joint would jump, naming it, rather than learned with a jump
// of 300 rad/s in it.
TEST(RobotTerms, AnInverseKinematicsJumpIsRefusedNamingTheSampleAndJoint) {
  mimic::ViteOptions o;
  o.dims = 3;
  o.seed = 1;
  o.noise = 0.3;
  o.dt = 0.006;
  mimic::DemoSet set = mimic::generate_vite(o);
  const Eigen::Vector3d lower(0.11, -0.28, 0.10), size(0.06, 0.06, 0.06);
  for (auto& d : set.demos) d.position = (size.asDiagonal() * d.position).colwise() + lower;
  auto hoap3 = make_robot("hoap3");
  const std::string m =
      error_of([&] { mimic::in_robot_terms(set, {}, space(kTask, "task"), hoap3, "[data]"); });
  EXPECT_NE(m.find("the inverse kinematics of frame 'r_hand' jumps to another solution there"),
            std::string::npos)
      << m;
  EXPECT_NE(m.find("demo 2, sample 62"), std::string::npos) << m;
}
