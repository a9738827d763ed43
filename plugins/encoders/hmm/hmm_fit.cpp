#include "hmm_fit.hpp"

#include <limits>
#include <sstream>
#include <string>

#include "core/common/error.hpp"
#include "core/math/bic.hpp"
#include "core/math/forward_backward.hpp"
#include "core/math/gaussian.hpp"
#include "core/math/held_out_regression.hpp"
#include "hmm_retrieval.hpp"

namespace mimic::hmm {

std::vector<Eigen::MatrixXd> joint_sequences(const DemoSet& demos) {
  std::vector<Eigen::MatrixXd> out;
  for (const auto& d : demos.demos) {
    Eigen::MatrixXd xi(2 * d.dim(), d.length());
    xi.topRows(d.dim()) = d.position;
    xi.bottomRows(d.dim()) = d.velocity;
    out.push_back(std::move(xi));
  }
  return out;
}

namespace {

struct Fitted {
  math::Hmm hmm;
  math::FitReport report;
};

Fitted fit_one(const std::vector<Eigen::MatrixXd>& sequences, const HmmConfig& config, int K,
               const sdk::Host& host) {
  math::HmmOptions o = config.em;
  o.num_states = K;
  o.on_iteration = [&](int iteration, double ll) {
    host.progress("baum_welch", iteration, o.max_iterations, ll);
  };
  auto [hmm, report] = math::fit_hmm(sequences, o);
  return {std::move(hmm), std::move(report)};
}

}  // namespace

HmmModel fit_model(const DemoSet& demos, const HmmConfig& config, const sdk::Host& host) {
  if (demos.empty()) throw Error("no demonstrations");
  const auto sequences = joint_sequences(demos);
  int64_t N = 0;
  for (const auto& s : sequences) N += s.cols();

  HmmModel m;
  m.dim = demos.dim();
  m.num_samples = N;
  Fitted best;
  if (config.num_states > 0) {
    best = fit_one(sequences, config, config.num_states, host);
  } else {
    // Sec. V: BIC = -2 LL + n_p ln N, lowest wins.
    const int bic_max =
        config.bic_max == kAutoBicMax
            ? auto_bic_max(static_cast<double>(N) / static_cast<double>(demos.size()))
            : config.bic_max;
    double best_bic = std::numeric_limits<double>::infinity();
    for (int K = config.bic_min; K <= bic_max; ++K) {
      if (K > N) break;
      Fitted f = fit_one(sequences, config, K, host);
      const double b =
          math::bic(f.report.log_likelihood, math::hmm_num_parameters(K, 2 * m.dim), N);
      m.bic.push_back({K, b, f.report.log_likelihood, f.report.iterations});
      host.progress("bic", K - config.bic_min + 1, bic_max - config.bic_min + 1, b);
      if (b < best_bic) {
        best_bic = b;
        best = std::move(f);
      }
    }
    if (m.bic.empty())
      throw Error("num_states = \"bic\": no K of bic_range fits " + std::to_string(N) + " samples");
    m.bic_at_range_top =
        best.hmm.states.size() == static_cast<std::size_t>(bic_max) && bic_max > config.bic_min;
    const std::string chosen =
        "num_states = \"bic\" chose K = " + std::to_string(best.hmm.states.size()) + " of [" +
        std::to_string(config.bic_min) + ", " + std::to_string(bic_max) + "]";
    if (m.bic_at_range_top)
      host.warn(chosen + ", the top of bic_range: the range may be too narrow");
    else
      host.info(chosen);
  }
  m.hmm = std::move(best.hmm);
  m.iterations = best.report.iterations;
  m.log_likelihood = best.report.log_likelihood;
  m.em_log_likelihood = best.report.log_likelihood;
  m.refitted.assign(static_cast<std::size_t>(m.num_states()), 0);
  m.refit_ridge = Eigen::VectorXd::Zero(m.num_states());

  // Occupancy π_i = Σ_t γ_t(i) / N: the states' share of the data, the priors of spatial weights.
  // The end of the motion (issue 10): where the demonstrations end, and in which states.
  m.occupancy = Eigen::VectorXd::Zero(m.num_states());
  m.end_occupancy = Eigen::VectorXd::Zero(m.num_states());
  std::vector<Eigen::VectorXd> seconds_in_state;
  std::vector<Eigen::MatrixXd> gammas;
  for (std::size_t k = 0; k < sequences.size(); ++k) {
    const Eigen::MatrixXd& gamma =
        gammas.emplace_back(math::hmm_forward_backward(m.hmm, sequences[k]).gamma);
    m.occupancy += gamma.rowwise().sum();
    if (gamma.rightCols(1).sum() > 0) m.end_occupancy += gamma.rightCols(1);
    const auto& t = demos.demos[k].t;
    const double dt = (t(t.size() - 1) - t(0)) / static_cast<double>(t.size() - 1);
    seconds_in_state.push_back(gamma.rowwise().sum() * dt);  // Σ_t γ_t(i) Δt
  }
  m.durations = math::state_durations(seconds_in_state);
  m.occupancy /= m.occupancy.sum();
  if (!(m.end_occupancy.sum() > 0))  // no sequence had a finite likelihood: the last state
    m.end_occupancy(m.num_states() - 1) = 1.0;
  m.end_occupancy /= m.end_occupancy.sum();
  m.num_demos = static_cast<int>(demos.size());
  m.goal = demos.mean_end();
  m.mean_duration = demos.mean_duration();
  m.sample_interval = demos.median_sample_interval();
  if (config.state_regression == HmmConfig::StateRegression::held_out) {
    // Each state's A_i with its ridge chosen on held-out demonstrations, with the γ of the
    // model EM fitted (the position marginals, and so the forward variable, are kept). The
    // terminal states are left as EM fitted them: their system is A* through the goal,
    // regressed from their moments (core/math/terminal_dynamics.hpp).
    // Poles faster than half the sampling rate are not resolved by the samples.
    double seconds = 0.0;
    Eigen::Index intervals = 0;
    for (const auto& d : demos.demos) {
      seconds += d.t(d.t.size() - 1) - d.t(0);
      intervals += d.length() - 1;
    }
    math::HeldOutRegressionOptions o;
    o.max_rate = 0.5 * static_cast<double>(intervals) / seconds;
    o.max_velocity_spread = config.max_velocity_spread;
    o.max_real_part = (config.max_state_expansion + kNegligibleExpansion) / m.mean_duration;
    const auto refitted = math::held_out_regressions(m.hmm.states, sequences, gammas, o);
    const std::vector<char> terminal = terminal_states(m, config);
    std::ostringstream which;
    for (std::size_t i = 0; i < refitted.size(); ++i)
      if (!terminal[i] && refitted[i].refitted) {
        m.hmm.states[i] = refitted[i].state;
        m.refitted[i] = 1;
        m.refit_ridge(static_cast<Eigen::Index>(i)) = refitted[i].ridge;
        which << (which.tellp() > 0 ? ", " : "") << i + 1 << " (ridge " << refitted[i].ridge
              << " of EM's)";
      }
    if (which.tellp() > 0) {
      m.log_likelihood = math::hmm_log_likelihood(m.hmm, sequences);  // of the kept model
      host.info("state_regression = \"held_out\": state(s) " + which.str() +
                " refitted on held-out demonstrations");
    } else {
      host.info("state_regression = \"held_out\": every state keeps EM's A_i");
    }
  }

  // W of Eq. (4).
  m.workspace = sdk::workspace_box(config.box, demos);

  // W = the demonstrations: the lowest L(x_n) over the training positions, for both readings of L.
  std::vector<math::GaussianDensity> position;
  for (const auto& g : m.hmm.states)
    position.emplace_back(g.mean.head(m.dim), g.covariance.topLeftCorner(m.dim, m.dim));
  const Eigen::VectorXd log_pi = m.occupancy.array().max(1e-300).log();
  m.demos_min_closest = std::numeric_limits<double>::infinity();
  m.demos_min_mixture = std::numeric_limits<double>::infinity();
  Eigen::VectorXd ws(m.dim), lb(m.num_states());
  for (const auto& d : demos.demos)
    for (Eigen::Index t = 0; t < d.length(); ++t) {
      for (int i = 0; i < m.num_states(); ++i)
        lb(i) = position[static_cast<std::size_t>(i)].log_density(d.position.col(t), ws);
      m.demos_min_closest = std::min(m.demos_min_closest, lb.maxCoeff());
      m.demos_min_mixture = std::min(m.demos_min_mixture, math::log_sum_exp(log_pi + lb));
    }
  return m;
}

}  // namespace mimic::hmm
