// Reading URDF: the shipped descriptions, and bad files giving one clear error that names the
// file and what is wrong.
#include "core/kinematics/robot_description.hpp"

#include <gtest/gtest.h>

#include <string>

#include "robot_test_support.hpp"

using mimic::kinematics::RobotDescription;

namespace {

std::string error_of(const std::string& xml) {
  try {
    RobotDescription::from_xml(xml, "bad.urdf");
  } catch (const mimic::Error& e) {
    return e.what();
  }
  return "";
}

const char* kTwoLinks = R"(<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
  <limit lower="-1" upper="1" effort="1" velocity="2"/></joint></robot>)";

}  // namespace

TEST(RobotDescription, ShippedRobotsHaveTheirJointsFramesAndLimits) {
  const auto& wam = mimic::test::robot("wam");
  EXPECT_EQ(wam.name(), "wam");
  EXPECT_EQ(wam.root(), "wam_base");
  ASSERT_EQ(wam.joints().size(), 7u);
  EXPECT_EQ(wam.joints()[3].name, "elbow");
  EXPECT_DOUBLE_EQ(wam.joints()[3].limits.lower, -0.9);  // Barrett's Table 6
  EXPECT_DOUBLE_EQ(wam.joints()[3].limits.upper, 3.1);
  EXPECT_DOUBLE_EQ(wam.joints()[0].limits.effort, 60);
  EXPECT_TRUE(wam.has_frame("wam_tool"));
  const auto& icub = mimic::test::robot("icub");
  EXPECT_EQ(icub.joints().size(), 17u);
  EXPECT_TRUE(icub.has_frame("r_hand") && icub.has_frame("l_hand"));
  EXPECT_NEAR(icub.joints()[0].limits.upper, mimic::test::deg(84), 1e-15);  // torso_pitch
  const auto& hoap3 = mimic::test::robot("hoap3");
  EXPECT_EQ(hoap3.joints().size(), 8u);
  EXPECT_TRUE(hoap3.has_frame("r_hand") && hoap3.has_frame("l_hand"));
}

TEST(RobotDescription, AMissingFileNamesIt) {
  try {
    RobotDescription::from_file("/nonexistent/robot.urdf");
    FAIL() << "no error";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
    EXPECT_EQ(e.kind(), mimic::ErrorKind::io);
  }
}

// A device (or a FIFO) is not read as a URDF, and the message says what it is, not "no such".
TEST(RobotDescription, ADeviceIsNotReadAsAURDF) {
  try {
    RobotDescription::from_file("/dev/zero");
    FAIL() << "no error";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a regular file"), std::string::npos)
        << e.what();
  }
}

TEST(RobotDescription, BrokenFilesGiveTheParsersReasonWithTheFileName) {
  // Not XML at all.
  EXPECT_NE(error_of("this is not xml").find("bad.urdf"), std::string::npos);
  // A joint whose child link does not exist.
  const std::string missing_child = error_of(R"(<robot name="r"><link name="a"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="nowhere"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)");
  EXPECT_NE(missing_child.find("bad.urdf"), std::string::npos) << missing_child;
  EXPECT_NE(missing_child.find("nowhere"), std::string::npos) << missing_child;
  // A joint without a type.
  const std::string no_type = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="elbow"><parent link="a"/><child link="b"/></joint></robot>)");
  EXPECT_NE(no_type.find("elbow"), std::string::npos) << no_type;
  // A revolute joint without limits.
  const std::string no_limit = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/></joint></robot>)");
  EXPECT_NE(no_limit.find("elbow"), std::string::npos) << no_limit;
  // Limits upside down.
  const std::string inverted = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="1" upper="-1" effort="1" velocity="1"/></joint></robot>)");
  EXPECT_NE(inverted.find("elbow"), std::string::npos) << inverted;
  EXPECT_NE(inverted.find("above upper"), std::string::npos) << inverted;
  // A revolute joint without an axis, an absurd origin, a negative velocity limit.
  const std::string no_axis = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 0"/>
    <limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)");
  EXPECT_NE(no_axis.find("no axis"), std::string::npos) << no_axis;
  const std::string far = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
    <origin xyz="1e308 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>)");
  EXPECT_NE(far.find("1e6 m"), std::string::npos) << far;
  const std::string slow = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="elbow" type="revolute"><parent link="a"/><child link="b"/>
    <limit lower="0" upper="1" effort="1" velocity="-3"/></joint></robot>)");
  EXPECT_NE(slow.find(">= 0"), std::string::npos) << slow;
  // A floating joint.
  const std::string floating = error_of(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)");
  EXPECT_NE(floating.find("free"), std::string::npos) << floating;
  EXPECT_NE(floating.find("floating"), std::string::npos) << floating;
}

TEST(RobotDescription, AnUnknownFrameOrAChainUpTheTreeIsNamed) {
  const auto robot = RobotDescription::from_xml(kTwoLinks, "two.urdf");
  ASSERT_EQ(robot.joints().size(), 1u);
  EXPECT_DOUBLE_EQ(robot.joints()[0].limits.velocity, 2.0);
  try {
    robot.chain("a", "hand");
    FAIL() << "no error";
  } catch (const mimic::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("two.urdf"), std::string::npos) << m;
    EXPECT_NE(m.find("'hand'"), std::string::npos) << m;
    EXPECT_NE(m.find("frames: a, b"), std::string::npos) << m;
  }
  EXPECT_THROW(robot.chain("b", "a"), mimic::Error);  // up the tree
  EXPECT_EQ(robot.chain("a", "b").num_joints(), 1);
  EXPECT_EQ(robot.chain("a", "a").num_joints(), 0);
}

TEST(RobotDescription, AWrongSizedJointVectorIsAnError) {
  const auto chain = mimic::test::robot("wam").chain("wam_base", "wam_tool");
  EXPECT_THROW(chain.forward(Eigen::VectorXd::Zero(6)), mimic::Error);
}
