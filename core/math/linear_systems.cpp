#include "core/math/linear_systems.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <numeric>
#include <string>

#include "core/common/error.hpp"
#include "core/math/gmr.hpp"

namespace mimic::math {
namespace {

std::vector<int> range(int first, int count) {
  std::vector<int> v(static_cast<size_t>(count));
  std::iota(v.begin(), v.end(), first);
  return v;
}

void check_state(const Gaussian& g, int D, const char* who) {
  if (D < 1 || g.mean.size() != 2 * D || g.covariance.rows() != 2 * D ||
      g.covariance.cols() != 2 * D) {
    throw Error(std::string(who) +
                ": expected a Gaussian over [x; xd] with 2D = " + std::to_string(2 * D) +
                " dimensions, got mean " + std::to_string(g.mean.size()) + ", covariance " +
                std::to_string(g.covariance.rows()) + " x " + std::to_string(g.covariance.cols()));
  }
}

}  // namespace

// Eq. (2): A = Σ^ẋx (Σ^x)⁻¹, b = μ^ẋ - A μ^x; poles eig(A); equilibrium -A⁻¹ b.
BasicSystem basic_system(const Gaussian& g, int D) {
  check_state(g, D, "basic_system");
  const Gmr velocity({g}, range(0, D), range(D, D));  // ẋ̂(x)
  BasicSystem s;
  s.A = velocity.A(0);
  s.b = velocity.b(0);
  s.poles = s.A.eigenvalues();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(s.A);
  const auto& sv = svd.singularValues();
  if (sv(0) > 0.0 && sv(sv.size() - 1) / sv(0) > kEquilibriumMinRcond) {
    s.equilibrium = Eigen::VectorXd(-s.A.partialPivLu().solve(s.b));
  }
  return s;
}

// Appendix A: ẍ = C ẋ + C' x + C'' with C = κP M' - κV I, C' = κV A - κP I, C'' = κV b + κP v'.
ExtendedSystem extended_system(const Gaussian& g, int D, double kp, double kv, double dt) {
  check_state(g, D, "extended_system");
  if (!(dt > 0.0)) throw Error("extended_system: dt = " + std::to_string(dt) + " (need > 0)");
  const Gmr velocity({g}, range(0, D), range(D, D));  // ẋ̂ = A x + b
  const Gmr position({g}, range(D, D), range(0, D));  // x̂ = M' ẋ + v'
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(D, D);
  const Eigen::MatrixXd C = kp * position.A(0) - kv * I;
  const Eigen::MatrixXd C1 = kv * velocity.A(0) - kp * I;
  const Eigen::VectorXd C2 = kv * velocity.b(0) + kp * position.b(0);

  ExtendedSystem s;
  s.state_matrix = Eigen::MatrixXd::Zero(2 * D, 2 * D);
  s.state_matrix.topRightCorner(D, D) = I;
  s.state_matrix.bottomLeftCorner(D, D) = C1;
  s.state_matrix.bottomRightCorner(D, D) = C;
  s.offset = Eigen::VectorXd::Zero(2 * D);
  s.offset.tail(D) = C2;
  s.poles_continuous = s.state_matrix.eigenvalues();

  // Semi-implicit Euler: v ← v + Δt ẍ, x ← x + Δt v (derivation in the header).
  const Eigen::MatrixXd damped = I + dt * C;
  s.discrete_matrix.resize(2 * D, 2 * D);
  s.discrete_matrix.topLeftCorner(D, D) = I + dt * dt * C1;
  s.discrete_matrix.topRightCorner(D, D) = dt * damped;
  s.discrete_matrix.bottomLeftCorner(D, D) = dt * C1;
  s.discrete_matrix.bottomRightCorner(D, D) = damped;
  s.discrete_offset.resize(2 * D);
  s.discrete_offset.head(D) = dt * dt * C2;
  s.discrete_offset.tail(D) = dt * C2;
  s.poles_discrete = s.discrete_matrix.eigenvalues();
  return s;
}

std::vector<BasicSystem> basic_systems(const std::vector<Gaussian>& states, int D) {
  std::vector<BasicSystem> out;
  out.reserve(states.size());
  for (const auto& g : states) out.push_back(basic_system(g, D));
  return out;
}

std::vector<ExtendedSystem> extended_systems(const std::vector<Gaussian>& states, int D, double kp,
                                             double kv, double dt) {
  std::vector<ExtendedSystem> out;
  out.reserve(states.size());
  for (const auto& g : states) out.push_back(extended_system(g, D, kp, kv, dt));
  return out;
}

bool is_stable_continuous(const Eigen::VectorXcd& poles) noexcept {
  return (poles.real().array() < 0.0).all();
}

bool is_stable_discrete(const Eigen::VectorXcd& poles) noexcept {
  return (poles.cwiseAbs().array() < 1.0).all();
}

}  // namespace mimic::math
