// Continuous hidden Markov models with full-covariance Gaussian states over ξ = [x; ẋ]: the
// paper's encoding (Sec. II), learned by Baum-Welch over all demonstrations jointly.
//
// Fitting (fit_hmm):
//  - Each demonstration is its own sequence; lengths may differ (partial demonstrations too).
//  - States initialised by k-means on all samples (or k-bins); with the left-right topology
//    the k-means clusters are renumbered by the mean normalised time t / (T_m - 1) of their
//    members, so that state 1 is the one visited first.
//  - Transitions start uniform (ergodic; Π uniform) or left-right: A_ii = 1 - p,
//    A_i,i+1 = p, A_KK = 1 with p = min(K / T_mean, 1/2) (the cap keeps the self-transition,
//    which Baum-Welch cannot revive from 0, open), Π = e_1. Zeros are structural: log(0) =
//    -inf through forward-backward, so a left-right model stays left-right.
//  - E-step: log-space forward-backward with Rabiner scaling (forward_backward.hpp).
//  - M-step: Π from γ_1 averaged over sequences, A from the expected transition counts, the
//    Gaussians from γ-weighted moments plus the data-scaled ridge (covariance_ridge).
//  - An empty state (Σ γ < detail::kMinStateMass) keeps its previous Gaussian, and a state
//    with no expected outgoing transition keeps its previous transition row. (Unlike the GMM,
//    no re-seeding: a re-seeded state would break the temporal order of a left-right model.)
//  - Stops when the relative log-likelihood gain < tolerance after min_iterations, or at
//    max_iterations. A NaN anywhere, or a sequence that becomes impossible, is an Error.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "core/math/em_options.hpp"
#include "core/math/forward_backward.hpp"
#include "core/math/gaussian.hpp"

namespace mimic::math {

struct Hmm {
  Eigen::VectorXd prior;         ///< Π: K, sums to 1
  Eigen::MatrixXd transition;    ///< a_ij = P(s_{t+1} = j | s_t = i): K x K, rows sum to 1
  std::vector<Gaussian> states;  ///< K Gaussians over d dimensions
};

enum class Topology { ergodic, left_right };

struct HmmOptions : EmOptions {
  Topology topology = Topology::ergodic;
};

/// Baum-Welch fit. sequences: each d x T_m. Throws mimic::Error: (argument) for bad options,
/// a sequence with fewer than 2 samples or the wrong dimension (naming it), fewer samples in
/// total than states; (numeric) for NaN/inf data or a non-finite log-likelihood.
std::pair<Hmm, FitReport> fit_hmm(const std::vector<Eigen::MatrixXd>& sequences,
                                  const HmmOptions& options);

/// Σ_m log p(sequence_m | hmm), by the scaled forward recursion. sequences: each d x T_m.
/// -inf if a sequence is impossible under the model.
double hmm_log_likelihood(const Hmm& hmm, const std::vector<Eigen::MatrixXd>& sequences);

/// log N(x_t; μ_i, Σ_i) for every state and sample. sequence: d x T; returns K x T.
Eigen::MatrixXd state_log_densities(const Hmm& hmm, const Eigen::MatrixXd& sequence);

/// Posterior state probabilities and expected transitions of one sequence (d x T).
ForwardBackwardResult hmm_forward_backward(const Hmm& hmm, const Eigen::MatrixXd& sequence);

/// The normalised forward variable h (K x T) for given observation log-densities log_b (K x T),
/// computed step by step exactly as online (ForwardFilter, with its spatial fallback).
Eigen::MatrixXd forward_variable(const Hmm& hmm, const Eigen::MatrixXd& log_b);

/// The left-right initial transition matrix described above. K x K.
Eigen::MatrixXd left_right_transition(int K, double mean_length);

/// Throws mimic::Error (argument) unless Π (K), A (K x K) and the states agree in size, Π and
/// the rows of A are finite, >= 0 and sum to 1 (within 1e-6), and the states share d.
void validate(const Hmm& hmm);

}  // namespace mimic::math
