#include "mujoco_simulation.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>

#include "core/common/error.hpp"

namespace mimic::arms {

namespace {

/// The URDF with MuJoCo's compiler options for mimic's descriptions (see the header).
std::string with_mujoco_options(const std::string& urdf, const std::string& origin) {
  const auto robot = urdf.find("<robot");
  const auto end = robot == std::string::npos ? robot : urdf.find('>', robot);
  if (end == std::string::npos) throw Error(origin + ": no <robot> element for MuJoCo");
  std::string out = urdf;
  out.insert(end + 1,
             "\n<mujoco><compiler balanceinertia=\"true\" boundmass=\"0.001\" "
             "boundinertia=\"1e-6\" discardvisual=\"true\" fusestatic=\"false\" "
             "inertiafromgeom=\"false\"/></mujoco>\n");
  return out;
}

}  // namespace

MujocoSimulation::MujocoSimulation(const std::string& urdf, const std::string& origin,
                                   const std::vector<std::string>& joint_names,
                                   const std::vector<std::string>& frame_names,
                                   const Eigen::VectorXd& effort_max)
    : effort_max_(effort_max), tau_(Eigen::VectorXd::Zero(effort_max.size())) {
  const std::string text = with_mujoco_options(urdf, origin);
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB: on the heap
  mj_defaultVFS(vfs.get());
  const char* name = "robot.urdf";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0)
    throw Error(origin + ": MuJoCo's virtual file system refused the description");
  const int slot = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[slot], text.data(), text.size());
  char error[1024] = "";
  model_.reset(mj_loadXML(name, vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!model_) throw Error(origin + ": MuJoCo could not load it: " + error);
  // The descriptions' collision shapes are simple cylinders that overlap at every joint:
  // contacts between them would be artefacts, so the arm moves free of contacts.
  model_->opt.disableflags |= mjDSBL_CONTACT;
  data_.reset(mj_makeData(model_.get()));
  if (!data_) throw Error(origin + ": MuJoCo could not allocate its data");
  for (const auto& j : joint_names) {
    const int id = mj_name2id(model_.get(), mjOBJ_JOINT, j.c_str());
    if (id < 0) throw Error(origin + ": MuJoCo's model has no joint '" + j + "'");
    qpos_.push_back(model_->jnt_qposadr[id]);
    dof_.push_back(model_->jnt_dofadr[id]);
  }
  for (const auto& f : frame_names)
    bodies_.push_back(mj_name2id(model_.get(), mjOBJ_BODY, f.c_str()));
}

void MujocoSimulation::reset(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) noexcept {
  mj_resetData(model_.get(), data_.get());
  for (std::size_t j = 0; j < qpos_.size(); ++j) {
    data_->qpos[qpos_[j]] = q(static_cast<Eigen::Index>(j));
    data_->qvel[dof_[j]] = qd(static_cast<Eigen::Index>(j));
  }
  mj_forward(model_.get(), data_.get());
}

void MujocoSimulation::step(const Eigen::VectorXd& qdd, double dt, Eigen::VectorXd& q,
                            Eigen::VectorXd& qd, std::vector<int64_t>& effort_clamps) noexcept {
  model_->opt.timestep = dt;
  // τ = M q̈_d + c + g: MuJoCo's inverse dynamics at the current (q, q̇) and the desired q̈.
  for (std::size_t j = 0; j < dof_.size(); ++j)
    data_->qacc[dof_[j]] = qdd(static_cast<Eigen::Index>(j));
  mj_inverse(model_.get(), data_.get());
  mju_zero(data_->qfrc_applied, model_->nv);
  for (std::size_t j = 0; j < dof_.size(); ++j) {
    const auto e = static_cast<Eigen::Index>(j);
    double tau = data_->qfrc_inverse[dof_[j]];
    if (std::abs(tau) > effort_max_(e)) {
      tau = std::clamp(tau, -effort_max_(e), effort_max_(e));
      ++effort_clamps[j];
    }
    tau_(e) = tau;
    data_->qfrc_applied[dof_[j]] = tau;
  }
  mj_step(model_.get(), data_.get());
  for (std::size_t j = 0; j < qpos_.size(); ++j) {
    q(static_cast<Eigen::Index>(j)) = data_->qpos[qpos_[j]];
    qd(static_cast<Eigen::Index>(j)) = data_->qvel[dof_[j]];
  }
}

Eigen::Vector3d MujocoSimulation::frame_position(const Eigen::VectorXd& q, int frame) {
  const int body = bodies_.at(static_cast<std::size_t>(frame));
  if (body < 0) throw Error("MuJoCo's model has no body for frame " + std::to_string(frame));
  for (std::size_t j = 0; j < qpos_.size(); ++j)
    data_->qpos[qpos_[j]] = q(static_cast<Eigen::Index>(j));
  mj_kinematics(model_.get(), data_.get());
  return Eigen::Vector3d(data_->xpos[3 * body], data_->xpos[3 * body + 1],
                         data_->xpos[3 * body + 2]);
}

}  // namespace mimic::arms
