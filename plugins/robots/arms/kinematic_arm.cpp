#include "kinematic_arm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/kinematics/ik_refinement.hpp"
#include "core/kinematics/position_ik.hpp"
#include "core/math/orientation.hpp"

namespace mimic::arms {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void write_pose(const Eigen::Isometry3d& T, mimic_pose& out) noexcept {
  const Eigen::Quaterniond q(T.linear());
  for (int k = 0; k < 3; ++k) out.position[k] = T.translation()(k);
  out.orientation[0] = q.w();
  out.orientation[1] = q.x();
  out.orientation[2] = q.y();
  out.orientation[3] = q.z();
}

}  // namespace

KinematicArm::KinematicArm(const ArmSpec& spec, const sdk::Config& config)
    : spec_(spec), settings_(config.read(table())) {
  robot_ = std::make_unique<kinematics::RobotDescription>(
      settings_.urdf.empty() ? kinematics::RobotDescription::from_xml(spec.urdf, spec.urdf_source)
                             : kinematics::RobotDescription::from_file(settings_.urdf));
  const auto& joints = robot_->joints();
  dof_ = static_cast<int>(joints.size());
  if (dof_ == 0) throw Error(robot_->origin() + ": the robot has no movable joint");
  lower_.resize(dof_);
  upper_.resize(dof_);
  velocity_max_.resize(dof_);
  for (int j = 0; j < dof_; ++j) {
    const auto& l = joints[static_cast<std::size_t>(j)].limits;
    lower_(j) = l.lower;
    upper_(j) = l.upper;
    velocity_max_(j) = l.velocity;
  }
  if (!settings_.rest_posture.empty()) {
    if (static_cast<int>(settings_.rest_posture.size()) != dof_)
      throw Error("robot.rest_posture has " + std::to_string(settings_.rest_posture.size()) +
                  " angles, robot '" + spec.id + "' has " + std::to_string(dof_) + " joints");
    rest_ = Eigen::Map<const Eigen::VectorXd>(settings_.rest_posture.data(), dof_);
    for (int j = 0; j < dof_; ++j)
      if (!(rest_(j) >= lower_(j) && rest_(j) <= upper_(j)))
        throw Error("robot.rest_posture[" + std::to_string(j) + "] = " + std::to_string(rest_(j)) +
                    " puts joint '" + robot_->joints()[static_cast<std::size_t>(j)].name +
                    "' outside its limits [" + std::to_string(lower_(j)) + ", " +
                    std::to_string(upper_(j)) + "]");
  } else {
    rest_ =
        (0.5 * (lower_ + upper_)).unaryExpr([](double v) { return std::isfinite(v) ? v : 0.0; });
  }
  // Named frames: the robot's, as far as this description has them, and the one asked for.
  std::vector<std::string> names;
  for (const auto& f : spec.frames)
    if (robot_->has_frame(f)) names.push_back(f);
  if (!settings_.frame.empty() &&
      std::find(names.begin(), names.end(), settings_.frame) == names.end()) {
    if (!robot_->has_frame(settings_.frame))
      throw Error("robot.frame = \"" + settings_.frame + "\": robot '" + spec.id + "' (" +
                  robot_->origin() + ") has no such frame; its named frames: " + joined(names));
    names.insert(names.begin(), settings_.frame);
  }
  if (!robot_->has_frame(spec.base))
    throw Error(robot_->origin() + ": robot '" + spec.id + "' needs the base frame '" + spec.base +
                "'");
  // Frames at the joints, for drawing the robot (frame_parent): the link each joint moves,
  // where it lies below the base.
  for (const auto& j : joints)
    if (std::find(names.begin(), names.end(), j.child) == names.end() &&
        robot_->is_below(spec.base, j.child))
      names.push_back(j.child);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    Frame f{n, robot_->chain(spec.base, n), {}, {}, {}, {}, {}, -1};
    if (f.chain.num_joints() == 0 && n == settings_.frame)
      throw Error("robot.frame = \"" + n + "\": no joint moves it (it is the base '" + spec.base +
                  "' or fixed to it); name a frame down an arm");
    f.q.setZero(f.chain.num_joints());
    f.J.setZero(6, f.chain.num_joints());
    gather(f, rest_);
    f.rest = f.q;
    f.lower = f.chain.lower_limits();
    f.upper = f.chain.upper_limits();
    frames_.push_back(std::move(f));
  }
  // Each frame hangs from the nearest of the frames up the tree, or from the base.
  for (Frame& f : frames_)
    for (std::string up = robot_->parent(f.name); !up.empty() && up != spec.base;
         up = robot_->parent(up)) {
      const auto at = std::find_if(frames_.begin(), frames_.end(),
                                   [&](const Frame& g) { return g.name == up; });
      if (at != frames_.end()) {
        f.parent = static_cast<int>(at - frames_.begin());
        break;
      }
    }
  if (settings_.space == Space::task) {
    if (frames_.empty())
      throw Error("robot.space = \"task\" needs a frame, and robot '" + std::string(spec.id) +
                  "' has none of its end effectors (" + joined(spec.frames) + ")");
    set_command_mode(MIMIC_COMMAND_TASK_ACCELERATION,
                     settings_.frame.empty() ? 0 : frame_index(settings_.frame));
  } else {
    set_command_mode(MIMIC_COMMAND_JOINT_ACCELERATION, 0);
  }
  q_ = rest_;
  qd_.setZero(dof_);
  q_pred_.setZero(dof_);
  qd_next_.setZero(dof_);
  qdd_.setZero(dof_);
  position_clamps_.assign(static_cast<std::size_t>(dof_), 0);
  velocity_clamps_.assign(static_cast<std::size_t>(dof_), 0);
  effort_clamps_.assign(static_cast<std::size_t>(dof_), 0);
  if (settings_.backend == Backend::mujoco) {
    std::vector<std::string> joint_names, frame_names;
    Eigen::VectorXd effort(dof_);
    for (int j = 0; j < dof_; ++j) {
      joint_names.push_back(robot_->joints()[static_cast<std::size_t>(j)].name);
      effort(j) = robot_->joints()[static_cast<std::size_t>(j)].limits.effort;
    }
    for (const auto& f : frames_) frame_names.push_back(f.name);
    simulation_ = std::make_unique<MujocoSimulation>(
        settings_.urdf.empty() ? std::string(spec.urdf)
                               : read_input_file(settings_.urdf, kMaxRobotDescriptionBytes,
                                                 "robot description (URDF)"),
        robot_->origin(), joint_names, frame_names, effort);
  }
}

KinematicArm::~KinematicArm() = default;

int KinematicArm::frame_index(const std::string& name) const {
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].name == name) return static_cast<int>(i);
  std::vector<std::string> names;
  for (const auto& f : frames_) names.push_back(f.name);
  throw Error("robot '" + std::string(spec_.id) + "' has no frame '" + name +
              "' (named frames: " + joined(names) + ")");
}

bool KinematicArm::resolve_rate(Frame& f, const double* rate, const Eigen::VectorXd* qd0) noexcept {
  f.chain.jacobian(f.q, f.J);
  for (int k = 0; k < 3; ++k) twist_(k) = rate[k];
  if (settings_.orientation) {
    const Eigen::Quaterniond rotation(f.chain.forward(f.q).linear());
    const Eigen::Vector3d vdot(rate[3], rate[4], rate[5]);
    twist_.tail<3>() = math::quaternion_vector_rate(rotation).inverse() * vdot;  // E⁻¹ v̇
  }
  J_task_ = f.J.topRows(task_dim());
  return dls_->solve(J_task_, twist_, qd0, qd_chain_);
}

bool KinematicArm::resolve_acceleration(Frame& f, const double* a, const Eigen::VectorXd* qd0,
                                        double dt) noexcept {
  // f.q holds the chain's q; its q̇ goes to qd_cur_chain_.
  const auto& idx = f.chain.joint_indices();
  for (std::size_t k = 0; k < idx.size(); ++k)
    qd_cur_chain_(static_cast<Eigen::Index>(k)) = qd_(idx[k]);
  f.chain.jacobian(f.q, f.J);
  const Eigen::Matrix<double, 6, 1> jdqd = f.chain.jacobian_dot_qdot(f.q, qd_cur_chain_);
  for (int k = 0; k < 3; ++k) twist_(k) = a[k] - jdqd(k);  // ẍ - J̇ q̇
  if (settings_.orientation) {  // ω̇ = E⁻¹ (v̈ - Ė ω), then minus J̇_ω q̇
    const Eigen::Quaterniond rotation(f.chain.forward(f.q).linear());
    const Eigen::Vector3d omega = f.J.bottomRows<3>() * qd_cur_chain_;
    const Eigen::Vector3d vddot(a[3], a[4], a[5]);
    twist_.tail<3>() = math::quaternion_vector_rate(rotation).inverse() *
                           (vddot - math::quaternion_vector_rate_dot(rotation, omega) * omega) -
                       jdqd.tail<3>();
  }
  // The null-space acceleration q̈₀ = g (q̇₀ - q̇): self-motion toward q̇₀, damped.
  if (qd0) qdd0_chain_.noalias() = settings_.null_space_gain * (*qd0 - qd_cur_chain_);
  J_task_ = f.J.topRows(task_dim());
  if (!dls_->solve(J_task_, twist_, qd0 ? &qdd0_chain_ : nullptr, qdd_chain_)) return false;
  qd_chain_.noalias() = qd_cur_chain_ + qdd_chain_ * dt;  // q̇ + q̈ Δt
  return true;
}

mimic_robot_info KinematicArm::info() const {
  mimic_robot_info i{};
  i.dim = dim();
  i.dof = dof_;
  return i;
}

void KinematicArm::limits(double* lower, double* upper, int d) const {
  if (d != dim())
    throw Error("limits: dimension " + std::to_string(d) + " != " + std::to_string(dim()));
  for (int k = 0; k < d; ++k) {
    lower[k] = mode_ == MIMIC_COMMAND_TASK_ACCELERATION ? -kInf : lower_(k);
    upper[k] = mode_ == MIMIC_COMMAND_TASK_ACCELERATION ? kInf : upper_(k);
  }
}

void KinematicArm::gather(Frame& f, const Eigen::Ref<const Eigen::VectorXd>& q) const noexcept {
  const auto& idx = f.chain.joint_indices();
  for (std::size_t k = 0; k < idx.size(); ++k) f.q(static_cast<Eigen::Index>(k)) = q(idx[k]);
}

void KinematicArm::update_task_state() noexcept {
  if (mode_ != MIMIC_COMMAND_TASK_ACCELERATION) return;
  Frame& f = frames_[static_cast<std::size_t>(task_frame_)];
  gather(f, q_);
  const Eigen::Isometry3d T = f.chain.forward(f.q);
  f.chain.jacobian(f.q, f.J);
  gather(f, qd_);  // f.q now holds the chain's q̇
  y_.head<3>() = T.translation();
  yd_.head<3>().noalias() = f.J.topRows<3>() * f.q;
  if (settings_.orientation) {
    const Eigen::Quaterniond rotation(T.linear());
    y_.tail<3>() = math::quaternion_vector(rotation);
    const Eigen::Vector3d omega = f.J.bottomRows<3>() * f.q;
    yd_.tail<3>() = math::quaternion_vector_rate(rotation) * omega;  // v̇ = E(q) ω
  }
}

void KinematicArm::clear_clamps() noexcept {
  std::fill(position_clamps_.begin(), position_clamps_.end(), 0);
  std::fill(velocity_clamps_.begin(), velocity_clamps_.end(), 0);
  std::fill(effort_clamps_.begin(), effort_clamps_.end(), 0);
}

void KinematicArm::reset(const mimic_state& start) {
  if (start.dim != dim())
    throw Error("the start has " + std::to_string(start.dim) + " values but robot '" + spec_.id +
                "' in " +
                (mode_ == MIMIC_COMMAND_TASK_ACCELERATION
                     ? "task space has " + std::to_string(task_dim()) + " (frame " +
                           frames_[static_cast<std::size_t>(task_frame_)].name +
                           (settings_.orientation ? ": position and orientation)" : ": position)")
                     : "joint space has " + std::to_string(dof_) + " joints"));
  for (int k = 0; k < start.dim; ++k)
    if (!std::isfinite(start.position[k]) || (start.velocity && !std::isfinite(start.velocity[k])))
      throw Error("the start state is not finite");
  clear_clamps();
  if (!said_ignored_ && mode_ == MIMIC_COMMAND_JOINT_ACCELERATION &&
      (!settings_.frame.empty() || settings_.orientation)) {
    host().warn(
        "robot.frame and robot.orientation apply to space = \"task\"; in joint space "
        "they are ignored");
    said_ignored_ = true;
  }
  Eigen::VectorXd q = rest_, qd = Eigen::VectorXd::Zero(dof_);
  if (mode_ == MIMIC_COMMAND_JOINT_ACCELERATION) {
    for (int j = 0; j < dof_; ++j) {
      q(j) = start.position[j];
      if (q(j) < lower_(j) || q(j) > upper_(j))
        throw Error("the start puts joint '" + robot_->joints()[static_cast<std::size_t>(j)].name +
                    "' at " + std::to_string(q(j)) + ", outside its limits [" +
                    std::to_string(lower_(j)) + ", " + std::to_string(upper_(j)) + "]");
      if (start.velocity) qd(j) = start.velocity[j];
    }
  } else {
    // The posture that puts the frame at the start: IK from the rest posture, refined.
    Frame& f = frames_[static_cast<std::size_t>(task_frame_)];
    kinematics::IkTarget target;
    target.position = Eigen::Vector3d(start.position[0], start.position[1], start.position[2]);
    if (settings_.orientation)
      target.orientation = math::quaternion_from_vector(
          Eigen::Vector3d(start.position[3], start.position[4], start.position[5]));
    gather(f, rest_);
    const auto ik = kinematics::solve_position_ik(f.chain, target, f.q);
    const auto refined = kinematics::refine_ik(f.chain, target, ik.q);
    const auto& r = refined.result;
    if (!(r.position_error <= 1e-4) || !(r.orientation_error <= 1e-3))
      throw Error("frame '" + f.name + "' of robot '" + spec_.id +
                  "' cannot reach the start: it stays " + std::to_string(r.position_error) + " m" +
                  (settings_.orientation ? " and " + std::to_string(r.orientation_error) + " rad"
                                         : std::string()) +
                  " away at best");
    const auto& idx = f.chain.joint_indices();
    for (std::size_t k = 0; k < idx.size(); ++k) q(idx[k]) = r.q(static_cast<Eigen::Index>(k));
    if (start.velocity) {  // the start's rate, resolved as apply() resolves a rate
      gather(f, q);
      if (resolve_rate(f, start.velocity, nullptr))
        for (std::size_t k = 0; k < idx.size(); ++k)
          qd(idx[k]) = qd_chain_(static_cast<Eigen::Index>(k));
    }
  }
  q_ = q;
  qd_ = qd.cwiseMax(-velocity_max_).cwiseMin(velocity_max_);
  if (simulation_) simulation_->reset(q_, qd_);
  t_ = 0;
  started_ = true;
  update_task_state();
}

mimic_status KinematicArm::read_state(mimic_state_buffer& out, mimic_error* err) const noexcept {
  const int d = dim();
  if (out.capacity < d)
    return sdk::fail(err, MIMIC_E_ARGUMENT, spec_.id, "read_state: buffer too small");
  const bool task = mode_ == MIMIC_COMMAND_TASK_ACCELERATION;
  for (int k = 0; k < d; ++k) {
    out.position[k] = task ? y_(k) : q_(k);
    out.velocity[k] = task ? yd_(k) : qd_(k);
  }
  out.dim = d;
  out.t = t_;
  return MIMIC_OK;
}

mimic_status KinematicArm::apply(const double* a, int d, double dt, mimic_error* err) noexcept {
  using sdk::fail;
  if (!started_) return fail(err, MIMIC_E_STATE, spec_.id, "apply before reset");
  if (d != dim())
    return fail(err, MIMIC_E_ARGUMENT, spec_.id, "apply: dimension differs from reset");
  if (!(dt > 0)) return fail(err, MIMIC_E_ARGUMENT, spec_.id, "apply: dt must be > 0");
  for (int k = 0; k < d; ++k)
    if (!std::isfinite(a[k]))
      return fail(err, MIMIC_E_NUMERIC, spec_.id, "apply: command is not finite");
  // The joint velocity at the end of the step, q̇_d.
  qd_next_ = qd_;
  if (mode_ == MIMIC_COMMAND_JOINT_ACCELERATION) {
    for (int j = 0; j < dof_; ++j) qd_next_(j) += a[j] * dt;  // q̇ <- q̇ + q̈ Δt
  } else {
    Frame& f = frames_[static_cast<std::size_t>(task_frame_)];
    // The null-space task q̇₀ on the chain's joints, at the current posture.
    gather(f, q_);
    const double g = settings_.null_space_gain;
    if (settings_.null_space == NullSpace::rest_posture)
      kinematics::rest_posture_velocity(f.q, f.rest, g, qd0_chain_);
    else if (settings_.null_space == NullSpace::joint_limits)
      kinematics::joint_limit_avoidance_velocity(f.q, f.lower, f.upper, g, qd0_chain_);
    const Eigen::VectorXd* qd0 = settings_.null_space == NullSpace::none ? nullptr : &qd0_chain_;
    if (settings_.resolution == Resolution::acceleration) {
      if (!resolve_acceleration(f, a, qd0, dt))
        return fail(err, MIMIC_E_NUMERIC, spec_.id, "apply: the Jacobian is not finite");
    } else {
      // The state's rate is measured at the end of the step, so the rate asked for is resolved
      // with the Jacobian there (at q + q̇ Δt): with J(q) it would miss J̇ q̇ Δt every step,
      // the centripetal term of ẍ = J q̈ + J̇ q̇, and the hand would drift off the commanded
      // line.
      q_pred_.noalias() = q_ + qd_ * dt;
      gather(f, q_pred_);
      for (int k = 0; k < task_dim(); ++k) rate_(k) = yd_(k) + a[k] * dt;  // ẏ_d = ẏ + ÿ Δt
      if (!resolve_rate(f, rate_.data(), qd0))
        return fail(err, MIMIC_E_NUMERIC, spec_.id, "apply: the Jacobian is not finite");
    }
    const auto& idx = f.chain.joint_indices();
    for (std::size_t k = 0; k < idx.size(); ++k)
      qd_next_(idx[k]) = qd_chain_(static_cast<Eigen::Index>(k));
  }
  for (int j = 0; j < dof_; ++j)
    if (std::abs(qd_next_(j)) > velocity_max_(j)) {
      qd_next_(j) = std::clamp(qd_next_(j), -velocity_max_(j), velocity_max_(j));
      ++velocity_clamps_[static_cast<std::size_t>(j)];
    }
  if (!qd_next_.allFinite())
    return fail(err, MIMIC_E_NUMERIC, spec_.id,
                "apply: the joint velocities became non-finite (check the gains and the URDF)");
  if (simulation_) {  // MuJoCo: q̈_d = (q̇_d - q̇) / Δt, tracked by computed torque
    qdd_ = (qd_next_ - qd_) / dt;
    simulation_->step(qdd_, dt, q_, qd_, effort_clamps_);
    t_ += dt;
    update_task_state();
    if (!q_.allFinite() || !qd_.allFinite())
      return fail(err, MIMIC_E_NUMERIC, spec_.id, "apply: MuJoCo's state became non-finite");
    return MIMIC_OK;
  }
  for (int j = 0; j < dof_; ++j) {
    const auto k = static_cast<std::size_t>(j);
    qd_(j) = qd_next_(j);
    q_(j) += qd_(j) * dt;  // q <- q + q̇ Δt (semi-implicit)
    if (q_(j) < lower_(j)) {
      q_(j) = lower_(j);
      qd_(j) = std::max(qd_(j), 0.0);
      ++position_clamps_[k];
    } else if (q_(j) > upper_(j)) {
      q_(j) = upper_(j);
      qd_(j) = std::min(qd_(j), 0.0);
      ++position_clamps_[k];
    }
  }
  t_ += dt;
  update_task_state();
  return MIMIC_OK;
}

mimic_joint KinematicArm::joint(int index) const {
  const auto& j = robot_->joints().at(static_cast<std::size_t>(index));
  mimic_joint out{};
  out.struct_size = sizeof out;
  out.name = j.name.c_str();
  out.position_min = j.limits.lower;
  out.position_max = j.limits.upper;
  out.velocity_max = j.limits.velocity;
  out.effort_max = j.limits.effort;
  return out;
}

const char* KinematicArm::frame_name(int index) const noexcept {
  if (index < 0 || index >= num_frames()) return nullptr;
  return frames_[static_cast<std::size_t>(index)].name.c_str();
}

mimic_status KinematicArm::forward_kinematics(const double* q, int frame, mimic_pose& out,
                                              mimic_error* err) noexcept {
  if (frame < 0 || frame >= num_frames())
    return sdk::fail(err, MIMIC_E_ARGUMENT, spec_.id, "forward_kinematics: no such frame");
  Frame& f = frames_[static_cast<std::size_t>(frame)];
  gather(f, Eigen::Map<const Eigen::VectorXd>(q, dof_));
  write_pose(f.chain.forward(f.q), out);
  return MIMIC_OK;
}

mimic_status KinematicArm::jacobian(const double* q, int frame, double* jacobian,
                                    mimic_error* err) noexcept {
  if (frame < 0 || frame >= num_frames())
    return sdk::fail(err, MIMIC_E_ARGUMENT, spec_.id, "jacobian: no such frame");
  Frame& f = frames_[static_cast<std::size_t>(frame)];
  gather(f, Eigen::Map<const Eigen::VectorXd>(q, dof_));
  f.chain.jacobian(f.q, f.J);
  Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic>> out(jacobian, 6, dof_);
  out.setZero();  // a joint off the frame's chain does not move it
  const auto& idx = f.chain.joint_indices();
  for (std::size_t k = 0; k < idx.size(); ++k)
    out.col(idx[k]) = f.J.col(static_cast<Eigen::Index>(k));
  return MIMIC_OK;
}

mimic_ik_result KinematicArm::inverse_kinematics(int frame, const mimic_pose& target,
                                                 const double* seed, double* q) {
  if (frame < 0 || frame >= num_frames())
    throw Error("frame " + std::to_string(frame) + " is out of range [0, " +
                std::to_string(num_frames()) + ")");
  Frame& f = frames_[static_cast<std::size_t>(frame)];
  kinematics::IkTarget t;
  t.position = Eigen::Vector3d(target.position[0], target.position[1], target.position[2]);
  const Eigen::Quaterniond o(target.orientation[0], target.orientation[1], target.orientation[2],
                             target.orientation[3]);
  if (o.coeffs().squaredNorm() > 0) t.orientation = o.normalized();  // (0,0,0,0): position only
  const Eigen::VectorXd s = Eigen::Map<const Eigen::VectorXd>(seed, dof_);
  gather(f, s.cwiseMax(lower_).cwiseMin(upper_));
  const auto dls = kinematics::solve_position_ik(f.chain, t, f.q);
  const auto refined = kinematics::refine_ik(f.chain, t, dls.q);
  const auto& r = refined.result;
  Eigen::VectorXd out = s;
  const auto& idx = f.chain.joint_indices();
  for (std::size_t k = 0; k < idx.size(); ++k) out(idx[k]) = r.q(static_cast<Eigen::Index>(k));
  Eigen::Map<Eigen::VectorXd>(q, dof_) = out;  // seed may alias q: read first, then write
  mimic_ik_result result{};
  result.struct_size = sizeof result;
  result.iterations = dls.iterations + r.iterations;
  result.position_residual = r.position_error;
  result.orientation_residual = r.orientation_error;
  bool on_limit = false;
  for (Eigen::Index k = 0; k < r.q.size(); ++k)
    on_limit =
        on_limit || r.q(k) <= f.chain.lower_limits()(k) || r.q(k) >= f.chain.upper_limits()(k);
  result.status = r.position_error <= 1e-6 && r.orientation_error <= 1e-5 ? MIMIC_IK_CONVERGED
                  : on_limit                                              ? MIMIC_IK_JOINT_LIMITS
                                                                          : MIMIC_IK_UNREACHABLE;
  return result;
}

mimic_status KinematicArm::joint_state(double* q, double* qd, mimic_error*) const noexcept {
  for (int j = 0; j < dof_; ++j) {
    q[j] = q_(j);
    if (qd) qd[j] = qd_(j);
  }
  return MIMIC_OK;
}

mimic_status KinematicArm::task_state(int frame, mimic_pose& pose, double* twist,
                                      mimic_error* err) noexcept {
  if (frame < 0 || frame >= num_frames())
    return sdk::fail(err, MIMIC_E_ARGUMENT, spec_.id, "task_state: no such frame");
  Frame& f = frames_[static_cast<std::size_t>(frame)];
  gather(f, q_);
  write_pose(f.chain.forward(f.q), pose);
  if (twist) {
    f.chain.jacobian(f.q, f.J);
    gather(f, qd_);
    Eigen::Map<Eigen::Matrix<double, 6, 1>> out(twist);
    out.noalias() = f.J * f.q;
  }
  return MIMIC_OK;
}

uint32_t KinematicArm::command_modes() const noexcept {
  return MIMIC_COMMAND_JOINT_ACCELERATION |
         (frames_.empty() ? 0u : MIMIC_COMMAND_TASK_ACCELERATION);
}

void KinematicArm::set_command_mode(uint32_t mode, int frame) {
  if (mode != MIMIC_COMMAND_JOINT_ACCELERATION && mode != MIMIC_COMMAND_TASK_ACCELERATION)
    throw Error("command mode " + std::to_string(mode) + ": robot '" + spec_.id +
                "' takes joint accelerations or task accelerations");
  if (mode == MIMIC_COMMAND_TASK_ACCELERATION) {
    if (frame < 0 || frame >= num_frames())
      throw Error("task space: frame " + std::to_string(frame) + " is out of range [0, " +
                  std::to_string(num_frames()) + ")");
    const int n = frames_[static_cast<std::size_t>(frame)].chain.num_joints();
    dls_ = std::make_unique<kinematics::DampedLeastSquares>(
        task_dim(), n, kinematics::DlsOptions{settings_.max_damping, settings_.singular_region});
    J_task_.setZero(task_dim(), n);
    twist_.setZero(task_dim());
    rate_.setZero(task_dim());
    qd_cur_chain_.setZero(n);
    qdd_chain_.setZero(n);
    qdd0_chain_.setZero(n);
    qd_chain_.setZero(n);
    qd0_chain_.setZero(n);
    task_frame_ = frame;
  }
  mode_ = mode;
  y_.setZero(task_dim());
  yd_.setZero(task_dim());
  started_ = false;
}

uint32_t KinematicArm::command_mode(int& frame) const noexcept {
  frame = mode_ == MIMIC_COMMAND_TASK_ACCELERATION ? task_frame_ : -1;
  return mode_;
}

void KinematicArm::clamp_counts(int64_t* position, int64_t* velocity, int64_t* effort) const {
  for (std::size_t j = 0; j < static_cast<std::size_t>(dof_); ++j) {
    if (position) position[j] = position_clamps_[j];
    if (velocity) velocity[j] = velocity_clamps_[j];
    if (effort) effort[j] = effort_clamps_[j];
  }
}

int KinematicArm::frame_parent(int index) const noexcept {
  return frames_[static_cast<std::size_t>(index)].parent;
}

}  // namespace mimic::arms
