#include "core/kinematics/ik_refinement.hpp"

#include <ceres/ceres.h>

#include <cmath>

namespace mimic::kinematics {

namespace {

struct TaskError {
  const KinematicChain* chain;
  const IkTarget* target;
  mutable Eigen::VectorXd q;
  bool operator()(double const* const* parameters, double* residuals) const {
    q = Eigen::Map<const Eigen::VectorXd>(parameters[0], q.size());
    const Eigen::VectorXd e = ik_error(*chain, *target, q);
    Eigen::Map<Eigen::VectorXd>(residuals, e.size()) = e;
    return e.allFinite();
  }
};

}  // namespace

IkRefinement refine_ik(const KinematicChain& chain, const IkTarget& target,
                       const Eigen::VectorXd& q_start, const IkOptions& ik,
                       const IkRefinementOptions& options) {
  IkOptions none = ik;
  none.max_iterations = 0;  // validates and clamps q_start, measures it
  none.restarts = 0;
  IkRefinement out;
  out.result = solve_position_ik(chain, target, q_start, none);
  const int n = chain.num_joints();
  const int m = target.orientation ? 6 : 3;
  Eigen::VectorXd q = out.result.q;
  out.initial_residual = ik_error(chain, target, q).norm();
  if (!std::isfinite(out.initial_residual)) {  // nothing to refine (and Ceres would log it)
    out.final_residual = out.initial_residual;
    out.ceres_status = "NOT_RUN";
    out.result.status = "not refined: the error at the start is not finite";
    return out;
  }

  auto* cost = new ceres::DynamicNumericDiffCostFunction<TaskError, ceres::CENTRAL>(
      new TaskError{&chain, &target, Eigen::VectorXd(n)});
  cost->AddParameterBlock(n);
  cost->SetNumResiduals(m);
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, q.data());
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  for (int j = 0; j < n; ++j) {
    if (std::isfinite(lower(j))) problem.SetParameterLowerBound(q.data(), j, lower(j));
    if (std::isfinite(upper(j))) problem.SetParameterUpperBound(q.data(), j, upper(j));
  }
  ceres::Solver::Options o;
  o.max_num_iterations = options.max_iterations;
  o.function_tolerance = options.function_tolerance;
  o.parameter_tolerance = options.parameter_tolerance;
  o.gradient_tolerance = 0;
  o.linear_solver_type = ceres::DENSE_QR;
  o.logging_type = ceres::SILENT;
  o.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(o, &problem, &summary);
  out.ceres_status = ceres::TerminationTypeToString(summary.termination_type);

  out.final_residual = ik_error(chain, target, q).norm();
  if (!(out.final_residual <= out.initial_residual)) {  // never return a worse posture
    q = out.result.q;
    out.final_residual = out.initial_residual;
  }
  IkResult measured = solve_position_ik(chain, target, q, none);
  measured.iterations = static_cast<int>(summary.iterations.size());
  measured.status = "refined by Ceres: " + out.ceres_status + " (" + summary.message + ")";
  out.result = measured;
  return out;
}

}  // namespace mimic::kinematics
