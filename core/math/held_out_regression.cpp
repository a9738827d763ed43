// Each state's regression of ẋ on x with its ridge chosen on held-out demonstrations (see
// held_out_regression.hpp).
#include "core/math/held_out_regression.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"
#include "core/math/state_contraction.hpp"

namespace mimic::math {
namespace {

// γ-weighted sums of one demonstration's samples in one state, about a fixed centre (the
// state's weighted mean over all demonstrations, so that narrow variances are not lost to
// cancellation): W = Σγ, s = Σγ z, S = Σγ z zᵀ over z = [x; ẋ] - centre.
struct Moments {
  double W = 0.0;
  Eigen::VectorXd s;
  Eigen::MatrixXd S;
};

Moments moments(const Eigen::MatrixXd& centred, const Eigen::VectorXd& gamma) {
  Moments m;
  m.W = gamma.sum();
  m.s = centred * gamma;
  m.S = centred * gamma.asDiagonal() * centred.transpose();
  return m;
}

// ẋ = A x + b fitted to the weighted moments with the ridge diag(ridge) on C_xx, as x and ẋ
// about the centre.
struct Fit {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
};

Fit fit(const Moments& m, Eigen::Index D, const Eigen::VectorXd& ridge) {
  const Eigen::VectorXd mean = m.s / m.W;
  const Eigen::MatrixXd C = m.S / m.W - mean * mean.transpose();
  Eigen::MatrixXd Cxx = C.topLeftCorner(D, D);
  Cxx.diagonal() += ridge;
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(Cxx);
  Fit f;
  f.A = ldlt.solve(C.bottomLeftCorner(D, D).transpose()).transpose();  // C_ẋx (C_xx + ρ)⁻¹
  f.b = mean.tail(D) - f.A * mean.head(D);
  return f;
}

// Σγ ||ẋ - A x - b||² over one demonstration's samples (centred as the fit's), summed from the
// residuals themselves: no cancellation where the fit is near exact.
double squared_error(const Eigen::MatrixXd& centred, const Eigen::VectorXd& gamma, Eigen::Index D,
                     const Fit& f) {
  const Eigen::MatrixXd r = (centred.bottomRows(D) - f.A * centred.topRows(D)).colwise() - f.b;
  return r.colwise().squaredNorm().dot(gamma);
}

}  // namespace

std::vector<HeldOutRegression> held_out_regressions(const std::vector<Gaussian>& states,
                                                    const std::vector<Eigen::MatrixXd>& sequences,
                                                    const std::vector<Eigen::MatrixXd>& gammas,
                                                    const HeldOutRegressionOptions& options) {
  const std::string who = "held_out_regressions: ";
  if (sequences.size() != gammas.size())
    throw Error(who + "one γ per sequence expected", ErrorKind::argument);
  if (options.ridges.empty() || !(options.tolerance >= 0) || !(options.min_mass > 0) ||
      !(options.max_rate > 0) || std::isnan(options.max_real_part) ||
      !(options.max_velocity_spread > 0))
    throw Error(who +
                    "expected ridges, a tolerance >= 0, a min_mass > 0, a max_rate > 0, a "
                    "max_real_part and a max_velocity_spread > 0",
                ErrorKind::argument);
  for (const double r : options.ridges)
    if (!(r >= 0) || !std::isfinite(r))
      throw Error(who + "every ridge must be finite and >= 0", ErrorKind::argument);
  const auto K = static_cast<Eigen::Index>(states.size());
  std::vector<HeldOutRegression> out;
  for (const Gaussian& g : states) out.push_back({g, std::numeric_limits<double>::quiet_NaN()});
  if (K == 0) return out;
  const Eigen::Index n = states.front().mean.size(), D = n / 2;
  if (n < 2 || n % 2 != 0) throw Error(who + "expected states over [x; ẋ]", ErrorKind::argument);
  for (std::size_t m = 0; m < sequences.size(); ++m)
    if (sequences[m].rows() != n || gammas[m].rows() != K ||
        gammas[m].cols() != sequences[m].cols())
      throw Error(who + "sequence " + std::to_string(m + 1) + ": expected " + std::to_string(n) +
                      " x T samples and " + std::to_string(K) + " x T posteriors",
                  ErrorKind::argument);

  for (Eigen::Index i = 0; i < K; ++i) {
    // The state's weighted mean over every demonstration, the centre of the sums.
    Eigen::VectorXd centre = Eigen::VectorXd::Zero(n);
    double mass = 0.0;
    for (std::size_t m = 0; m < sequences.size(); ++m) {
      centre += sequences[m] * gammas[m].row(i).transpose();
      mass += gammas[m].row(i).sum();
    }
    if (!(mass > 0)) continue;
    centre /= mass;
    std::vector<Moments> per_demo;
    std::vector<Eigen::MatrixXd> centred;
    std::vector<Eigen::VectorXd> weights;
    Moments all{0.0, Eigen::VectorXd::Zero(n), Eigen::MatrixXd::Zero(n, n)};
    for (std::size_t m = 0; m < sequences.size(); ++m) {
      const Eigen::VectorXd gamma = gammas[m].row(i).transpose();
      if (!(gamma.sum() >= options.min_mass)) continue;
      centred.push_back(sequences[m].colwise() - centre);
      weights.push_back(gamma);
      per_demo.push_back(moments(centred.back(), gamma));
      all.W += per_demo.back().W;
      all.s += per_demo.back().s;
      all.S += per_demo.back().S;
    }
    if (per_demo.size() < 2) continue;
    // The ridge EM applied to Σ^x: the state's variances over those of its weighted samples
    // (or, where EM added none, the samples' mean position variance).
    const Eigen::VectorXd mean = all.s / all.W;
    const Eigen::VectorXd sample_variance =
        (all.S.topLeftCorner(D, D) / all.W - mean.head(D) * mean.head(D).transpose()).diagonal();
    const Gaussian& g = states[static_cast<std::size_t>(i)];
    Eigen::VectorXd base = (g.covariance.diagonal().head(D) - sample_variance).cwiseMax(0.0);
    if (!(base.maxCoeff() > 0)) base.setConstant(sample_variance.sum() / static_cast<double>(D));
    if (!base.allFinite() || !(base.maxCoeff() > 0)) continue;

    // Held-out error of each ridge, summed over the demonstrations left out.
    std::vector<double> error(options.ridges.size(), 0.0);
    for (std::size_t r = 0; r < options.ridges.size(); ++r)
      for (std::size_t h = 0; h < per_demo.size(); ++h) {
        const Moments& held = per_demo[h];
        const Moments rest{all.W - held.W, all.s - held.s, all.S - held.S};
        error[r] +=
            squared_error(centred[h], weights[h], D, fit(rest, D, options.ridges[r] * base));
      }
    double least = std::numeric_limits<double>::infinity();
    for (const double e : error)
      if (std::isfinite(e) && e < least) least = e;
    if (!std::isfinite(least)) continue;
    // Errors at the level of rounding (a near-exact fit) are all equally good.
    const double velocity_sum_of_squares = all.S.bottomRightCorner(D, D).trace();
    const double within = (1.0 + options.tolerance) * least + 1e-12 * velocity_sum_of_squares;
    // The velocity spread the refit would give the state over EM's position marginal, against
    // the state's own: tr(A Σ^x Aᵀ) <= max_velocity_spread² tr(C_ẋ).
    const Eigen::MatrixXd& state_xx = g.covariance.topLeftCorner(D, D);
    const double velocity_variance =
        (all.S.bottomRightCorner(D, D) / all.W - mean.tail(D) * mean.tail(D).transpose()).trace();
    // From the largest ridge down, the first within tolerance whose poles the samples resolve.
    std::vector<std::size_t> order(options.ridges.size());
    for (std::size_t r = 0; r < order.size(); ++r) order[r] = r;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return options.ridges[a] > options.ridges[b]; });
    double chosen = -1.0;
    Fit f;
    for (const std::size_t r : order) {
      if (!(std::isfinite(error[r]) && error[r] <= within)) continue;
      Fit candidate = fit(all, D, options.ridges[r] * base);
      if (!candidate.A.allFinite()) continue;
      const Eigen::VectorXcd poles = candidate.A.eigenvalues();
      if (!(poles.cwiseAbs().maxCoeff() <= options.max_rate) ||
          !(poles.real().maxCoeff() <= options.max_real_part) ||
          !((candidate.A * state_xx * candidate.A.transpose()).trace() <=
            options.max_velocity_spread * options.max_velocity_spread * velocity_variance))
        continue;
      chosen = options.ridges[r];
      f = std::move(candidate);
      break;
    }
    if (chosen < 0) continue;
    auto& o = out[static_cast<std::size_t>(i)];
    try {
      o.state = with_regression(g, f.A);
    } catch (const Error&) {
      continue;  // a Gaussian that cannot carry A: the state as EM fitted it
    }
    o.ridge = chosen;
    o.refitted = true;
  }
  return out;
}

}  // namespace mimic::math
