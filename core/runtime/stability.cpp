#include "core/runtime/stability.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include "core/common/error.hpp"
#include "core/math/linear_systems.hpp"
#include "core/runtime/json_values.hpp"

namespace mimic {

namespace {

nlohmann::json poles_json(const Eigen::VectorXcd& p) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < p.size(); ++i) a.push_back({p(i).real(), p(i).imag()});
  return a;
}

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

Eigen::MatrixXd matrix_from(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols,
                            const std::string& what) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != rows)
    throw Error(what + ": expected " + std::to_string(rows) + " rows");
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const auto& row = j[static_cast<std::size_t>(r)];
    if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != cols)
      throw Error(what + ": expected " + std::to_string(cols) + " columns");
    for (Eigen::Index c = 0; c < cols; ++c) {
      const auto& x = row[static_cast<std::size_t>(c)];
      if (!x.is_number()) throw Error(what + ": expected numbers");
      m(r, c) = x.get<double>();
    }
  }
  return m;
}

Eigen::VectorXd vector_from(const nlohmann::json& j, Eigen::Index n, const std::string& what) {
  if (!j.is_array() || static_cast<Eigen::Index>(j.size()) != n)
    throw Error(what + ": expected " + std::to_string(n) + " numbers");
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& x = j[static_cast<std::size_t>(i)];
    if (!x.is_number()) throw Error(what + ": expected numbers");
    v(i) = x.get<double>();
  }
  return v;
}

/// The extended system of one state at stiffness kp.
nlohmann::json extended(const LinearState& st, double kp, const StabilitySettings& s) {
  const Eigen::Index D = st.A.rows();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(D, D);
  const Eigen::MatrixXd C = kp * st.Q - s.kv * I;
  const Eigen::MatrixXd Cp = s.kv * st.A + kp * (st.P - I);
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

StabilitySettings stability_settings(ControllerHandle& controller, double dt) {
  StabilitySettings s;
  s.dt = dt;
  if (const auto g = controller.gain_range(dt)) {
    s.kv = g->kv_max;
    s.kp_max = g->kp_max;
    s.gains_from = "controller '" + controller.id() + "' (" MIMIC_EXT_CONTROLLER_GAIN_RANGE ")";
  } else {
    s.kv = 1.0 / dt;
    s.kp_max = 0.0;
    s.gains_from = "assumed κV = 1/Δt, κP = 0: controller '" + controller.id() +
                   "' offers no " MIMIC_EXT_CONTROLLER_GAIN_RANGE;
  }
  return s;
}

nlohmann::json stability_report(const std::vector<LinearState>& states,
                                const StabilitySettings& s) {
  nlohmann::json out;
  out["dt"] = s.dt;
  out["kv"] = s.kv;
  out["kp_max"] = s.kp_max;
  out["gains_from"] = s.gains_from;
  out["states"] = nlohmann::json::array();
  int index = 0;
  for (const LinearState& st : states) {
    ++index;
    const Eigen::Index D = st.A.rows();
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(st.A, false).eigenvalues();
    // Equilibrium of Eq. (2): A x* + b = 0, where A is well-conditioned.
    nlohmann::json equilibrium;
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(st.A);
    const auto sv = svd.singularValues();
    if (D > 0 && sv(0) > 0 && sv(D - 1) / sv(0) > math::kEquilibriumMinRcond)
      equilibrium = vector_json(st.A.partialPivLu().solve(-st.b));
    nlohmann::json j;
    j["state"] = index;
    j["basic"] = {{"poles", poles_json(poles)},
                  {"stable", math::is_stable_continuous(poles)},
                  {"equilibrium", equilibrium}};
    j["extended"] = nlohmann::json::array({extended(st, 0.0, s), extended(st, s.kp_max, s)});
    out["states"].push_back(j);
  }
  return out;
}

nlohmann::json state_space_json(const std::vector<LinearState>& states,
                                const StabilitySettings& s) {
  nlohmann::json j;
  j["format"] = "mimic.state_space";
  j["version"] = 1;
  j["dim"] = states.empty() ? 0 : states.front().A.rows();
  j["gains"] = {{"dt", s.dt}, {"kv", s.kv}, {"kp_max", s.kp_max}, {"from", s.gains_from}};
  j["states"] = nlohmann::json::array();
  for (const LinearState& st : states)
    j["states"].push_back({{"weight", st.weight},
                           {"mean", vector_json(st.mean)},
                           {"covariance", matrix_json(st.covariance)},
                           {"A", matrix_json(st.A)},
                           {"b", vector_json(st.b)},
                           {"P", matrix_json(st.P)},
                           {"Q", matrix_json(st.Q)},
                           {"r", vector_json(st.r)}});
  return j;
}

std::pair<std::vector<LinearState>, StabilitySettings> state_space_from_json(
    const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || j.value("format", "") != "mimic.state_space" || j.value("version", 0) != 1)
    throw Error(where + ": not a mimic.state_space version 1 document");
  const auto& g = j.at("gains");
  StabilitySettings s;
  if (!g.is_object() || !g.contains("dt") || !g.contains("kv") || !g.contains("kp_max"))
    throw Error(where + ": gains: expected dt, kv and kp_max");
  s.dt = g["dt"].get<double>();
  s.kv = g["kv"].get<double>();
  s.kp_max = g["kp_max"].get<double>();
  s.gains_from = g.value("from", "");
  if (!(s.dt > 0)) throw Error(where + ": gains.dt must be > 0");
  const auto D = j.at("dim").get<Eigen::Index>();
  if (D < 1) throw Error(where + ": dim must be >= 1");
  std::vector<LinearState> states;
  int i = 0;
  for (const auto& sj : j.at("states")) {
    const std::string at = where + ": states[" + std::to_string(i++) + "]";
    LinearState st;
    st.weight = sj.value("weight", 0.0);
    st.mean = vector_from(sj.at("mean"), 2 * D, at + ".mean");
    st.covariance = matrix_from(sj.at("covariance"), 2 * D, 2 * D, at + ".covariance");
    st.A = matrix_from(sj.at("A"), D, D, at + ".A");
    st.b = vector_from(sj.at("b"), D, at + ".b");
    st.P = matrix_from(sj.at("P"), D, D, at + ".P");
    st.Q = matrix_from(sj.at("Q"), D, D, at + ".Q");
    st.r = vector_from(sj.at("r"), D, at + ".r");
    states.push_back(std::move(st));
  }
  return {std::move(states), s};
}

}  // namespace mimic
