// Fuzz target: a robot description (URDF, through urdfdom to a KDL tree), then the chain from
// the root to every frame and its forward kinematics at the joints' zero. A description that
// loads must hold its root among its frames and give a finite pose for every frame.
#include <Eigen/Core>

#include "core/kinematics/robot_description.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  mimic::fuzz::expect_only_mimic_errors([&] {
    const auto robot = mimic::kinematics::RobotDescription::from_xml(xml, "fuzz.urdf");
    MIMIC_FUZZ_ASSERT_TRUE(robot.has_frame(robot.root()), "the root is not among the frames");
    for (const std::string& frame : robot.frames()) {
      const auto chain = robot.chain(robot.root(), frame);
      const Eigen::Isometry3d pose = chain.forward(Eigen::VectorXd::Zero(chain.num_joints()));
      // A URDF may hold huge or non-finite origins only if the reader refuses them.
      MIMIC_FUZZ_ASSERT_TRUE(pose.matrix().allFinite(), "a frame's pose at zero is not finite");
    }
  });
  return 0;
}
