#include "core/runtime/robot_joints.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>

#include "core/common/error.hpp"

namespace mimic {

namespace {

/// The size of an ABI 2.0 table, which ends at set_command_mode.
constexpr std::size_t kTableSize20 = offsetof(mimic_robot_kinematics, command_mode);

/// Whether the plugin's table reaches the member at `offset` (it grows only at its end): only
/// then may the member be read.
bool covers(const mimic_robot_kinematics& k, std::size_t offset) {
  return k.struct_size >= offset + sizeof(void*);
}

const mimic_robot_kinematics* table_of(const RobotHandle& robot) {
  const auto* k =
      static_cast<const mimic_robot_kinematics*>(robot.extension(MIMIC_EXT_ROBOT_KINEMATICS));
  if (k != nullptr && k->struct_size < kTableSize20)
    throw Error("robot '" + robot.id() + "': its " MIMIC_EXT_ROBOT_KINEMATICS " table has " +
                std::to_string(k->struct_size) + " bytes, fewer than ABI 2.0's " +
                std::to_string(kTableSize20));
  return k;
}

}  // namespace

int RobotJoints::frame_index(const std::string& name) const {
  for (std::size_t f = 0; f < frames.size(); ++f)
    if (frames[f].name == name) return static_cast<int>(f);
  return -1;
}

std::string RobotJoints::frame_names() const {
  std::string s;
  for (const auto& f : frames) s += (s.empty() ? "" : ", ") + f.name;
  return s;
}

std::optional<RobotJoints> robot_joints(const RobotHandle& robot) {
  const mimic_robot_kinematics* k = table_of(robot);
  if (k == nullptr) return std::nullopt;
  void* self = const_cast<void*>(robot.instance());
  RobotJoints out;
  const int dof = k->num_joints(self);
  for (int j = 0; j < dof; ++j) {
    mimic_joint joint{};
    joint.struct_size = sizeof joint;
    mimic_error err{};
    robot.check(k->joint(self, j, &joint, &err), err, "joint");
    out.joints.push_back({joint.name ? joint.name : "joint " + std::to_string(j + 1),
                          joint.position_min, joint.position_max, joint.velocity_max,
                          joint.effort_max});
  }
  const int frames = k->num_frames(self);
  out.has_tree =
      covers(*k, offsetof(mimic_robot_kinematics, frame_parent)) && k->frame_parent != nullptr;
  for (int f = 0; f < frames; ++f) {
    const char* name = k->frame_name(self, f);
    RobotFrame frame{name ? name : "frame " + std::to_string(f + 1), -1};
    if (out.has_tree) {
      frame.parent = k->frame_parent(self, f);
      if (frame.parent < -1 || frame.parent >= frames || frame.parent == f)
        throw Error("robot '" + robot.id() + "': frame_parent(" + std::to_string(f) +
                    ") = " + std::to_string(frame.parent) + " is not a frame of its " +
                    std::to_string(frames) + " or -1");
    }
    out.frames.push_back(std::move(frame));
  }
  if (covers(*k, offsetof(mimic_robot_kinematics, command_mode)) && k->command_mode != nullptr) {
    int32_t frame = -1;
    const uint32_t mode = k->command_mode(self, &frame);
    out.task_space = mode == MIMIC_COMMAND_TASK_ACCELERATION;
    if (*out.task_space) {
      if (frame < 0 || frame >= frames)
        throw Error("robot '" + robot.id() + "': command_mode names frame " +
                    std::to_string(frame) + " of its " + std::to_string(frames));
      out.task_frame = frame;
    }
  }
  return out;
}

bool JointClamps::any() const {
  for (const auto* v : {&position, &velocity, &effort})
    for (const int64_t n : *v)
      if (n > 0) return true;
  return false;
}

ClampCountsFn clamp_counter(const RobotHandle& robot) {
  const mimic_robot_kinematics* k = table_of(robot);
  if (k == nullptr || !covers(*k, offsetof(mimic_robot_kinematics, clamp_counts))) return nullptr;
  return k->clamp_counts;
}

std::optional<JointClamps> robot_clamps(const RobotHandle& robot) {
  const ClampCountsFn count = clamp_counter(robot);
  if (count == nullptr) return std::nullopt;
  void* self = const_cast<void*>(robot.instance());
  const int dof = table_of(robot)->num_joints(self);
  JointClamps c;
  for (auto* v : {&c.position, &c.velocity, &c.effort}) v->assign(static_cast<std::size_t>(dof), 0);
  mimic_error err{};
  robot.check(count(self, c.position.data(), c.velocity.data(), c.effort.data(), dof, &err), err,
              "clamp_counts");
  return c;
}

std::string describe_clamps(const JointClamps& c, const RobotJoints& joints) {
  std::string what;
  const auto add = [&](std::size_t j, int64_t n, const char* limit) {
    if (n <= 0) return;
    const std::string name =
        j < joints.joints.size() ? joints.joints[j].name : "joint " + std::to_string(j + 1);
    what += (what.empty() ? "" : ", ") + name + " held at " + limit + " in " + std::to_string(n) +
            (n == 1 ? " step" : " steps");
  };
  for (std::size_t j = 0; j < c.position.size(); ++j) {
    add(j, c.position[j], "a position limit");
    add(j, c.velocity[j], "its velocity limit");
    add(j, c.effort[j], "its effort limit");
  }
  return what;
}

std::string describe_robot_joints(const RobotJoints& r) {
  std::string s = "joints (" + std::to_string(r.joints.size()) +
                  ", the order of a joint-space state; angles in rad, velocities in rad/s, "
                  "efforts in N m):\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %3s  %-20s %12s %12s %10s %10s\n", "#", "name", "min", "max",
                "velocity", "effort");
  s += line;
  for (std::size_t j = 0; j < r.joints.size(); ++j) {
    const RobotJoint& J = r.joints[j];
    std::snprintf(line, sizeof line, "  %3zu  %-20s %12.7g %12.7g %10.4g %10.4g\n", j + 1,
                  J.name.c_str(), J.position_min, J.position_max, J.velocity_max, J.effort_max);
    s += line;
  }
  s += "frames (" + std::to_string(r.frames.size()) + ", in the base frame" +
       (r.has_tree ? "; name <- the frame it hangs from" : "") + "):\n";
  for (const auto& f : r.frames)
    s += "  " + f.name +
         (r.has_tree ? " <- " + (f.parent < 0 ? std::string("base")
                                              : r.frames[static_cast<std::size_t>(f.parent)].name)
                     : std::string()) +
         "\n";
  if (r.task_space)
    s += *r.task_space ? "commands: task space, frame " +
                             r.frames[static_cast<std::size_t>(r.task_frame)].name + "\n"
                       : "commands: joint space\n";
  return s;
}

RobotKinematicsView::RobotKinematicsView(const RobotHandle& robot)
    : robot_(robot), table_(table_of(robot)), self_(const_cast<void*>(robot.instance())) {
  if (table_ == nullptr)
    throw Error("robot '" + robot.id() + "' offers no " MIMIC_EXT_ROBOT_KINEMATICS);
  dof_ = table_->num_joints(self_);
}

mimic_pose RobotKinematicsView::pose(const Eigen::VectorXd& q, int frame) const {
  mimic_pose p{};
  p.struct_size = sizeof p;
  mimic_error err{};
  robot_.check(table_->forward_kinematics(self_, q.data(), dof_, frame, &p, &err), err,
               "forward_kinematics");
  return p;
}

Eigen::Vector3d RobotKinematicsView::position(const Eigen::VectorXd& q, int frame) const {
  const mimic_pose p = pose(q, frame);
  return Eigen::Vector3d(p.position[0], p.position[1], p.position[2]);
}

Eigen::Vector4d RobotKinematicsView::orientation(const Eigen::VectorXd& q, int frame) const {
  const mimic_pose p = pose(q, frame);
  return Eigen::Vector4d(p.orientation[0], p.orientation[1], p.orientation[2], p.orientation[3]);
}

Eigen::MatrixXd RobotKinematicsView::jacobian(const Eigen::VectorXd& q, int frame) const {
  Eigen::MatrixXd J(6, dof_);
  mimic_error err{};
  robot_.check(table_->jacobian(self_, q.data(), dof_, frame, J.data(), 6, dof_, &err), err,
               "jacobian");
  return J;
}

Eigen::VectorXd RobotKinematicsView::inverse(int frame, const Eigen::Vector3d& position,
                                             const Eigen::Vector4d& orientation,
                                             const Eigen::VectorXd& seed,
                                             mimic_ik_result& result) const {
  mimic_pose target{};
  target.struct_size = sizeof target;
  for (int k = 0; k < 3; ++k) target.position[k] = position(k);
  for (int k = 0; k < 4; ++k) target.orientation[k] = orientation(k);
  Eigen::VectorXd q(dof_);
  result = mimic_ik_result{};
  result.struct_size = sizeof result;
  mimic_error err{};
  robot_.check(
      table_->inverse_kinematics(self_, frame, &target, seed.data(), q.data(), dof_, &result, &err),
      err, "inverse_kinematics");
  return q;
}

Eigen::VectorXd RobotKinematicsView::joint_positions() const {
  Eigen::VectorXd q(dof_);
  mimic_error err{};
  robot_.check(table_->joint_state(self_, q.data(), nullptr, dof_, &err), err, "joint_state");
  return q;
}

}  // namespace mimic
