// Forward kinematics of the shipped robots (configs/robots/*.urdf) against the published DH
// tables, multiplied out here independently of the URDF files and of KDL.
#include <gtest/gtest.h>

#include <numbers>

#include "robot_test_support.hpp"

namespace {

using mimic::test::deg;
using mimic::test::DhRow;
constexpr double kPi = std::numbers::pi;

// Barrett WAM manual Table 5, d7 = 0.06 (the manual).
const std::vector<DhRow> kWam = {
    {0, 0, -kPi / 2, 0},     {0, 0, kPi / 2, 0},    {0.045, 0.55, -kPi / 2, 0},
    {-0.045, 0, kPi / 2, 0}, {0, 0.3, -kPi / 2, 0}, {0, 0, kPi / 2, 0},
    {0, 0.06, 0, 0}};

// iKin iCubArm v1, right and left (robot-parameters.md 1.2, 1.3).
const std::vector<DhRow> kIcubRight = {{0.032, 0, kPi / 2, 0},
                                       {0, -0.0055, kPi / 2, -kPi / 2},
                                       {-0.0233647, -0.1433, kPi / 2, deg(-105)},
                                       {0, -0.10774, kPi / 2, -kPi / 2},
                                       {0, 0, -kPi / 2, -kPi / 2},
                                       {-0.015, -0.15228, -kPi / 2, deg(-105)},
                                       {0.015, 0, kPi / 2, 0},
                                       {0, -0.1373, kPi / 2, -kPi / 2},
                                       {0, 0, kPi / 2, kPi / 2},
                                       {0.0625, 0.016, 0, kPi}};
const std::vector<DhRow> kIcubLeft = {{0.032, 0, kPi / 2, 0},
                                      {0, -0.0055, kPi / 2, -kPi / 2},
                                      {0.0233647, -0.1433, -kPi / 2, deg(105)},
                                      {0, 0.10774, -kPi / 2, kPi / 2},
                                      {0, 0, kPi / 2, -kPi / 2},
                                      {0.015, 0.15228, -kPi / 2, deg(75)},
                                      {-0.015, 0, kPi / 2, 0},
                                      {0, 0.1373, kPi / 2, -kPi / 2},
                                      {0, 0, kPi / 2, kPi / 2},
                                      {0.0625, -0.016, 0, 0}};

Eigen::Matrix4d icub_h0() {
  Eigen::Matrix4d H0;
  H0 << 0, -1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0, 0, 1;
  return H0;
}

Eigen::Matrix4d standard_chain(const Eigen::Matrix4d& base, const std::vector<DhRow>& rows,
                               const Eigen::VectorXd& q) {
  Eigen::Matrix4d T = base;
  for (std::size_t i = 0; i < rows.size(); ++i)
    T = T * mimic::test::standard_dh(rows[i], q(static_cast<Eigen::Index>(i)));
  return T;
}

// HOAP-3 manual Table 6.1-2 (modified DH): CHEST row, ARM_JOINT[0] (d = -0.111 right,
// +0.111 left), then the four arm joints, then ARM_LINK3 = 0.171 m along +y of frame 4.
Eigen::Matrix4d hoap3_chain(double side, const Eigen::VectorXd& q) {
  using mimic::test::modified_dh;
  Eigen::Matrix4d T =
      modified_dh({-0.035, 0.125, 0, 0}, 0) * modified_dh({0, side * 0.111, -kPi / 2, 0}, 0);
  const DhRow rows[] = {
      {0, 0, 0, 0}, {0, 0, kPi / 2, kPi / 2}, {0, 0.111, kPi / 2, kPi / 2}, {0, 0, kPi / 2, 0}};
  for (int i = 0; i < 4; ++i) T = T * modified_dh(rows[i], q(i));
  return T * mimic::test::trans(0, 0.171, 0);
}

void expect_pose(const Eigen::Isometry3d& got, const Eigen::Matrix4d& want, double tol,
                 const std::string& what) {
  EXPECT_LT((got.translation() - want.block<3, 1>(0, 3)).norm(), tol) << what;
  EXPECT_LT((got.linear() - want.block<3, 3>(0, 0)).norm(), tol) << what;
}

}  // namespace

TEST(ForwardKinematics, WamToolPlateIsAt091MetresStraightUpAtZero) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  ASSERT_EQ(chain.num_joints(), 7);
  const Eigen::Isometry3d T = chain.forward(Eigen::VectorXd::Zero(7));
  EXPECT_NEAR(T.translation().x(), 0.0, 1e-12);
  EXPECT_NEAR(T.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(T.translation().z(), 0.91, 1e-12);  // Barrett's manual, d7 = 0.06
}

TEST(ForwardKinematics, WamMatchesBarrettsDhTableAtRandomConfigurations) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  std::mt19937_64 rng(1);
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd q = mimic::test::random_q(chain, rng);
    expect_pose(chain.forward(q), standard_chain(Eigen::Matrix4d::Identity(), kWam, q), 1e-12,
                "configuration " + std::to_string(k));
  }
}

TEST(ForwardKinematics, IcubArmsMatchIkinsDhTablesAndShareTheTorso) {
  const auto& icub = mimic::test::robot("icub");
  const auto right = icub.chain("root_link", "r_hand");
  const auto left = icub.chain("root_link", "l_hand");
  ASSERT_EQ(right.num_joints(), 10);
  ASSERT_EQ(left.num_joints(), 10);
  EXPECT_EQ(icub.joints().size(), 17u);  // torso 3 + two arms of 7
  for (int j = 0; j < 3; ++j)            // the same torso joints of the robot's joint vector
    EXPECT_EQ(right.joint_indices()[static_cast<std::size_t>(j)],
              left.joint_indices()[static_cast<std::size_t>(j)]);
  EXPECT_NE(right.joint_indices()[3], left.joint_indices()[3]);
  std::mt19937_64 rng(2);
  for (int k = 0; k < 200; ++k) {
    const Eigen::VectorXd qr = mimic::test::random_q(right, rng);
    const Eigen::VectorXd ql = mimic::test::random_q(left, rng);
    expect_pose(right.forward(qr), standard_chain(icub_h0(), kIcubRight, qr), 1e-9,
                "right, configuration " + std::to_string(k));
    expect_pose(left.forward(ql), standard_chain(icub_h0(), kIcubLeft, ql), 1e-9,
                "left, configuration " + std::to_string(k));
  }
}

TEST(ForwardKinematics, Hoap3ArmsMatchTheManualsModifiedDhTable) {
  const auto& hoap3 = mimic::test::robot("hoap3");
  std::mt19937_64 rng(3);
  for (const auto& [tip, side] : {std::pair{"r_hand", -1.0}, std::pair{"l_hand", 1.0}}) {
    const auto chain = hoap3.chain("body", tip);
    ASSERT_EQ(chain.num_joints(), 4);
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = mimic::test::random_q(chain, rng);
      expect_pose(chain.forward(q), hoap3_chain(side, q), 1e-9,
                  std::string(tip) + ", configuration " + std::to_string(k));
    }
  }
  // At q = 0 both arms point horizontally forward (the manual's Fig. 6.1-3): the hand is 0.111
  // (upper arm) + 0.171 (forearm) in front of the shoulder at (-0.035, -+0.111, 0.125).
  const Eigen::Vector3d r =
      hoap3.chain("body", "r_hand").forward(Eigen::VectorXd::Zero(4)).translation();
  EXPECT_LT((r - Eigen::Vector3d(-0.035 + 0.111 + 0.171, -0.111, 0.125)).norm(), 1e-12)
      << r.transpose();
}

// An independent model: chili-epfl hoap3_description hoap3.urdf's right arm (the URDF form in
// robot-parameters.md 3.5), which the manual's reading reproduces to 2e-11 up to the elbow.
TEST(ForwardKinematics, Hoap3ElbowFrameMatchesAnIndependentUrdf) {
  const std::string chili = R"(<robot name="chili">
  <link name="CHEST"/><link name="R_SFE"/><link name="R_SAA"/><link name="R_SHR"/><link name="R_EB"/>
  <joint name="j1" type="revolute"><parent link="CHEST"/><child link="R_SFE"/>
    <origin xyz="-0.035 -0.111 0.125" rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="2.443460952792061" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="R_SFE"/><child link="R_SAA"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 -1.5707963267948966 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="0" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="R_SAA"/><child link="R_SHR"/>
    <origin xyz="0 -0.111 0" rpy="1.5707963267948966 -1.5707963267948966 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="R_SHR"/><child link="R_EB"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.007128639793479" upper="0" effort="1" velocity="1"/></joint>
</robot>)";
  const auto other = mimic::kinematics::RobotDescription::from_xml(chili, "chili-epfl hoap3.urdf")
                         .chain("CHEST", "R_EB");
  const auto ours = mimic::test::robot("hoap3").chain("body", "r_elbow");
  std::mt19937_64 rng(4);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = mimic::test::random_q(ours, rng);
    const Eigen::Isometry3d a = ours.forward(q), b = other.forward(q);
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-10) << k;
    EXPECT_LT((a.linear() - b.linear()).norm(), 1e-10) << k;
  }
}

TEST(ForwardKinematics, FramePosesEndAtTheTipAndStartAtTheBase) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  std::mt19937_64 rng(5);
  const Eigen::VectorXd q = mimic::test::random_q(chain, rng);
  const auto poses = chain.frame_poses(q);
  ASSERT_GE(poses.size(), 8u);
  EXPECT_LT((poses.front().translation()).norm(), 1e-15);
  EXPECT_LT((poses.back().translation() - chain.forward(q).translation()).norm(), 1e-12);
}
