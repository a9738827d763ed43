#include "hmm_model.hpp"

#include <cmath>

#include "core/common/error.hpp"
#include "core/math/gaussian.hpp"
#include "core/sdk/model_file.hpp"

namespace mimic::hmm {

using sdk::json_matrix;
using sdk::json_vector;
using sdk::to_json;

nlohmann::json model_to_json(const HmmModel& m) {
  nlohmann::json j;
  j["dim"] = m.dim;
  j["num_states"] = m.num_states();
  j["prior"] = to_json(m.hmm.prior);
  j["transition"] = to_json(m.hmm.transition);
  nlohmann::json states = nlohmann::json::array();
  for (const auto& g : m.hmm.states)
    states.push_back({{"mean", to_json(g.mean)}, {"covariance", to_json(g.covariance)}});
  j["states"] = states;
  j["occupancy"] = to_json(m.occupancy);
  j["workspace"] = {{"lower", to_json(m.workspace.lower)},
                    {"upper", to_json(m.workspace.upper)},
                    {"demos_min_closest", m.demos_min_closest},
                    {"demos_min_mixture", m.demos_min_mixture}};
  j["fit"] = {{"iterations", m.iterations},
              {"log_likelihood", m.log_likelihood},
              {"num_samples", m.num_samples}};
  nlohmann::json bic = nlohmann::json::array();
  for (const auto& b : m.bic)
    bic.push_back({{"num_states", b.num_states},
                   {"bic", b.bic},
                   {"log_likelihood", b.log_likelihood},
                   {"iterations", b.iterations}});
  j["bic"] = bic;
  return j;
}

HmmModel model_from_json(const nlohmann::json& j) {
  HmmModel m;
  if (!j.contains("dim") || !j["dim"].is_number_integer() || j["dim"].get<int>() < 1)
    throw Error("model: \"dim\" must be an integer >= 1", ErrorKind::io);
  if (!j.contains("num_states") || !j["num_states"].is_number_integer() ||
      j["num_states"].get<int>() < 1)
    throw Error("model: \"num_states\" must be an integer >= 1", ErrorKind::io);
  m.dim = j["dim"].get<int>();
  const int K = j["num_states"].get<int>();
  const int d = 2 * m.dim;
  m.hmm.prior = json_vector(j, "prior", K);
  m.hmm.transition = json_matrix(j, "transition", K, K);
  if (!j.contains("states") || !j["states"].is_array() || static_cast<int>(j["states"].size()) != K)
    throw Error("model: \"states\" must hold num_states entries", ErrorKind::io);
  for (int i = 0; i < K; ++i) {
    const auto& s = j["states"][static_cast<std::size_t>(i)];
    math::Gaussian g{json_vector(s, "mean", d), json_matrix(s, "covariance", d, d)};
    try {
      math::GaussianDensity check(g);  // SPD, finite, symmetric
    } catch (const Error& e) {
      throw Error("model: state " + std::to_string(i + 1) + ": " + e.what(), ErrorKind::io);
    }
    m.hmm.states.push_back(std::move(g));
  }
  auto stochastic = [](const Eigen::VectorXd& p) {
    return (p.array() >= 0).all() && std::abs(p.sum() - 1.0) < 1e-6;
  };
  if (!stochastic(m.hmm.prior))
    throw Error("model: \"prior\" must be a probability vector", ErrorKind::io);
  for (int i = 0; i < K; ++i)
    if (!stochastic(m.hmm.transition.row(i).transpose()))
      throw Error("model: \"transition\" row " + std::to_string(i + 1) + " must sum to 1",
                  ErrorKind::io);
  m.occupancy = json_vector(j, "occupancy", K);
  if (!j.contains("workspace")) throw Error("model: no \"workspace\"", ErrorKind::io);
  m.workspace.lower = json_vector(j["workspace"], "lower", m.dim);
  m.workspace.upper = json_vector(j["workspace"], "upper", m.dim);
  for (const char* key : {"demos_min_closest", "demos_min_mixture"})
    if (!j["workspace"].contains(key) || !j["workspace"][key].is_number())
      throw Error(std::string("model: workspace has no number \"") + key + "\"", ErrorKind::io);
  for (int d = 0; d < m.dim; ++d)
    if (!(m.workspace.lower(d) < m.workspace.upper(d)))
      throw Error("model: workspace lower bound must be below the upper bound in dimension " +
                      std::to_string(d + 1),
                  ErrorKind::io);
  m.demos_min_closest = j["workspace"]["demos_min_closest"].get<double>();
  m.demos_min_mixture = j["workspace"]["demos_min_mixture"].get<double>();
  if (j.contains("fit")) {
    m.iterations = j["fit"].value("iterations", 0);
    m.log_likelihood = j["fit"].value("log_likelihood", 0.0);
    m.num_samples = j["fit"].value("num_samples", int64_t{0});
  }
  if (j.contains("bic") && j["bic"].is_array())
    for (const auto& b : j["bic"])
      m.bic.push_back({b.value("num_states", 0), b.value("bic", 0.0),
                       b.value("log_likelihood", 0.0), b.value("iterations", 0)});
  return m;
}

}  // namespace mimic::hmm
