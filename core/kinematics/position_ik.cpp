#include "core/kinematics/position_ik.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/common/error.hpp"

namespace mimic::kinematics {

namespace {

int task_dim(const IkTarget& t) { return t.orientation ? 6 : 3; }

void check(const KinematicChain& chain, const IkTarget& target, const Eigen::VectorXd& q) {
  if (q.size() != chain.num_joints())
    throw Error("inverse kinematics " + chain.base() + " -> " + chain.tip() + ": start has " +
                    std::to_string(q.size()) + " joint values, the chain has " +
                    std::to_string(chain.num_joints()),
                ErrorKind::argument);
  if (!target.position.allFinite() || !q.allFinite() ||
      (target.orientation && !target.orientation->coeffs().allFinite()) ||
      !(target.orientation_weight > 0) || !std::isfinite(target.orientation_weight))
    throw Error("inverse kinematics " + chain.base() + " -> " + chain.tip() +
                    ": the target, the start and the orientation weight (> 0) must be finite",
                ErrorKind::argument);
}

}  // namespace

Eigen::VectorXd ik_error(const KinematicChain& chain, const IkTarget& target,
                         const Eigen::VectorXd& q) {
  const Eigen::Isometry3d T = chain.forward(q);
  Eigen::VectorXd e(task_dim(target));
  e.head<3>() = target.position - T.translation();
  if (target.orientation) {
    const Eigen::AngleAxisd aa(target.orientation->normalized().toRotationMatrix() *
                               T.linear().transpose());
    e.tail<3>() = target.orientation_weight * aa.angle() * aa.axis();
  }
  return e;
}

namespace {

/// The k-th point (k >= 1) of the Halton sequence in the box [lower, upper] (bases 2, 3, 5, ...).
Eigen::VectorXd halton_point(int k, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  Eigen::VectorXd q(lower.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const int base = kPrimes[j % 16];
    double f = 1, u = 0;
    for (int i = k; i > 0; i /= base) {
      f /= base;
      u += f * (i % base);
    }
    const double lo = std::isfinite(lower(j)) ? lower(j) : -3.14159;
    const double hi = std::isfinite(upper(j)) ? upper(j) : 3.14159;
    q(j) = lo + u * (hi - lo);
  }
  return q;
}

IkResult solve_from(const KinematicChain& chain, const IkTarget& target, const Eigen::VectorXd& q0,
                    const IkOptions& options) {
  const int m = task_dim(target), n = chain.num_joints();
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  DampedLeastSquares dls(m, n, options.dls);
  Jacobian J(6, n);
  Eigen::MatrixXd Jw(m, n);
  Eigen::VectorXd dq(n);
  IkResult r;
  r.q = q0.cwiseMax(lower).cwiseMin(upper);
  const auto measure = [&](const Eigen::VectorXd& e) {
    r.position_error = e.head<3>().norm();
    r.orientation_error = m == 6 ? e.tail<3>().norm() / target.orientation_weight : 0.0;
    r.converged = r.position_error <= options.position_tolerance &&
                  r.orientation_error <= options.orientation_tolerance;
  };
  Eigen::VectorXd e = ik_error(chain, target, r.q);
  measure(e);
  std::vector<char> frozen(static_cast<std::size_t>(n));
  bool progress = true, finite = true;
  while (!r.converged && r.iterations < options.max_iterations) {
    chain.jacobian(r.q, J);
    Jw.topRows(3) = J.topRows(3);
    if (m == 6) Jw.bottomRows(3) = target.orientation_weight * J.bottomRows(3);
    // The clamping loop: a joint at a limit that the step would push beyond is taken out of
    // the problem (its column zeroed) and the step solved again for the others.
    std::fill(frozen.begin(), frozen.end(), 0);
    for (int pass = 0; pass <= n; ++pass) {
      if (!dls.solve(Jw, e, nullptr, dq)) {
        finite = false;
        break;
      }
      bool newly = false;
      for (int j = 0; j < n; ++j) {
        const auto k = static_cast<std::size_t>(j);
        if (frozen[k]) continue;
        if ((r.q(j) <= lower(j) && dq(j) < 0) || (r.q(j) >= upper(j) && dq(j) > 0)) {
          frozen[k] = 1;
          Jw.col(j).setZero();
          newly = true;
        }
      }
      if (!newly) break;
    }
    if (!finite) break;
    // Backtracking: the full step, or the largest of its halvings that lowers the error.
    progress = false;
    const double before = e.norm();
    for (double alpha = 1.0; alpha > 1e-6; alpha *= 0.5) {
      const Eigen::VectorXd q_try = (r.q + alpha * dq).cwiseMax(lower).cwiseMin(upper);
      const Eigen::VectorXd e_try = ik_error(chain, target, q_try);
      if (e_try.norm() < before) {
        r.q = q_try;
        e = e_try;
        progress = true;
        break;
      }
    }
    ++r.iterations;
    measure(e);
    if (!progress) break;  // a local minimum within the limits (or a singularity)
  }
  r.status = r.converged ? "converged"
             : !finite   ? "stopped: the Jacobian or the error is not finite"
             : !progress ? "stopped: no step lowers the error (a local minimum within the joint "
                           "limits, or a singularity)"
                         : "stopped: " + std::to_string(options.max_iterations) + " iterations";
  return r;
}

}  // namespace

IkResult solve_position_ik(const KinematicChain& chain, const IkTarget& target,
                           const Eigen::VectorXd& q0, const IkOptions& options) {
  check(chain, target, q0);
  IkResult best = solve_from(chain, target, q0, options);
  const Eigen::VectorXd lower = chain.lower_limits(), upper = chain.upper_limits();
  const auto cost = [&](const IkResult& r) {
    return r.position_error + target.orientation_weight * r.orientation_error;
  };
  int iterations = best.iterations;
  for (int k = 1; k <= options.restarts && !best.converged; ++k) {
    IkResult r = solve_from(chain, target, halton_point(k, lower, upper), options);
    iterations += r.iterations;
    if (r.converged || cost(r) < cost(best)) best = std::move(r);
  }
  best.iterations = iterations;
  return best;
}

}  // namespace mimic::kinematics
