// Refinement of a position IK solution with Ceres (issue 12): the bounded nonlinear least
// squares problem
//
//   min_q  ½ ||e(q)||²   subject to  lower <= q <= upper
//
// with e the weighted task error of position_ik.hpp (3-D position, or 6-D with the orientation),
// solved by Ceres's trust-region Levenberg-Marquardt from the DLS solution. Where the DLS
// iteration stops on a limit or near a singularity, or takes many small steps, the refinement
// reaches the bounded least-squares optimum; the derivatives are numeric (central differences
// of the forward kinematics).
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/kinematics/kinematic_chain.hpp"
#include "core/kinematics/position_ik.hpp"

namespace mimic::kinematics {

struct IkRefinementOptions {
  int max_iterations = 100;
  double function_tolerance = 1e-16;
  double parameter_tolerance = 1e-14;
};

struct IkRefinement {
  IkResult result;              ///< the refined solution (q within the limits)
  double initial_residual = 0;  ///< ||e|| at the start
  double final_residual = 0;    ///< ||e|| at the end (never above the start)
  std::string ceres_status;     ///< Ceres's termination, e.g. "CONVERGENCE"
};

/// Refines from q_start (clamped into the limits). Throws mimic::Error (argument) like
/// solve_position_ik. Tolerances for `converged` are those of `ik`.
IkRefinement refine_ik(const KinematicChain& chain, const IkTarget& target,
                       const Eigen::VectorXd& q_start, const IkOptions& ik = {},
                       const IkRefinementOptions& options = {});

}  // namespace mimic::kinematics
