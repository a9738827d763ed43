#include "hmm_model.hpp"

#include <cmath>
#include <limits>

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
  j["states"] = to_json(m.hmm.states);
  j["occupancy"] = to_json(m.occupancy);
  j["workspace"] = to_json(m.workspace);
  j["workspace"]["demos_min_closest"] = m.demos_min_closest;
  j["workspace"]["demos_min_mixture"] = m.demos_min_mixture;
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
  j["bic_at_range_top"] = m.bic_at_range_top;
  j["end"] = {{"goal", to_json(m.goal)},
              {"end_occupancy", to_json(m.end_occupancy)},
              {"num_demos", m.num_demos},
              {"mean_duration", m.mean_duration}};
  if (m.sample_interval > 0) j["end"]["sample_interval"] = m.sample_interval;  // else unknown
  j["durations"] = {{"mean", to_json(m.durations.mean)}, {"stddev", to_json(m.durations.stddev)}};
  nlohmann::json refitted = nlohmann::json::array();
  for (const char r : m.refitted) refitted.push_back(r != 0);
  j["state_regression"] = {{"refitted", refitted},
                           {"ridge_of_em", to_json(m.refit_ridge)},
                           {"em_log_likelihood", m.em_log_likelihood}};
  return j;
}

HmmModel model_from_json(const nlohmann::json& j) {
  HmmModel m;
  m.dim = static_cast<int>(sdk::json_integer(j, "dim", 1, sdk::kMaxModelDim));
  const int K = static_cast<int>(sdk::json_integer(j, "num_states", 1, sdk::kMaxModelComponents));
  const int d = 2 * m.dim;
  m.hmm.prior = json_vector(j, "prior", K);
  m.hmm.transition = json_matrix(j, "transition", K, K);
  m.hmm.states = sdk::json_gaussians(j, "states", K, d);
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
  m.workspace = sdk::json_box(j, "workspace", m.dim);
  for (const char* key : {"demos_min_closest", "demos_min_mixture"})
    if (!j["workspace"].contains(key) || !j["workspace"][key].is_number())
      throw Error(std::string("model: workspace has no number \"") + key + "\"", ErrorKind::io);
  m.demos_min_closest = j["workspace"]["demos_min_closest"].get<double>();
  m.demos_min_mixture = j["workspace"]["demos_min_mixture"].get<double>();
  if (j.contains("fit")) {
    m.iterations = static_cast<int>(
        sdk::json_integer_or(j["fit"], "iterations", 0, 0, std::numeric_limits<int>::max()));
    m.log_likelihood = j["fit"].value("log_likelihood", 0.0);
    m.num_samples =
        sdk::json_integer_or(j["fit"], "num_samples", 0, 0, std::numeric_limits<int64_t>::max());
  }
  if (j.contains("bic") && j["bic"].is_array())
    for (const auto& b : j["bic"])
      m.bic.push_back(
          {static_cast<int>(sdk::json_integer_or(b, "num_states", 0, 0, sdk::kMaxModelComponents)),
           b.value("bic", 0.0), b.value("log_likelihood", 0.0),
           static_cast<int>(
               sdk::json_integer_or(b, "iterations", 0, 0, std::numeric_limits<int>::max()))});
  m.bic_at_range_top = j.value("bic_at_range_top", false);
  if (!j.contains("end") || !j["end"].is_object())
    throw Error("model: no \"end\" object (the goal and the states' end occupancy)", ErrorKind::io);
  const auto& end = j["end"];
  m.goal = json_vector(end, "goal", m.dim);
  m.end_occupancy = json_vector(end, "end_occupancy", K);
  if ((m.end_occupancy.array() < 0).any() || std::abs(m.end_occupancy.sum() - 1.0) > 1e-6)
    throw Error("model: \"end_occupancy\" must be a probability vector", ErrorKind::io);
  if (!end.contains("num_demos") || !end["num_demos"].is_number_integer() ||
      end["num_demos"].get<int64_t>() < 1 || end["num_demos"].get<int64_t>() > 1000000000)
    throw Error("model: end.num_demos must be an integer in [1, 1e9]", ErrorKind::io);
  m.num_demos = end["num_demos"].get<int>();
  if (!end.contains("mean_duration") || !end["mean_duration"].is_number() ||
      !(end["mean_duration"].get<double>() > 0) ||
      !std::isfinite(end["mean_duration"].get<double>()))
    throw Error("model: end.mean_duration must be a number > 0", ErrorKind::io);
  m.mean_duration = end["mean_duration"].get<double>();
  // The forward variable's β = K / T̄ reads the sample count: it is part of the model here.
  if (m.num_samples < m.num_demos)
    throw Error("model: fit.num_samples must be an integer >= end.num_demos", ErrorKind::io);
  if (end.contains("sample_interval")) {
    // No interval is longer than the demonstrations' total duration, mean_duration · num_demos.
    if (!end["sample_interval"].is_number() || !(end["sample_interval"].get<double>() > 0) ||
        !(end["sample_interval"].get<double>() <= m.mean_duration * m.num_demos))
      throw Error(
          "model: end.sample_interval must be a number in (0, end.mean_duration · end.num_demos] "
          "(s)",
          ErrorKind::io);
    m.sample_interval = end["sample_interval"].get<double>();
  } else if (m.num_samples > m.num_demos) {  // a file from before forward_time: the mean interval
    m.sample_interval =
        m.mean_duration * m.num_demos / static_cast<double>(m.num_samples - m.num_demos);
  }
  if (!j.contains("durations") || !j["durations"].is_object())
    throw Error("model: no \"durations\" object (the states' durations)", ErrorKind::io);
  m.durations.mean = json_vector(j["durations"], "mean", K);
  m.durations.stddev = json_vector(j["durations"], "stddev", K);
  if ((m.durations.mean.array() < 0).any() || !(m.durations.stddev.array() > 0).all())
    throw Error("model: durations need means >= 0 and spreads > 0", ErrorKind::io);
  if (!j.contains("state_regression") || !j["state_regression"].is_object())
    throw Error("model: no \"state_regression\" object (the states refitted after EM)",
                ErrorKind::io);
  const auto& regression = j["state_regression"];
  if (!regression.contains("refitted") || !regression["refitted"].is_array() ||
      regression["refitted"].size() != static_cast<std::size_t>(K))
    throw Error(
        "model: state_regression.refitted must be an array of " + std::to_string(K) + " booleans",
        ErrorKind::io);
  for (const auto& r : regression["refitted"]) {
    if (!r.is_boolean())
      throw Error("model: state_regression.refitted must hold booleans", ErrorKind::io);
    m.refitted.push_back(r.get<bool>() ? 1 : 0);
  }
  m.refit_ridge = json_vector(regression, "ridge_of_em", K);
  if ((m.refit_ridge.array() < 0).any())
    throw Error("model: state_regression.ridge_of_em must be >= 0", ErrorKind::io);
  m.em_log_likelihood =
      regression.contains("em_log_likelihood") && regression["em_log_likelihood"].is_number()
          ? regression["em_log_likelihood"].get<double>()
          : std::numeric_limits<double>::quiet_NaN();  // written as null
  return m;
}

}  // namespace mimic::hmm
