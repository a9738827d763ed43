#include "core/kinematics/kinematic_chain.hpp"

#include <string>

#include "core/common/error.hpp"
#include "core/kinematics/kinematic_chain_impl.hpp"

namespace mimic::kinematics {

namespace {

Eigen::Isometry3d to_isometry(const KDL::Frame& f) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = f.M(r, c);
    T.translation()(r) = f.p(r);
  }
  return T;
}

}  // namespace

KinematicChain::KinematicChain(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
KinematicChain::KinematicChain(const KinematicChain& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
KinematicChain& KinematicChain::operator=(const KinematicChain& o) {
  if (this != &o) impl_ = std::make_unique<Impl>(*o.impl_);
  return *this;
}
KinematicChain::KinematicChain(KinematicChain&&) noexcept = default;
KinematicChain& KinematicChain::operator=(KinematicChain&&) noexcept = default;
KinematicChain::~KinematicChain() = default;

const std::string& KinematicChain::base() const noexcept { return impl_->base; }
const std::string& KinematicChain::tip() const noexcept { return impl_->tip; }
int KinematicChain::num_joints() const noexcept { return static_cast<int>(impl_->joints.size()); }
const std::vector<JointInfo>& KinematicChain::joints() const noexcept { return impl_->joints; }
const std::vector<int>& KinematicChain::joint_indices() const noexcept {
  return impl_->joint_indices;
}

Eigen::VectorXd KinematicChain::lower_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int j = 0; j < num_joints(); ++j)
    v(j) = impl_->joints[static_cast<std::size_t>(j)].limits.lower;
  return v;
}

Eigen::VectorXd KinematicChain::upper_limits() const {
  Eigen::VectorXd v(num_joints());
  for (int j = 0; j < num_joints(); ++j)
    v(j) = impl_->joints[static_cast<std::size_t>(j)].limits.upper;
  return v;
}

namespace {

void load(const KinematicChain& chain, KDL::JntArray& q_kdl,
          const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != chain.num_joints())
    throw Error("chain " + chain.base() + " -> " + chain.tip() + ": q has " +
                    std::to_string(q.size()) + " entries, the chain has " +
                    std::to_string(chain.num_joints()) + " joints",
                ErrorKind::argument);
  q_kdl.data = q;
}

}  // namespace

Eigen::Isometry3d KinematicChain::forward(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  load(*this, impl_->q, q);
  if (impl_->fk->JntToCart(impl_->q, impl_->frame) < 0)
    throw Error("chain " + base() + " -> " + tip() + ": forward kinematics failed",
                ErrorKind::numeric);
  return to_isometry(impl_->frame);
}

void KinematicChain::jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Jacobian& out) const {
  load(*this, impl_->q, q);
  if (impl_->jac_solver->JntToJac(impl_->q, impl_->jac) < 0)
    throw Error("chain " + base() + " -> " + tip() + ": Jacobian failed", ErrorKind::numeric);
  if (out.cols() != num_joints()) out.resize(6, num_joints());
  out = impl_->jac.data;  // KDL: rows [v; ω], base-frame axes, reference point at the tip
}

Jacobian KinematicChain::jacobian(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  Jacobian J(6, num_joints());
  jacobian(q, J);
  return J;
}

Eigen::Matrix<double, 6, 1> KinematicChain::jacobian_dot_qdot(
    const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd) const {
  load(*this, impl_->qv.q, q);
  load(*this, impl_->qv.qdot, qd);
  if (impl_->jac_dot_solver->JntToJacDot(impl_->qv, impl_->jac_dot_qdot) < 0)
    throw Error("chain " + base() + " -> " + tip() + ": J̇ q̇ failed", ErrorKind::numeric);
  Eigen::Matrix<double, 6, 1> out;
  for (int k = 0; k < 3; ++k) {
    out(k) = impl_->jac_dot_qdot.vel(k);
    out(3 + k) = impl_->jac_dot_qdot.rot(k);
  }
  return out;
}

std::vector<Eigen::Isometry3d> KinematicChain::frame_poses(
    const Eigen::Ref<const Eigen::VectorXd>& q) const {
  load(*this, impl_->q, q);
  std::vector<KDL::Frame> frames(impl_->chain.getNrOfSegments());
  if (impl_->fk->JntToCart(impl_->q, frames) < 0)
    throw Error("chain " + base() + " -> " + tip() + ": forward kinematics failed",
                ErrorKind::numeric);
  std::vector<Eigen::Isometry3d> out{Eigen::Isometry3d::Identity()};
  for (const auto& f : frames) out.push_back(to_isometry(f));
  return out;
}

}  // namespace mimic::kinematics
