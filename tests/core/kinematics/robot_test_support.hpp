// Shared by the kinematics tests: the shipped robot descriptions, and DH products written
// independently of the URDF files, straight from the tables of ../shared/docs/robot-parameters.md.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/kinematics/robot_description.hpp"

namespace mimic::test {

inline std::string robot_file(const std::string& name) {
  return std::string(MIMIC_SOURCE_DIR) + "/configs/robots/" + name + ".urdf";
}

inline const kinematics::RobotDescription& robot(const std::string& name) {
  static const auto wam = kinematics::RobotDescription::from_file(robot_file("wam"));
  static const auto icub = kinematics::RobotDescription::from_file(robot_file("icub"));
  static const auto hoap3 = kinematics::RobotDescription::from_file(robot_file("hoap3"));
  return name == "wam" ? wam : name == "icub" ? icub : hoap3;
}

inline Eigen::Matrix4d rot_x(double t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return T;
}
inline Eigen::Matrix4d rot_z(double t) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 3>(0, 0) = Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}
inline Eigen::Matrix4d trans(double x, double y, double z) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 3) = Eigen::Vector3d(x, y, z);
  return T;
}

/// A row of a standard DH table (iKin, Spong): T = Rz(q + offset) Tz(d) Tx(a) Rx(alpha).
struct DhRow {
  double a, d, alpha, offset;
};
inline Eigen::Matrix4d standard_dh(const DhRow& r, double q) {
  return rot_z(q + r.offset) * trans(0, 0, r.d) * trans(r.a, 0, 0) * rot_x(r.alpha);
}
/// A row of a modified (Craig) DH table: T = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta) Tz(d).
inline Eigen::Matrix4d modified_dh(const DhRow& r, double q) {
  return rot_x(r.alpha) * trans(r.a, 0, 0) * rot_z(q + r.offset) * trans(0, 0, r.d);
}

inline double deg(double d) { return d * std::numbers::pi / 180.0; }

/// Uniform joint values within the chain's limits.
inline Eigen::VectorXd random_q(const kinematics::KinematicChain& chain, std::mt19937_64& rng) {
  Eigen::VectorXd q(chain.num_joints());
  for (int j = 0; j < q.size(); ++j) {
    const auto& l = chain.joints()[static_cast<std::size_t>(j)].limits;
    q(j) = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
  }
  return q;
}

}  // namespace mimic::test
