#include "tgmr_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/common/error.hpp"
#include "core/eval/time_alignment.hpp"
#include "core/sdk/model_file.hpp"

namespace mimic::tgmr {

using sdk::json_vector;
using sdk::to_json;

TgmrModel fit_model(const DemoSet& demos, const TgmrConfig& config, const sdk::Host& host) {
  const Alignment alignment = align_demonstrations(demos, config.alignment);
  TgmrModel m;
  m.dim = demos.dim();
  m.reference = alignment.reference;
  const Eigen::VectorXd& t = alignment.aligned.demos.front().t;
  m.duration = t(t.size() - 1) - t(0);
  m.goal = demos.mean_end();
  const Eigen::Index T = t.size();
  const auto M = static_cast<Eigen::Index>(alignment.aligned.size());
  if (M * T < config.em.num_states)
    throw Error(std::to_string(M * T) +
                " aligned samples for num_states = " + std::to_string(config.em.num_states));

  // ξ = [t; x; ẋ], ordered by time so that the time-split initialisation (k-bins on one
  // sequence) cuts the pooled samples into K equal time bins.
  Eigen::MatrixXd data(2 * m.dim + 1, M * T);
  for (Eigen::Index k = 0; k < T; ++k)
    for (Eigen::Index n = 0; n < M; ++n) {
      const auto& d = alignment.aligned.demos[static_cast<std::size_t>(n)];
      auto col = data.col(k * M + n);
      col(0) = t(k) - t(0);
      col.segment(1, m.dim) = d.position.col(k);
      col.segment(1 + m.dim, m.dim) = d.velocity.col(k);
    }
  m.num_samples = data.cols();

  math::EmOptions em = config.em;
  em.on_iteration = [&](int iteration, double ll) {
    host.progress("em", iteration, em.max_iterations, ll);
  };
  auto [gmm, report] = math::fit_gmm(data, em);
  m.gmm = std::move(gmm);
  m.iterations = report.iterations;
  m.log_likelihood = report.log_likelihood;
  m.workspace = sdk::workspace_box(config.box, demos);
  return m;
}

nlohmann::json model_to_json(const TgmrModel& m) {
  return {{"dim", m.dim},
          {"num_states", m.num_states()},
          {"priors", to_json(m.gmm.priors)},
          {"gaussians", to_json(m.gmm.components)},
          {"duration", m.duration},
          {"goal", to_json(m.goal)},
          {"workspace", to_json(m.workspace)},
          {"alignment", {{"reference_demo", m.reference + 1}}},
          {"fit",
           {{"iterations", m.iterations},
            {"log_likelihood", m.log_likelihood},
            {"num_samples", m.num_samples}}}};
}

TgmrModel model_from_json(const nlohmann::json& j) {
  TgmrModel m;
  m.dim = static_cast<int>(sdk::json_integer(j, "dim", 1, sdk::kMaxModelDim));
  const int K = static_cast<int>(sdk::json_integer(j, "num_states", 1, sdk::kMaxModelComponents));
  m.gmm.priors = json_vector(j, "priors", K);
  if (!(m.gmm.priors.array() >= 0).all() || std::abs(m.gmm.priors.sum() - 1.0) > 1e-6)
    throw Error("model: \"priors\" must be a probability vector", ErrorKind::io);
  m.gmm.components = sdk::json_gaussians(j, "gaussians", K, 2 * m.dim + 1);
  if (!j.contains("duration") || !j["duration"].is_number() || !(j["duration"].get<double>() > 0))
    throw Error("model: \"duration\" must be a number > 0", ErrorKind::io);
  m.duration = j["duration"].get<double>();
  m.goal = json_vector(j, "goal", m.dim);
  m.workspace = sdk::json_box(j, "workspace", m.dim);
  if (j.contains("alignment"))
    m.reference = static_cast<int>(sdk::json_integer_or(j["alignment"], "reference_demo", 1, 1,
                                                        std::numeric_limits<int>::max())) -
                  1;
  if (j.contains("fit")) {
    m.iterations = static_cast<int>(
        sdk::json_integer_or(j["fit"], "iterations", 0, 0, std::numeric_limits<int>::max()));
    m.log_likelihood = j["fit"].value("log_likelihood", 0.0);
    m.num_samples =
        sdk::json_integer_or(j["fit"], "num_samples", 0, 0, std::numeric_limits<int64_t>::max());
  }
  return m;
}

}  // namespace mimic::tgmr
