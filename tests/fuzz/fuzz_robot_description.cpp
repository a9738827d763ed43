// Fuzz target: a robot description (URDF, through urdfdom to a KDL tree), then the chain from
// the root to every frame and its forward kinematics at the joints' zero.
#include <Eigen/Core>

#include "core/kinematics/robot_description.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  mimic::fuzz::expect_only_mimic_errors([&] {
    const auto robot = mimic::kinematics::RobotDescription::from_xml(xml, "fuzz.urdf");
    for (const std::string& frame : robot.frames()) {
      const auto chain = robot.chain(robot.root(), frame);
      (void)chain.forward(Eigen::VectorXd::Zero(chain.num_joints()));
    }
  });
  return 0;
}
