#include "core/kinematics/robot_description.hpp"

#include <console_bridge/console.h>

#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <kdl/tree.hpp>
#include <map>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/kinematics/kinematic_chain_impl.hpp"

namespace mimic::kinematics {

// A named namespace, not an anonymous one: Impl derives from it (GCC's -Wsubobject-linkage in
// the unity build).
namespace detail {

struct Tree {
  std::string name, origin, root;
  KDL::Tree tree;
  std::vector<std::string> frames;
  std::vector<JointInfo> joints;
  std::map<std::string, int> joint_index;     // movable joint name -> index in joints
  std::map<std::string, std::string> parent;  // link -> its parent link
};

}  // namespace detail

struct RobotDescription::Impl : detail::Tree {};

namespace {

/// Collects urdfdom's console_bridge messages while it parses, so that its reason becomes part
/// of one error instead of a line on stderr.
class ParserMessages : public console_bridge::OutputHandler {
 public:
  ParserMessages() { console_bridge::useOutputHandler(this); }
  ~ParserMessages() override { console_bridge::restorePreviousOutputHandler(); }
  ParserMessages(const ParserMessages&) = delete;
  ParserMessages& operator=(const ParserMessages&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_.push_back(text);
  }
  std::string reason() const {
    if (errors_.empty()) return "not a valid URDF";
    std::string r;
    for (const auto& e : errors_) r += (r.empty() ? "" : "; ") + e;
    return r;
  }

 private:
  std::vector<std::string> errors_;
};

KDL::Vector to_kdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(
      KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
      to_kdl(p.position));
}

/// The link's inertia in the link frame: URDF gives mass, the CoM frame (origin) and the
/// rotational inertia about the CoM in the CoM frame's axes.
KDL::RigidBodyInertia to_kdl(const urdf::Inertial* inertial) {
  if (inertial == nullptr) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame com = to_kdl(inertial->origin);
  const KDL::RotationalInertia about_com(inertial->ixx, inertial->iyy, inertial->izz, inertial->ixy,
                                         inertial->ixz, inertial->iyz);
  // Rotate the inertia into the link's axes (a massless body carries only the rotational part).
  const KDL::RigidBodyInertia rotated =
      KDL::Frame(com.M) * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), about_com);
  return KDL::RigidBodyInertia(inertial->mass, com.p, rotated.getRotationalInertia());
}

KDL::Joint to_kdl(const urdf::Joint& j, const KDL::Frame& F, const std::string& where) {
  const double axis = std::sqrt(j.axis.x * j.axis.x + j.axis.y * j.axis.y + j.axis.z * j.axis.z);
  const bool one_axis = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
                        j.type == urdf::Joint::PRISMATIC;
  if (one_axis && !(axis > 1e-12 && std::isfinite(axis)))
    throw Error(where + ": joint '" + j.name + "' has no axis (<axis xyz> is zero or not finite)",
                ErrorKind::argument);
  switch (j.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(j.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(j.name, F.p, F.M * to_kdl(j.axis), KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(j.name, F.p, F.M * to_kdl(j.axis), KDL::Joint::TransAxis);
    default:
      throw Error(where + ": joint '" + j.name +
                      "' is floating or planar; mimic reads fixed, revolute, continuous and "
                      "prismatic joints",
                  ErrorKind::argument);
  }
}

JointLimits limits_of(const urdf::Joint& j, const std::string& where) {
  JointLimits l;
  if (j.limits) {
    if (j.type != urdf::Joint::CONTINUOUS) {
      l.lower = j.limits->lower;
      l.upper = j.limits->upper;
    }
    // URDF requires velocity and effort; 0 is read as "not given" (unbounded), below 0 is wrong.
    if (j.limits->velocity < 0 || j.limits->effort < 0)
      throw Error(where + ": joint '" + j.name + "': <limit> velocity and effort must be >= 0",
                  ErrorKind::argument);
    if (j.limits->velocity > 0) l.velocity = j.limits->velocity;
    if (j.limits->effort > 0) l.effort = j.limits->effort;
  } else if (j.type != urdf::Joint::CONTINUOUS) {
    throw Error(where + ": joint '" + j.name + "' has no <limit> (a " +
                    (j.type == urdf::Joint::PRISMATIC ? "prismatic" : "revolute") +
                    " joint needs lower and upper)",
                ErrorKind::argument);
  }
  if (!(l.lower <= l.upper) || std::isnan(l.lower) || std::isnan(l.upper))
    throw Error(where + ": joint '" + j.name + "': <limit> lower = " + std::to_string(l.lower) +
                    " is above upper = " + std::to_string(l.upper),
                ErrorKind::argument);
  return l;
}

void add_children(const urdf::Link& link, detail::Tree& impl, const std::string& where) {
  for (const auto& child : link.child_links) {
    const urdf::Joint& j = *child->parent_joint;
    const KDL::Frame F = to_kdl(j.parent_to_joint_origin_transform);
    // Every product of the kinematics stays finite only for finite, physical offsets.
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(F.p(k)) <= 1e6))
        throw Error(where + ": joint '" + j.name + "': <origin xyz> is not finite or beyond 1e6 m",
                    ErrorKind::argument);
    const KDL::Segment segment(child->name, to_kdl(j, F, where), F, to_kdl(child->inertial.get()));
    if (!impl.tree.addSegment(segment, link.name))
      throw Error(
          where + ": link '" + child->name + "' could not be added below '" + link.name + "'",
          ErrorKind::argument);
    impl.frames.push_back(child->name);
    impl.parent[child->name] = link.name;
    if (j.type != urdf::Joint::FIXED) {
      impl.joint_index[j.name] = static_cast<int>(impl.joints.size());
      impl.joints.push_back({j.name, limits_of(j, where), child->name});
    }
    add_children(*child, impl, where);
  }
}

std::string frame_list(const std::vector<std::string>& frames) {
  std::string s;
  for (const auto& f : frames) s += (s.empty() ? "" : ", ") + f;
  return s;
}

}  // namespace

RobotDescription::RobotDescription(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotDescription::RobotDescription(RobotDescription&&) noexcept = default;
RobotDescription& RobotDescription::operator=(RobotDescription&&) noexcept = default;
RobotDescription::~RobotDescription() = default;

RobotDescription RobotDescription::from_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error(path.string() + ": no such robot description (a URDF file)", ErrorKind::io);
  return from_xml(read_input_file(path, kMaxRobotDescriptionBytes, "robot description (URDF)"),
                  path.string());
}

RobotDescription RobotDescription::from_xml(const std::string& xml, const std::string& origin) {
  urdf::ModelInterfaceSharedPtr model;
  {
    ParserMessages messages;
    model = urdf::parseURDF(xml);
    if (!model) throw Error(origin + ": " + messages.reason(), ErrorKind::argument);
  }
  auto impl = std::make_unique<Impl>();
  impl->name = model->getName();
  impl->origin = origin;
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw Error(origin + ": the URDF has no root link", ErrorKind::argument);
  impl->root = root->name;
  impl->tree = KDL::Tree(root->name);
  impl->frames.push_back(root->name);
  add_children(*root, *impl, origin);
  return RobotDescription(std::move(impl));
}

const std::string& RobotDescription::name() const noexcept { return impl_->name; }
const std::string& RobotDescription::origin() const noexcept { return impl_->origin; }
const std::string& RobotDescription::root() const noexcept { return impl_->root; }
const std::vector<std::string>& RobotDescription::frames() const noexcept { return impl_->frames; }
const std::vector<JointInfo>& RobotDescription::joints() const noexcept { return impl_->joints; }

bool RobotDescription::has_frame(const std::string& frame) const noexcept {
  return std::find(impl_->frames.begin(), impl_->frames.end(), frame) != impl_->frames.end();
}

bool RobotDescription::is_below(const std::string& base, const std::string& tip) const noexcept {
  if (!has_frame(base) || !has_frame(tip)) return false;
  std::string up = tip;
  while (up != base && impl_->parent.count(up)) up = impl_->parent.at(up);
  return up == base;
}

std::string RobotDescription::parent(const std::string& frame) const {
  const auto at = impl_->parent.find(frame);
  return at == impl_->parent.end() ? std::string() : at->second;
}

KinematicChain RobotDescription::chain(const std::string& base, const std::string& tip) const {
  for (const std::string* f : {&base, &tip})
    if (!has_frame(*f))
      throw Error(impl_->origin + ": robot '" + impl_->name + "' has no frame '" + *f +
                      "' (frames: " + frame_list(impl_->frames) + ")",
                  ErrorKind::argument);
  // A chain goes down the tree only (KDL would also build one that runs up, then down).
  if (!is_below(base, tip))
    throw Error(impl_->origin + ": frame '" + tip + "' is not below '" + base + "' in robot '" +
                    impl_->name +
                    "' (a chain runs from a frame down to a "
                    "frame of its subtree)",
                ErrorKind::argument);
  KDL::Chain c;
  if (!impl_->tree.getChain(base, tip, c))
    throw Error(impl_->origin + ": no chain from '" + base + "' to '" + tip + "'",
                ErrorKind::internal);
  std::vector<JointInfo> joints;
  std::vector<int> indices;
  for (const auto& segment : c.segments) {
    const KDL::Joint& j = segment.getJoint();
    if (j.getType() == KDL::Joint::Fixed) continue;
    const int index = impl_->joint_index.at(j.getName());
    joints.push_back(impl_->joints[static_cast<std::size_t>(index)]);
    indices.push_back(index);
  }
  return KinematicChain(
      std::make_unique<KinematicChain::Impl>(std::move(c), base, tip, joints, indices));
}

}  // namespace mimic::kinematics
