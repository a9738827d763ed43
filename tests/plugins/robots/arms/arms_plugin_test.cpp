// The robot arms icub, wam and hoap3 (kinematic backend), loaded through the loader: joint-space
// integration and clamps, task-space control through damped least squares, the
// mimic.robot.kinematics/1 extension against core/kinematics, and clear errors.
#include <gtest/gtest.h>

#include <random>

#include "allocation_counter.hpp"
#include "core/common/error.hpp"
#include "core/kinematics/robot_description.hpp"
#include "core/math/orientation.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/robot_joints.hpp"
#include "log_capture.hpp"
#include "plugins.hpp"

namespace {

using mimic::test::make_robot;

struct Buffer {
  double x[32], v[32];
  mimic_state_buffer b{sizeof(mimic_state_buffer), 32, 0, x, v, 0};
};

Eigen::VectorXd state(mimic::RobotHandle& r, bool velocity = false) {
  Buffer s;
  mimic_error err{};
  EXPECT_EQ(r.read_state(s.b, err), MIMIC_OK) << err.message;
  Eigen::VectorXd out(s.b.dim);
  for (int k = 0; k < s.b.dim; ++k) out(k) = velocity ? s.v[k] : s.x[k];
  return out;
}

const mimic_robot_kinematics* kinematics_of(mimic::RobotHandle& r) {
  return static_cast<const mimic_robot_kinematics*>(r.extension(MIMIC_EXT_ROBOT_KINEMATICS));
}

std::string error_of(const std::string& id, const std::string& config) {
  try {
    make_robot(id, config);
  } catch (const mimic::Error& e) {
    return e.what();
  }
  return "";
}

mimic::kinematics::RobotDescription description(const std::string& robot) {
  return mimic::kinematics::RobotDescription::from_file(std::string(MIMIC_SOURCE_DIR) +
                                                        "/configs/robots/" + robot + ".urdf");
}

}  // namespace

TEST(Arms, TheThreeRobotsLoadWithTheirJointsAndOfferKinematics) {
  for (const auto& [id, dof] :
       {std::pair{"icub", 17}, std::pair{"wam", 7}, std::pair{"hoap3", 8}}) {
    auto r = make_robot(id);
    EXPECT_TRUE(r.capabilities().provides & MIMIC_CAP_KINEMATICS) << id;
    EXPECT_EQ(r.info().dof, dof) << id;
    EXPECT_EQ(r.info().dim, dof) << id;  // joint space by default
    const auto* k = kinematics_of(r);
    ASSERT_NE(k, nullptr) << id;
    void* self = const_cast<void*>(r.instance());
    EXPECT_EQ(k->num_joints(self), dof);
    EXPECT_GE(k->num_frames(self), 2);
    EXPECT_EQ(k->command_modes(self),
              MIMIC_COMMAND_JOINT_ACCELERATION | MIMIC_COMMAND_TASK_ACCELERATION);
  }
}

TEST(Arms, JointSpaceIntegratesBySemiImplicitEulerAndClampsToTheLimits) {
  auto r = make_robot("wam");
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7);
  q0(3) = 1.0;  // the elbow, bent
  r.reset(q0, Eigen::VectorXd());
  double a[7] = {1, 0, 0, 0, 0, 0, 0};
  mimic_error err{};
  ASSERT_EQ(r.apply(a, 7, 0.01, err), MIMIC_OK) << err.message;
  EXPECT_DOUBLE_EQ(state(r, true)(0), 0.01);
  EXPECT_DOUBLE_EQ(state(r)(0), 0.01 * 0.01);  // the position uses the new velocity
  // A huge command: the velocity stops at the URDF's limit (3 rad/s), the position at the
  // elbow's upper stop (3.1 rad, Barrett's Table 6), with no velocity pushing outward.
  double big[7] = {0, 0, 0, 1e4, 0, 0, 0};
  for (int s = 0; s < 200; ++s) ASSERT_EQ(r.apply(big, 7, 0.01, err), MIMIC_OK);
  EXPECT_DOUBLE_EQ(state(r)(3), 3.1);
  EXPECT_DOUBLE_EQ(state(r, true)(3), 0.0);
  // Every clamped step is counted, per joint, as the host reads them (clamp_counts): the
  // command asks the elbow for more than 3 rad/s in each of the 200 steps; at 3 rad/s it
  // covers the 2.1 rad to its stop in 70 steps and is held there for the other 130; no other
  // joint was clamped.
  const auto clamps = mimic::robot_clamps(r);
  ASSERT_TRUE(clamps);
  EXPECT_EQ(clamps->velocity[3], 200);
  EXPECT_NEAR(static_cast<double>(clamps->position[3]), 130.0, 1.0);
  for (int j = 0; j < 7; ++j) {
    if (j == 3) continue;
    EXPECT_EQ(clamps->position[j] + clamps->velocity[j] + clamps->effort[j], 0) << j;
  }
  const auto joints = mimic::robot_joints(r);
  const std::string line = mimic::describe_clamps(*clamps, *joints);
  EXPECT_NE(line.find("elbow held at a position limit"), std::string::npos) << line;
  EXPECT_NE(line.find("elbow held at its velocity limit"), std::string::npos) << line;
  r.reset(q0, Eigen::VectorXd());  // a new reproduction counts from 0
  EXPECT_FALSE(mimic::robot_clamps(r)->any());
}

// At velocity level (ẏ + ÿ Δt resolved at the step's end) and at acceleration level
// (q̈ = J#(ẍ - J̇ q̇) + null space), the hand follows the commanded acceleration.
TEST(Arms, TaskSpaceFollowsACommandedMotionOfTheHand) {
  for (const char* resolution : {"velocity", "acceleration"})
    for (const auto& [id, frame] : {std::pair{"wam", "wam_tool"}, std::pair{"icub", "r_hand"},
                                    std::pair{"hoap3", "r_hand"}}) {
      SCOPED_TRACE(resolution);
      auto r = make_robot(id, std::string("space = \"task\"\nresolution = \"") + resolution + "\"");
      ASSERT_EQ(r.info().dim, 3) << id;
      // Start where the rest posture puts the hand, then accelerate it along x for 0.1 s and
      // brake for 0.1 s: it moves by a t² = 1 cm and stops.
      const auto* k = kinematics_of(r);
      void* self = const_cast<void*>(r.instance());
      mimic_pose pose{};
      pose.struct_size = sizeof pose;
      mimic_error err{};
      Eigen::VectorXd rest(k->num_joints(self));
      for (int j = 0; j < rest.size(); ++j) {
        mimic_joint jt{};
        jt.struct_size = sizeof jt;
        ASSERT_EQ(k->joint(self, j, &jt, &err), MIMIC_OK);
        rest(j) = 0.5 * (jt.position_min + jt.position_max);
      }
      ASSERT_EQ(k->forward_kinematics(self, rest.data(), static_cast<int32_t>(rest.size()), 0,
                                      &pose, &err),
                MIMIC_OK);
      const Eigen::Vector3d p0(pose.position[0], pose.position[1], pose.position[2]);
      r.reset(p0, Eigen::VectorXd());
      EXPECT_LT((state(r) - p0).norm(), 1e-6) << id;
      const double dt = 0.001;
      for (int s = 0; s < 200; ++s) {
        const double a[3] = {s < 100 ? 1.0 : -1.0, 0, 0};
        ASSERT_EQ(r.apply(a, 3, dt, err), MIMIC_OK) << err.message;
      }
      const Eigen::Vector3d moved = state(r) - p0;
      EXPECT_NEAR(moved.x(), 0.01, 5e-4) << id << " " << frame << ": " << moved.transpose();
      EXPECT_LT(std::abs(moved.y()) + std::abs(moved.z()), 5e-4) << id << ": " << moved.transpose();
      EXPECT_LT(state(r, true).norm(), 0.01) << id;
    }
}

TEST(Arms, TaskSpaceWithOrientationHoldsAPoseAndTurnsOnCommand) {
  for (const char* resolution : {"velocity", "acceleration"}) {
    SCOPED_TRACE(resolution);
    auto r =
        make_robot("wam", std::string("space = \"task\"\norientation = true\nresolution = \"") +
                              resolution + "\"");
    ASSERT_EQ(r.info().dim, 6);
    auto chain = description("wam").chain("wam_base", "wam_tool");
    Eigen::VectorXd q(7);
    q << 0.3, 0.5, -0.2, 1.2, 0.1, 0.4, -0.3;
    const Eigen::Isometry3d T = chain.forward(q);
    Eigen::VectorXd start(6);
    start << T.translation(), mimic::math::quaternion_vector(Eigen::Quaterniond(T.linear()));
    r.reset(start, Eigen::VectorXd());
    EXPECT_LT((state(r) - start).norm(), 1e-5);
    mimic_error err{};
    const double zero[6] = {0, 0, 0, 0, 0, 0};
    for (int s = 0; s < 100; ++s) ASSERT_EQ(r.apply(zero, 6, 0.001, err), MIMIC_OK);
    EXPECT_LT((state(r) - start).norm(), 1e-6);  // at rest, it stays (the null space moves alone)
    // A rate of the quaternion's z component, at constant position.
    const double turn[6] = {0, 0, 0, 0, 0, 1.0};
    for (int s = 0; s < 100; ++s) ASSERT_EQ(r.apply(turn, 6, 0.001, err), MIMIC_OK);
    const Eigen::VectorXd moved = state(r) - start;
    EXPECT_NEAR(moved(5), 0.5 * 1.0 * 0.1 * 0.1, 5e-4) << moved.transpose();
    EXPECT_LT(moved.head<5>().norm(), 5e-4) << moved.transpose();
  }
}

TEST(Arms, KinematicsExtensionAgreesWithTheUrdfAndSolvesIk) {
  auto r = make_robot("icub");
  const auto* k = kinematics_of(r);
  void* self = const_cast<void*>(r.instance());
  const auto icub = description("icub");
  const auto right = icub.chain("root_link", "r_hand");
  std::mt19937_64 rng(51);
  mimic_error err{};
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(17);
    for (int j = 0; j < 17; ++j) {
      const auto& l = icub.joints()[static_cast<std::size_t>(j)].limits;
      q(j) = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    Eigen::VectorXd qr(10);
    for (int c = 0; c < 10; ++c) qr(c) = q(right.joint_indices()[static_cast<std::size_t>(c)]);
    mimic_pose pose{};
    pose.struct_size = sizeof pose;
    ASSERT_STREQ(k->frame_name(self, 0), "r_hand");
    ASSERT_EQ(k->forward_kinematics(self, q.data(), 17, 0, &pose, &err), MIMIC_OK);
    const Eigen::Isometry3d T = right.forward(qr);
    EXPECT_LT(
        (Eigen::Vector3d(pose.position[0], pose.position[1], pose.position[2]) - T.translation())
            .norm(),
        1e-12);
    Eigen::Matrix<double, 6, 17> J;
    ASSERT_EQ(k->jacobian(self, q.data(), 17, 0, J.data(), 6, 17, &err), MIMIC_OK);
    const auto Jr = right.jacobian(qr);
    for (int c = 0; c < 10; ++c)
      EXPECT_LT((J.col(right.joint_indices()[static_cast<std::size_t>(c)]) - Jr.col(c)).norm(),
                1e-12);
    for (int j = 0; j < 17; ++j)  // the left arm's joints do not move the right hand
      if (icub.joints()[static_cast<std::size_t>(j)].name.rfind("l_", 0) == 0) {
        EXPECT_EQ(J.col(j).norm(), 0.0) << icub.joints()[static_cast<std::size_t>(j)].name;
      }
    // IK back to the pose (position and orientation), from the middle of the limits.
    Eigen::VectorXd seed = Eigen::VectorXd::Zero(17), solved(17);
    for (int j = 0; j < 17; ++j) {
      const auto& l = icub.joints()[static_cast<std::size_t>(j)].limits;
      seed(j) = 0.5 * (l.lower + l.upper);
    }
    mimic_ik_result result{};
    result.struct_size = sizeof result;
    ASSERT_EQ(k->inverse_kinematics(self, 0, &pose, seed.data(), solved.data(), 17, &result, &err),
              MIMIC_OK)
        << err.message;
    EXPECT_EQ(result.status, MIMIC_IK_CONVERGED) << trial << ": " << result.position_residual;
    EXPECT_LT(result.position_residual, 1e-6);
  }
  // Out of reach: 3 m in front. The status says so and the residual is the distance left.
  mimic_pose far{};
  far.struct_size = sizeof far;
  far.position[0] = -3.0;  // x points backward at the iCub's root: -x is in front
  Eigen::VectorXd seed = Eigen::VectorXd::Zero(17), solved(17);
  mimic_ik_result result{};
  result.struct_size = sizeof result;
  ASSERT_EQ(k->inverse_kinematics(self, 0, &far, seed.data(), solved.data(), 17, &result, &err),
            MIMIC_OK);
  EXPECT_NE(result.status, MIMIC_IK_CONVERGED);
  EXPECT_GT(result.position_residual, 2.0);
}

// In both backends: MuJoCo's mj_inverse and mj_step work in the arena mj_makeData allocated.
// ABI 2.1's tree and mode, read as the host reads them: every joint has a frame, each frame
// hangs from a frame nearer the base with no cycle, a frame keeps its distance from its parent
// in every posture (they are one rigid link), and the mode follows robot.space and robot.frame.
TEST(Arms, FramesFormTheKinematicTreeAndTheModeIsReported) {
  std::mt19937 rng(5);
  for (const auto& id : {"icub", "wam", "hoap3"}) {
    auto r = make_robot(id);
    const auto joints = mimic::robot_joints(r);
    ASSERT_TRUE(joints && joints->has_tree) << id;
    ASSERT_TRUE(joints->task_space.has_value());
    EXPECT_FALSE(*joints->task_space);
    EXPECT_GE(static_cast<int>(joints->frames.size()), joints->dof()) << id;
    const mimic::RobotKinematicsView view(r);
    std::vector<Eigen::VectorXd> postures;
    for (int k = 0; k < 5; ++k) {
      Eigen::VectorXd q(joints->dof());
      for (int j = 0; j < q.size(); ++j) {
        const auto& J = joints->joints[static_cast<std::size_t>(j)];
        q(j) = std::uniform_real_distribution<double>(J.position_min, J.position_max)(rng);
      }
      postures.push_back(q);
    }
    for (std::size_t f = 0; f < joints->frames.size(); ++f) {
      int up = static_cast<int>(f), steps = 0;
      while (up >= 0 && steps <= static_cast<int>(joints->frames.size()))
        up = joints->frames[static_cast<std::size_t>(up)].parent, ++steps;
      EXPECT_EQ(up, -1) << id << " frame " << joints->frames[f].name << " never reaches the base";
      const int parent = joints->frames[f].parent;
      auto distance = [&](const Eigen::VectorXd& q) {
        const Eigen::Vector3d p = view.position(q, static_cast<int>(f));
        return parent < 0 ? p.norm() : (p - view.position(q, parent)).norm();
      };
      for (const auto& q : postures)
        EXPECT_NEAR(distance(q), distance(postures.front()), 1e-9)
            << id << " " << joints->frames[f].name;
    }
  }
  // The WAM's tool hangs from its seven joints' frames in turn (and the elbow's DH frame).
  auto wam = make_robot("wam", "space = \"task\"\nframe = \"wam_link_4\"");
  const auto joints = mimic::robot_joints(wam);
  ASSERT_TRUE(joints && joints->task_space && *joints->task_space);
  EXPECT_EQ(joints->frames[static_cast<std::size_t>(joints->task_frame)].name, "wam_link_4");
  int depth = 0;
  for (int f = joints->frame_index("wam_tool"); f >= 0;
       f = joints->frames[static_cast<std::size_t>(f)].parent)
    ++depth;
  EXPECT_EQ(depth, 9);  // the tool, the 7 joints and the DH frame 4 between elbow and wrist
}

TEST(Arms, ApplyAndTheRealTimeKinematicsAllocateNothing) {
  if (!mimic::test::allocation_counting_available())
    GTEST_SKIP() << "allocation counting is off in sanitizer builds";
  for (const std::string config :
       {"", "space = \"task\"", "space = \"task\"\norientation = true",
        "space = \"task\"\norientation = true\nresolution = \"acceleration\"",
        "space = \"task\"\nnull_space = \"joint_limits\"", "backend = \"mujoco\"",
        "backend = \"mujoco\"\nspace = \"task\""}) {
    auto r = make_robot("wam", config);
    const int dim = r.info().dim;
    Eigen::VectorXd start(dim);
    if (dim == 7)
      start.setConstant(0.2);
    else
      start.head<3>() = Eigen::Vector3d(0.3, 0.2, 0.6);
    if (dim == 6) start.tail<3>() = Eigen::Vector3d(0.1, 0.2, 0.0);
    ASSERT_NO_THROW(r.reset(start, Eigen::VectorXd())) << config;
    const auto* k = kinematics_of(r);
    void* self = const_cast<void*>(r.instance());
    std::vector<double> a(static_cast<std::size_t>(dim), 0.1), q(7), qd(7), J(42), twist(6);
    mimic_error err{};
    mimic_pose pose{};
    pose.struct_size = sizeof pose;
    Buffer s;
    r.apply(a.data(), dim, 0.001, err);  // warm up
    mimic::test::AllocationCounter counter;
    for (int step = 0; step < 100; ++step) {
      r.apply(a.data(), dim, 0.001, err);
      r.read_state(s.b, err);
      k->joint_state(self, q.data(), qd.data(), 7, &err);
      k->forward_kinematics(self, q.data(), 7, 0, &pose, &err);
      k->jacobian(self, q.data(), 7, 0, J.data(), 6, 7, &err);
      k->task_state(self, 0, &pose, twist.data(), &err);
    }
    EXPECT_EQ(counter.count(), 0) << config;
  }
}

TEST(Arms, BadConfigurationsAndStartsAreClearErrors) {
  const std::string frame = error_of("wam", "space = \"task\"\nframe = \"nose\"");
  EXPECT_NE(frame.find("nose"), std::string::npos) << frame;
  EXPECT_NE(frame.find("wam_tool"), std::string::npos) << frame;  // lists the frames there are
  const std::string file = error_of("icub", "urdf = \"/nonexistent/robot.urdf\"");
  EXPECT_NE(file.find("/nonexistent/robot.urdf"), std::string::npos) << file;
  const std::string rest = error_of("hoap3", "rest_posture = [0.0, 0.0]");
  EXPECT_NE(rest.find("8 joints"), std::string::npos) << rest;
  EXPECT_NE(error_of("wam", "backend = \"gazebo\"").find("backend"), std::string::npos);
  const std::string outside = error_of("wam", "rest_posture = [0, 0, 0, 5.0, 0, 0, 0]");
  EXPECT_NE(outside.find("'elbow' outside its limits"), std::string::npos) << outside;
  const std::string base = error_of("wam", "space = \"task\"\nframe = \"wam_base\"");
  EXPECT_NE(base.find("no joint moves it"), std::string::npos) << base;

  auto joint = make_robot("wam");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  q(3) = 4.0;  // beyond the elbow's stop
  try {
    joint.reset(q, Eigen::VectorXd());
    FAIL() << "no error";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'elbow'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(joint.reset(Eigen::VectorXd::Zero(3), Eigen::VectorXd()), mimic::Error);

  auto task = make_robot("hoap3", "space = \"task\"");
  try {
    task.reset(Eigen::Vector3d(2.0, 0.0, 0.0), Eigen::VectorXd());  // 2 m from a 28 cm arm
    FAIL() << "no error";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot reach"), std::string::npos) << e.what();
  }
}
