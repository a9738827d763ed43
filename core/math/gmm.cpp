#include "core/math/gmm.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/math/em_common.hpp"
#include "core/math/kbins.hpp"
#include "core/math/kmeans.hpp"
#include "core/math/stacked_densities.hpp"

namespace mimic::math {
namespace {

/// E-step. Fills log_r (K x N) with the log responsibilities and sample_ll (N) with
/// log p(x_n); returns Σ_n log p(x_n).
double e_step(const Gmm& gmm, const std::vector<GaussianDensity>& densities,
              const Eigen::MatrixXd& data, Eigen::MatrixXd& log_r, Eigen::VectorXd& sample_ll) {
  const auto K = static_cast<Eigen::Index>(densities.size());
  const Eigen::Index N = data.cols();
  log_r.resize(K, N);
  sample_ll.resize(N);
  StackedDensities(densities).log_densities(data, log_r);
  for (Eigen::Index k = 0; k < K; ++k) log_r.row(k).array() += std::log(gmm.priors[k]);
  double total = 0.0;
  for (Eigen::Index n = 0; n < N; ++n) {
    const double lse = log_sum_exp(log_r.col(n));
    sample_ll[n] = lse;
    if (std::isfinite(lse)) log_r.col(n).array() -= lse;  // else the caller reports it
    total += lse;
  }
  return total;
}

void check_log_likelihood(double ll, const Eigen::VectorXd& sample_ll, const std::string& who,
                          int iteration) {
  if (std::isfinite(ll)) return;
  Eigen::Index worst = 0;
  for (Eigen::Index n = 0; n < sample_ll.size(); ++n) {
    if (!std::isfinite(sample_ll[n])) {
      worst = n;
      break;
    }
  }
  const std::string when = iteration >= 0 ? ": iteration " + std::to_string(iteration) : "";
  throw Error(who + when + ": log-likelihood is " + (std::isnan(ll) ? "NaN" : std::to_string(ll)) +
                  " (sample " + std::to_string(worst) +
                  " has log p = " + std::to_string(sample_ll[worst]) + ")",
              ErrorKind::numeric);
}

/// M-step from the responsibilities r = exp(log_r). Returns true if a component was re-seeded.
bool m_step(Gmm& gmm, const Eigen::MatrixXd& data, const Eigen::MatrixXd& log_r,
            const Eigen::VectorXd& sample_ll, const Gaussian& pooled, const Eigen::VectorXd& ridge,
            double state_regularization, const std::string& who) {
  const auto K = static_cast<int>(gmm.components.size());
  const Eigen::MatrixXd r = log_r.array().exp();
  Eigen::VectorXd mass = r.rowwise().sum();
  std::vector<bool> used(static_cast<size_t>(data.cols()), false);
  bool reseeded = false;
  for (int k = 0; k < K; ++k) {
    if (mass[k] < detail::kMinStateMass) {
      Eigen::Index worst = -1;
      for (Eigen::Index n = 0; n < data.cols(); ++n) {
        if (!used[n] && (worst < 0 || sample_ll[n] < sample_ll[worst])) worst = n;
      }
      used[worst] = true;
      gmm.components[k] = Gaussian{data.col(worst), pooled.covariance};
      mass[k] = 1.0;
      reseeded = true;
    } else {
      gmm.components[k] = detail::weighted_gaussian(data, r.row(k).transpose(), mass[k], ridge);
      detail::shrink_to_diagonal(gmm.components[k], state_regularization);
    }
    detail::check_finite_gaussian(gmm.components[k], who, k);
  }
  gmm.priors = mass / mass.sum();
  return reseeded;
}

}  // namespace

void validate(const Gmm& gmm) {
  const auto K = static_cast<Eigen::Index>(gmm.components.size());
  if (K == 0) throw Error("gmm: no components");
  if (gmm.priors.size() != K) {
    throw Error("gmm: " + std::to_string(gmm.priors.size()) + " priors for " + std::to_string(K) +
                " components");
  }
  if (!gmm.priors.allFinite() || (gmm.priors.array() < 0.0).any()) {
    throw Error("gmm: priors must be finite and >= 0");
  }
  const Eigen::Index d = gmm.components.front().mean.size();
  for (Eigen::Index k = 0; k < K; ++k) {
    const auto& c = gmm.components[k];
    if (c.mean.size() != d || c.covariance.rows() != d || c.covariance.cols() != d) {
      throw Error("gmm: component " + std::to_string(k) + " is not " + std::to_string(d) +
                  "-dimensional");
    }
  }
}

std::pair<Gmm, FitReport> fit_gmm(const Eigen::MatrixXd& data, const EmOptions& options) {
  const std::string who = "fit_gmm";
  detail::validate_em_options(options, who);
  detail::check_finite_data(data, who, "data");
  const int K = options.num_states;
  if (data.cols() < K) {
    throw Error(who + ": " + std::to_string(data.cols()) + " samples for num_states = " +
                    std::to_string(K) + " (need at least one sample per state)",
                ErrorKind::argument);
  }
  const Eigen::VectorXd ridge = covariance_ridges(
      data, options.regularization, options.regularization_floor, options.ridge_scale);
  const Gaussian pooled = sample_gaussian(data, ridge);

  Gmm gmm;
  if (options.init == EmOptions::Init::kmeans) {
    const KMeansResult km =
        kmeans(options.standardize_kmeans ? standardized_rows(data) : data, K, options.seed);
    gmm.components = detail::gaussians_from_labels(data, km.labels, K, pooled, ridge);
    gmm.priors = Eigen::VectorXd::Zero(K);
    for (const int label : km.labels) gmm.priors[label] += 1.0;
    gmm.priors /= static_cast<double>(data.cols());
  } else {
    gmm.components = kbins({data}, K, ridge);
    gmm.priors = Eigen::VectorXd::Constant(K, 1.0 / K);
  }

  FitReport report;
  Eigen::MatrixXd log_r;
  Eigen::VectorXd sample_ll;
  double ll = e_step(gmm, detail::make_densities(gmm.components, who), data, log_r, sample_ll);
  check_log_likelihood(ll, sample_ll, who, 0);
  report.history.push_back(ll);
  if (options.on_iteration) options.on_iteration(0, ll);

  for (int it = 1; it <= options.max_iterations; ++it) {
    const bool reseeded =
        m_step(gmm, data, log_r, sample_ll, pooled, ridge, options.state_regularization, who);
    const double next =
        e_step(gmm, detail::make_densities(gmm.components, who), data, log_r, sample_ll);
    check_log_likelihood(next, sample_ll, who, it);
    report.history.push_back(next);
    report.iterations = it;
    if (options.on_iteration) options.on_iteration(it, next);
    const double gain = detail::relative_gain(ll, next);
    ll = next;
    if (!reseeded && it >= options.min_iterations && gain < options.tolerance) {
      report.converged = true;
      break;
    }
  }
  report.log_likelihood = ll;
  return {std::move(gmm), std::move(report)};
}

Eigen::MatrixXd responsibilities(const Gmm& gmm, const Eigen::MatrixXd& data) {
  validate(gmm);
  if (data.rows() != gmm.components.front().mean.size()) {
    throw Error("responsibilities: data has " + std::to_string(data.rows()) + " rows, the model " +
                std::to_string(gmm.components.front().mean.size()));
  }
  Eigen::MatrixXd log_r;
  Eigen::VectorXd sample_ll;
  const double ll = e_step(gmm, detail::make_densities(gmm.components, "responsibilities"), data,
                           log_r, sample_ll);
  check_log_likelihood(ll, sample_ll, "responsibilities", -1);
  return log_r.array().exp();
}

double log_likelihood(const Gmm& gmm, const Eigen::MatrixXd& data) {
  validate(gmm);
  if (data.rows() != gmm.components.front().mean.size()) {
    throw Error("log_likelihood: data has " + std::to_string(data.rows()) + " rows, the model " +
                std::to_string(gmm.components.front().mean.size()));
  }
  Eigen::MatrixXd log_r;
  Eigen::VectorXd sample_ll;
  return e_step(gmm, detail::make_densities(gmm.components, "log_likelihood"), data, log_r,
                sample_ll);
}

}  // namespace mimic::math
