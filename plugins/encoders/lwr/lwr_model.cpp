#include "lwr_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/common/error.hpp"
#include "core/sdk/model_file.hpp"

namespace mimic::lwr {

int LwrModel::demo_of(Eigen::Index n) const {
  const auto it = std::upper_bound(demo_first.begin(), demo_first.end(), static_cast<int>(n));
  return static_cast<int>(it - demo_first.begin()) - 1;
}

double LwrModel::log_peak() const {
  return -0.5 * dim * std::log(2.0 * std::numbers::pi) - bandwidth.array().log().sum();
}

nlohmann::json model_to_json(const LwrModel& m) {
  nlohmann::json demo_first = nlohmann::json::array();
  for (const int f : m.demo_first) demo_first.push_back(f);
  return {{"dim", m.dim},
          {"num_samples", m.num_samples()},
          {"positions", sdk::to_json(Eigen::MatrixXd(m.positions.transpose()))},  // N rows of D
          {"velocities", sdk::to_json(Eigen::MatrixXd(m.velocities.transpose()))},
          {"demo_first", demo_first},
          {"bandwidth", sdk::to_json(m.bandwidth)},
          {"workspace", sdk::to_json(m.workspace)},
          {"log_likelihood_min", m.log_likelihood_min},
          {"bandwidth_fit",
           {{"fitted", m.fit.fitted},
            {"cross_validation", m.fit.cross_validation},
            {"initial_error", m.fit.initial_error},
            {"final_error", m.fit.final_error},
            {"iterations", m.fit.iterations}}}};
}

LwrModel model_from_json(const nlohmann::json& j) {
  LwrModel m;
  m.dim = static_cast<int>(sdk::json_integer(j, "dim", 1, sdk::kMaxModelDim));
  const int N =
      static_cast<int>(sdk::json_integer(j, "num_samples", 1, std::numeric_limits<int>::max()));
  m.positions = sdk::json_matrix(j, "positions", N, m.dim).transpose();
  m.velocities = sdk::json_matrix(j, "velocities", N, m.dim).transpose();
  m.bandwidth = sdk::json_vector(j, "bandwidth", m.dim);
  if (!(m.bandwidth.array() > 0).all())
    throw Error("model: \"bandwidth\" must be > 0 in every dimension", ErrorKind::io);
  if (!j.contains("demo_first") || !j["demo_first"].is_array() || j["demo_first"].size() < 2)
    throw Error("model: \"demo_first\" must list each demonstration's first sample and N",
                ErrorKind::io);
  for (const auto& f : j["demo_first"]) {
    if (!f.is_number_integer() || f.get<int64_t>() < 0 || f.get<int64_t>() > N)
      throw Error("model: \"demo_first\" must hold integers in [0, num_samples]", ErrorKind::io);
    m.demo_first.push_back(static_cast<int>(f.get<int64_t>()));
  }
  if (m.demo_first.front() != 0 || m.demo_first.back() != N ||
      !std::is_sorted(m.demo_first.begin(), m.demo_first.end()))
    throw Error("model: \"demo_first\" must rise from 0 to num_samples", ErrorKind::io);
  m.workspace = sdk::json_box(j, "workspace", m.dim);
  if (!j.contains("log_likelihood_min") || !j["log_likelihood_min"].is_number())
    throw Error("model: no number \"log_likelihood_min\"", ErrorKind::io);
  m.log_likelihood_min = j["log_likelihood_min"].get<double>();
  if (j.contains("bandwidth_fit")) {
    const auto& f = j["bandwidth_fit"];
    m.fit.fitted = f.value("fitted", false);
    m.fit.cross_validation = f.value("cross_validation", "");
    m.fit.initial_error = f.value("initial_error", 0.0);
    m.fit.final_error = f.value("final_error", 0.0);
    m.fit.iterations = static_cast<int>(
        sdk::json_integer_or(f, "iterations", 0, 0, std::numeric_limits<int>::max()));
  }
  return m;
}

}  // namespace mimic::lwr
