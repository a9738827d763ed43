// A robot's kinematic tree read from URDF (the ecosystem's format; configs/robots/*.urdf), on
// Orocos KDL: the links are frames, the movable joints carry their limits, and any two frames
// on one branch give a KinematicChain (both iCub arms share the torso of one tree).
//
// URDF is parsed by urdfdom and converted to a KDL::Tree here (Debian's kdl_parser would pull
// in ROS 1): a joint with origin F (xyz, rpy) and axis a (in the child frame) becomes a KDL
// segment whose joint turns about the axis F.M a through F.p, with tip F, so the child frame is
// F · Rot(a, q) as URDF defines it. Supported joints: fixed, revolute, continuous, prismatic;
// floating and planar joints are refused, naming the joint.
#pragma once

#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/kinematic_chain.hpp"

namespace mimic::kinematics {

class RobotDescription {
 public:
  /// Reads and converts a URDF file. Throws mimic::Error naming the file and what is wrong: a
  /// missing or unreadable file (io), the parser's own message (argument), an unsupported joint
  /// type or a limit that is not lower <= upper (argument).
  static RobotDescription from_file(const std::filesystem::path& path);
  /// The same from URDF text; `origin` names it in errors (a file name, "<string>").
  static RobotDescription from_xml(const std::string& xml, const std::string& origin);

  RobotDescription(RobotDescription&&) noexcept;
  RobotDescription& operator=(RobotDescription&&) noexcept;
  ~RobotDescription();

  const std::string& name() const noexcept;    ///< the <robot name="...">
  const std::string& origin() const noexcept;  ///< where it was read from
  const std::string& root() const noexcept;    ///< the root link
  /// Every link (frame) name, depth first from the root.
  const std::vector<std::string>& frames() const noexcept;
  bool has_frame(const std::string& frame) const noexcept;
  /// Whether `tip` is `base` or in its subtree (both frames of the robot).
  bool is_below(const std::string& base, const std::string& tip) const noexcept;
  /// The frame `frame` hangs from: its parent link ("" for the root or an unknown frame).
  std::string parent(const std::string& frame) const;
  /// Every movable joint, depth first from the root, the children of a link in urdfdom's order
  /// (by name): the robot's joint vector. KinematicChain::joint_indices() index into it.
  const std::vector<JointInfo>& joints() const noexcept;

  /// The chain from `base` to `tip` (tip below base on one branch). Throws mimic::Error
  /// (argument) naming an unknown frame, or both frames if tip is not below base, and listing
  /// the frames there are.
  KinematicChain chain(const std::string& base, const std::string& tip) const;

 private:
  struct Impl;
  explicit RobotDescription(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace mimic::kinematics
