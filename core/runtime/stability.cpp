#include "core/runtime/stability.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "core/common/error.hpp"
#include "core/math/linear_systems.hpp"

namespace mimic {

namespace {

nlohmann::json poles_json(const Eigen::VectorXcd& p) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < p.size(); ++i) a.push_back({p(i).real(), p(i).imag()});
  return a;
}

math::Gaussian gaussian_of(const nlohmann::json& g, int d) {
  math::Gaussian out;
  out.mean.resize(d);
  out.covariance.resize(d, d);
  for (int i = 0; i < d; ++i) {
    out.mean(i) = g.at("mean").at(static_cast<std::size_t>(i)).get<double>();
    for (int j = 0; j < d; ++j)
      out.covariance(i, j) = g.at("covariance")
                                 .at(static_cast<std::size_t>(i))
                                 .at(static_cast<std::size_t>(j))
                                 .get<double>();
  }
  return out;
}

/// The extended system of one state for an affine target x̂ = P x + Q ẋ + r.
nlohmann::json extended(const math::BasicSystem& basic, const Eigen::MatrixXd& P,
                        const Eigen::MatrixXd& Q, double kp, const StabilitySettings& s) {
  const Eigen::Index D = basic.A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(D, D);
  const Eigen::MatrixXd C = kp * Q - s.kv * I;
  const Eigen::MatrixXd Cp = s.kv * basic.A + kp * (P - I);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(2 * D, 2 * D);  // acts on [x; ẋ]
  M.topRightCorner(D, D) = I;
  M.bottomLeftCorner(D, D) = Cp;
  M.bottomRightCorner(D, D) = C;
  // Semi-implicit Euler: v' = v + dt (C v + C' x); x' = x + dt v'.
  const double dt = s.dt;
  Eigen::MatrixXd Phi(2 * D, 2 * D);
  Phi.topLeftCorner(D, D) = I + dt * dt * Cp;
  Phi.topRightCorner(D, D) = dt * (I + dt * C);
  Phi.bottomLeftCorner(D, D) = dt * Cp;
  Phi.bottomRightCorner(D, D) = I + dt * C;
  const Eigen::VectorXcd pc = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
  const Eigen::VectorXcd pd = Eigen::EigenSolver<Eigen::MatrixXd>(Phi, false).eigenvalues();
  return {{"kp", kp},
          {"continuous", {{"poles", poles_json(pc)}, {"stable", math::is_stable_continuous(pc)}}},
          {"discrete", {{"poles", poles_json(pd)}, {"stable", math::is_stable_discrete(pd)}}}};
}

}  // namespace

nlohmann::json stability_report(const nlohmann::json& inspect, const StabilitySettings& s) {
  nlohmann::json out;
  out["dt"] = s.dt;
  out["kv"] = s.kv;
  out["kp_max"] = s.kp_max;
  out["target_position"] = s.target_position;
  out["states"] = nlohmann::json::array();
  if (!inspect.contains("dim") || !inspect.contains("gaussians")) return out;
  const int D = inspect["dim"].get<int>();
  int index = 0;
  for (const auto& gj : inspect["gaussians"]) {
    ++index;
    const math::Gaussian g = gaussian_of(gj, 2 * D);
    const math::BasicSystem basic = math::basic_system(g, D);
    // GMR of x given ẋ for this state: M' = Σ^xẋ (Σ^ẋ)⁻¹.
    const Eigen::MatrixXd Sxv = g.covariance.topRightCorner(D, D);
    const Eigen::MatrixXd Svv = g.covariance.bottomRightCorner(D, D);
    const Eigen::MatrixXd Mp = Svv.llt().solve(Sxv.transpose()).transpose();
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(D, D), Q = Eigen::MatrixXd::Zero(D, D);
    if (s.target_position == "gmr_on_velocity") {
      Q = Mp;
    } else if (s.target_position == "gmr_on_desired_velocity") {
      P = Mp * basic.A;
    } else if (s.target_position != "weighted_centers") {
      throw Error("stability: unknown target_position '" + s.target_position + "'");
    }
    nlohmann::json st;
    st["state"] = index;
    st["basic"] = {{"poles", poles_json(basic.poles)},
                   {"stable", math::is_stable_continuous(basic.poles)},
                   {"equilibrium", basic.equilibrium ? nlohmann::json(std::vector<double>(
                                                           basic.equilibrium->data(),
                                                           basic.equilibrium->data() + D))
                                                     : nlohmann::json()}};
    st["extended"] =
        nlohmann::json::array({extended(basic, P, Q, 0.0, s), extended(basic, P, Q, s.kp_max, s)});
    out["states"].push_back(st);
  }
  return out;
}

}  // namespace mimic
