// KinematicChain's state (internal to core/kinematics): the KDL chain, its solvers and their
// scratch space. The solvers keep a reference to `chain`, so a copy builds its own.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <memory>
#include <string>
#include <vector>

#include "core/kinematics/kinematic_chain.hpp"

namespace mimic::kinematics {

struct KinematicChain::Impl {
  Impl(KDL::Chain c, std::string base_frame, std::string tip_frame, std::vector<JointInfo> j,
       std::vector<int> indices)
      : chain(std::move(c)),
        base(std::move(base_frame)),
        tip(std::move(tip_frame)),
        joints(std::move(j)),
        joint_indices(std::move(indices)) {
    make_solvers();
  }
  Impl(const Impl& o)
      : chain(o.chain), base(o.base), tip(o.tip), joints(o.joints), joint_indices(o.joint_indices) {
    make_solvers();
  }
  Impl& operator=(const Impl&) = delete;

  void make_solvers() {
    const unsigned n = chain.getNrOfJoints();
    q = KDL::JntArray(n);
    jac = KDL::Jacobian(n);
    fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain);
    jac_solver = std::make_unique<KDL::ChainJntToJacSolver>(chain);
    qv = KDL::JntArrayVel(n);
    jac_dot_solver = std::make_unique<KDL::ChainJntToJacDotSolver>(chain);
    jac_dot_solver->setHybridRepresentation();  // as jac: base-frame axes, point at the tip
  }

  KDL::Chain chain;
  std::string base, tip;
  std::vector<JointInfo> joints;
  std::vector<int> joint_indices;
  // Scratch space of the real-time calls (KinematicChain is not thread-safe).
  mutable KDL::JntArray q;
  mutable KDL::Frame frame;
  mutable KDL::Jacobian jac;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac_solver;
  mutable KDL::JntArrayVel qv;
  mutable KDL::Twist jac_dot_qdot;
  std::unique_ptr<KDL::ChainJntToJacDotSolver> jac_dot_solver;
};

}  // namespace mimic::kinematics
