#include "core/math/hmm.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/common/error.hpp"
#include "core/math/em_common.hpp"
#include "core/math/forward_variable.hpp"
#include "core/math/kbins.hpp"
#include "core/math/kmeans.hpp"
#include "core/math/stacked_densities.hpp"

namespace mimic::math {
namespace {

const std::string kWho = "fit_hmm";

void check_sequences(const std::vector<Eigen::MatrixXd>& sequences, Eigen::Index d,
                     const std::string& who, Eigen::Index min_length) {
  if (sequences.empty()) throw Error(who + ": no sequences", ErrorKind::argument);
  for (size_t m = 0; m < sequences.size(); ++m) {
    const auto& s = sequences[m];
    const std::string name = "sequence " + std::to_string(m);
    if (s.rows() != d) {
      throw Error(who + ": " + name + " has " + std::to_string(s.rows()) +
                      " dimensions, expected " + std::to_string(d),
                  ErrorKind::argument);
    }
    if (s.cols() < min_length) {
      throw Error(who + ": " + name + " has " + std::to_string(s.cols()) +
                      " samples (need >= " + std::to_string(min_length) + ")",
                  ErrorKind::argument);
    }
    detail::check_finite_data(s, who, name);
  }
}

/// Renumber k-means labels by the mean normalised time of each cluster's members.
void order_labels_by_time(const std::vector<Eigen::MatrixXd>& sequences, int K,
                          std::vector<int>& labels) {
  std::vector<double> time_sum(static_cast<size_t>(K), 0.0);
  std::vector<double> count(static_cast<size_t>(K), 0.0);
  size_t n = 0;
  for (const auto& s : sequences) {
    for (Eigen::Index t = 0; t < s.cols(); ++t, ++n) {
      time_sum[labels[n]] += static_cast<double>(t) / static_cast<double>(s.cols() - 1);
      count[labels[n]] += 1.0;
    }
  }
  std::vector<int> order(static_cast<size_t>(K));
  std::iota(order.begin(), order.end(), 0);
  auto mean_time = [&](int k) { return count[k] > 0 ? time_sum[k] / count[k] : 2.0; };
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return mean_time(a) < mean_time(b); });
  std::vector<int> rank(static_cast<size_t>(K));
  for (int r = 0; r < K; ++r) rank[order[r]] = r;
  for (int& label : labels) label = rank[label];
}

struct Statistics {
  double log_likelihood = 0.0;
  Eigen::VectorXd gamma_first;  ///< K, Σ_m γ_1^m
  Eigen::MatrixXd xi;           ///< K x K, Σ_m Σ_t ξ_t
  Eigen::MatrixXd gamma;        ///< K x N, γ of every sample of the pooled data
};

Statistics e_step(const Hmm& hmm, const std::vector<Eigen::MatrixXd>& sequences, int iteration) {
  const auto K = static_cast<Eigen::Index>(hmm.states.size());
  const auto densities = detail::make_densities(hmm.states, kWho);
  const Eigen::VectorXd log_prior = hmm.prior.array().log();
  const Eigen::MatrixXd log_transition = hmm.transition.array().log();
  Eigen::Index N = 0;
  for (const auto& s : sequences) N += s.cols();
  Statistics st;
  st.gamma_first = Eigen::VectorXd::Zero(K);
  st.xi = Eigen::MatrixXd::Zero(K, K);
  st.gamma.resize(K, N);
  Eigen::Index offset = 0;
  const StackedDensities stacked(densities);
  Eigen::MatrixXd log_b;
  for (size_t m = 0; m < sequences.size(); ++m) {
    const auto& s = sequences[m];
    stacked.log_densities(s, log_b);  // K x T
    const ForwardBackwardResult fb = forward_backward(log_prior, log_transition, log_b);
    if (!std::isfinite(fb.log_likelihood)) {
      throw Error(kWho + ": iteration " + std::to_string(iteration) + ": sequence " +
                      std::to_string(m) + " has log-likelihood " +
                      std::to_string(fb.log_likelihood) + " (impossible under the model)",
                  ErrorKind::numeric);
    }
    st.log_likelihood += fb.log_likelihood;
    st.gamma_first += fb.gamma.col(0);
    st.xi += fb.xi_sum;
    st.gamma.middleCols(offset, s.cols()) = fb.gamma;
    offset += s.cols();
  }
  if (!std::isfinite(st.log_likelihood)) {
    throw Error(kWho + ": iteration " + std::to_string(iteration) + ": log-likelihood is " +
                    std::to_string(st.log_likelihood),
                ErrorKind::numeric);
  }
  return st;
}

void m_step(Hmm& hmm, const Statistics& st, const Eigen::MatrixXd& pooled, size_t num_sequences,
            const Eigen::VectorXd& ridge, double state_regularization) {
  const auto K = static_cast<int>(hmm.states.size());
  hmm.prior = st.gamma_first / static_cast<double>(num_sequences);
  hmm.prior /= hmm.prior.sum();
  for (int i = 0; i < K; ++i) {
    const double out = st.xi.row(i).sum();
    if (out >= detail::kMinStateMass) hmm.transition.row(i) = st.xi.row(i) / out;
    const double mass = st.gamma.row(i).sum();
    if (mass >= detail::kMinStateMass) {
      hmm.states[i] = detail::weighted_gaussian(pooled, st.gamma.row(i).transpose(), mass, ridge);
      detail::shrink_to_diagonal(hmm.states[i], state_regularization);
    }
    detail::check_finite_gaussian(hmm.states[i], kWho, i);
  }
  if (!hmm.prior.allFinite() || !hmm.transition.allFinite()) {
    throw Error(kWho + ": prior or transitions became non-finite in the M-step",
                ErrorKind::numeric);
  }
}

}  // namespace

Eigen::MatrixXd left_right_transition(int K, double mean_length) {
  if (K < 1) throw Error("left_right_transition: K = " + std::to_string(K) + " (need >= 1)");
  if (!(mean_length > 0.0)) {
    throw Error("left_right_transition: mean length " + std::to_string(mean_length) +
                " (need > 0)");
  }
  const double p = std::min(static_cast<double>(K) / mean_length, 0.5);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(K, K);
  for (int i = 0; i + 1 < K; ++i) {
    a(i, i) = 1.0 - p;
    a(i, i + 1) = p;
  }
  a(K - 1, K - 1) = 1.0;
  return a;
}

void validate(const Hmm& hmm) {
  const auto K = static_cast<Eigen::Index>(hmm.states.size());
  if (K == 0) throw Error("hmm: no states");
  if (hmm.prior.size() != K || hmm.transition.rows() != K || hmm.transition.cols() != K) {
    throw Error("hmm: " + std::to_string(K) + " states but prior has " +
                std::to_string(hmm.prior.size()) + " entries and transition is " +
                std::to_string(hmm.transition.rows()) + " x " +
                std::to_string(hmm.transition.cols()));
  }
  auto is_distribution = [](const Eigen::VectorXd& v) {
    return v.allFinite() && (v.array() >= 0.0).all() && std::abs(v.sum() - 1.0) <= 1e-6;
  };
  if (!is_distribution(hmm.prior)) throw Error("hmm: prior is not a probability distribution");
  for (Eigen::Index i = 0; i < K; ++i) {
    if (!is_distribution(hmm.transition.row(i).transpose())) {
      throw Error("hmm: transition row " + std::to_string(i) +
                  " is not a probability distribution");
    }
  }
  const Eigen::Index d = hmm.states.front().mean.size();
  for (Eigen::Index k = 0; k < K; ++k) {
    const auto& s = hmm.states[k];
    if (d == 0 || s.mean.size() != d || s.covariance.rows() != d || s.covariance.cols() != d) {
      throw Error("hmm: state " + std::to_string(k) + " is not " + std::to_string(d) +
                  "-dimensional");
    }
  }
}

std::pair<Hmm, FitReport> fit_hmm(const std::vector<Eigen::MatrixXd>& sequences,
                                  const HmmOptions& options) {
  detail::validate_em_options(options, kWho);
  if (sequences.empty()) throw Error(kWho + ": no sequences", ErrorKind::argument);
  check_sequences(sequences, sequences.front().rows(), kWho, 2);
  const int K = options.num_states;
  Eigen::Index N = 0;
  for (const auto& s : sequences) N += s.cols();
  if (N < K) {
    throw Error(kWho + ": " + std::to_string(N) + " samples in total for num_states = " +
                    std::to_string(K) + " (need at least one sample per state)",
                ErrorKind::argument);
  }
  Eigen::MatrixXd pooled(sequences.front().rows(), N);
  {
    Eigen::Index offset = 0;
    for (const auto& s : sequences) {
      pooled.middleCols(offset, s.cols()) = s;
      offset += s.cols();
    }
  }
  const Eigen::VectorXd ridge = covariance_ridges(
      pooled, options.regularization, options.regularization_floor, options.ridge_scale);
  const Gaussian pooled_gaussian = sample_gaussian(pooled, ridge);

  Hmm hmm;
  if (options.init == EmOptions::Init::kmeans) {
    KMeansResult km =
        kmeans(options.standardize_kmeans ? standardized_rows(pooled) : pooled, K, options.seed);
    if (options.topology == Topology::left_right) order_labels_by_time(sequences, K, km.labels);
    hmm.states = detail::gaussians_from_labels(pooled, km.labels, K, pooled_gaussian, ridge);
  } else {
    hmm.states = kbins(sequences, K, ridge);
  }
  if (options.topology == Topology::ergodic) {
    hmm.prior = Eigen::VectorXd::Constant(K, 1.0 / K);
    hmm.transition = Eigen::MatrixXd::Constant(K, K, 1.0 / K);
  } else {
    hmm.prior = Eigen::VectorXd::Unit(K, 0);
    hmm.transition =
        left_right_transition(K, static_cast<double>(N) / static_cast<double>(sequences.size()));
  }

  FitReport report;
  Statistics st = e_step(hmm, sequences, 0);
  double ll = st.log_likelihood;
  report.history.push_back(ll);
  if (options.on_iteration) options.on_iteration(0, ll);
  for (int it = 1; it <= options.max_iterations; ++it) {
    m_step(hmm, st, pooled, sequences.size(), ridge, options.state_regularization);
    st = e_step(hmm, sequences, it);
    const double next = st.log_likelihood;
    report.history.push_back(next);
    report.iterations = it;
    if (options.on_iteration) options.on_iteration(it, next);
    const double gain = detail::relative_gain(ll, next);
    ll = next;
    if (it >= options.min_iterations && gain < options.tolerance) {
      report.converged = true;
      break;
    }
  }
  report.log_likelihood = ll;
  return {std::move(hmm), std::move(report)};
}

Eigen::MatrixXd state_log_densities(const Hmm& hmm, const Eigen::MatrixXd& sequence) {
  validate(hmm);
  if (sequence.rows() != hmm.states.front().mean.size()) {
    throw Error("state_log_densities: sequence has " + std::to_string(sequence.rows()) +
                " dimensions, the model " + std::to_string(hmm.states.front().mean.size()));
  }
  const StackedDensities stacked(detail::make_densities(hmm.states, "state_log_densities"));
  Eigen::MatrixXd log_b;
  stacked.log_densities(sequence, log_b);
  return log_b;
}

ForwardBackwardResult hmm_forward_backward(const Hmm& hmm, const Eigen::MatrixXd& sequence) {
  const Eigen::MatrixXd log_b = state_log_densities(hmm, sequence);
  return forward_backward(hmm.prior.array().log(), hmm.transition.array().log(), log_b);
}

double hmm_log_likelihood(const Hmm& hmm, const std::vector<Eigen::MatrixXd>& sequences) {
  validate(hmm);
  check_sequences(sequences, hmm.states.front().mean.size(), "hmm_log_likelihood", 1);
  const Eigen::VectorXd log_prior = hmm.prior.array().log();
  const Eigen::MatrixXd log_transition = hmm.transition.array().log();
  double total = 0.0;
  for (const auto& s : sequences) {
    total += forward_log_likelihood(log_prior, log_transition, state_log_densities(hmm, s));
  }
  return total;
}

Eigen::MatrixXd forward_variable(const Hmm& hmm, const Eigen::MatrixXd& log_b) {
  const auto K = static_cast<Eigen::Index>(hmm.prior.size());
  if (log_b.rows() != K) {
    throw Error("forward_variable: log_b has " + std::to_string(log_b.rows()) + " rows for " +
                std::to_string(K) + " states");
  }
  ForwardFilter filter(hmm.prior, hmm.transition);
  Eigen::MatrixXd h(K, log_b.cols());
  for (Eigen::Index t = 0; t < log_b.cols(); ++t) {
    filter.update(log_b.col(t));
    h.col(t) = filter.h();
  }
  return h;
}

}  // namespace mimic::math
