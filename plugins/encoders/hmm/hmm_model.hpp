// The learned model of the `hmm` encoder: a continuous HMM over ξ = [x; ẋ]
// (Sec. II), the state occupancies, the workspace W of Eq. (4), and what the
// fit did (iterations, log-likelihood, the BIC curve when K was selected, the states that
// state_regression refitted). Saved as versioned JSON: {"format": "mimic.hmm", "version": 3, ...}.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "core/math/hmm.hpp"
#include "core/math/likelihood_bounds.hpp"
#include "core/math/state_duration.hpp"

namespace mimic::hmm {

inline constexpr const char* kModelFormat = "mimic.hmm";
/// 2: the goal and the states' end occupancy; 3: the states state_regression refitted and the
/// log-likelihood of the kept model (a version-2 file's states are EM's, which today's
/// state_bound default would read differently: it is refused, to be refitted).
inline constexpr int kModelVersion = 3;

struct BicPoint {
  int num_states = 0;
  double bic = 0.0;
  double log_likelihood = 0.0;
  int iterations = 0;
};

struct HmmModel {
  int dim = 0;                ///< D: the HMM's Gaussians are over 2D dimensions [x; ẋ]
  math::Hmm hmm;              ///< Π, a_ij, μ_i, Σ_i
  Eigen::VectorXd occupancy;  ///< K, the states' share of the training samples (Σ γ / N)
  math::Box workspace;        ///< W of Eq. (4) as a box, D-dimensional
  double demos_min_closest =
      0.0;  ///< min over the training positions of max_i log N(x_n; μ_i^x, Σ_i^x)
  double demos_min_mixture =
      0.0;             ///< min over the training positions of log Σ_i π_i N(x_n; μ_i^x, Σ_i^x)
  int iterations = 0;  ///< Baum-Welch iterations of the kept model
  /// Of the training data under the kept model, refitted states included (what score() reads).
  double log_likelihood = 0.0;
  double em_log_likelihood = 0.0;  ///< the same under EM's model, before state_regression
  /// K: whether state_regression = "held_out" refitted the state's A_i after EM, and the ridge
  /// it kept, as a multiple of the ridge EM applied to the state's Σ^x (0 where not refitted).
  std::vector<char> refitted;
  Eigen::VectorXd refit_ridge;
  int64_t num_samples = 0;
  std::vector<BicPoint> bic;      ///< empty unless num_states = "bic"; EM's fits, before any refit
  bool bic_at_range_top = false;  ///< the chosen K is the top of bic_range
  /// The demonstrations' end (issue 10): their mean final position g, D.
  Eigen::VectorXd goal;
  /// K: the mean over demonstrations of P(state i | demonstration) at its last sample, γ_T(i);
  /// a state holding at least half a demonstration's end is terminal (hmm_retrieval.hpp).
  Eigen::VectorXd end_occupancy;
  int num_demos = 0;
  double mean_duration = 0.0;  ///< of the demonstrations (s)
  /// Δt_d: their median sample interval (s), the step a_ij and β were fitted for
  /// (forward_time = "seconds"; 0: unknown, a_ij per update, and not written). A file without
  /// it (written before forward_time) reads their mean interval, Σ_m (t_T - t_1) / Σ_m (T_m - 1).
  double sample_interval = 0.0;
  /// How long the demonstrations stayed in each state (s): Σ_t γ_t(i) Δt, mean and spread over
  /// demonstrations (core/math/state_duration.hpp).
  math::StateDurations durations;

  int num_states() const { return static_cast<int>(hmm.states.size()); }
};

nlohmann::json model_to_json(const HmmModel& m);
/// Checks every member (sizes, finiteness, stochastic Π and a_ij, SPD covariances).
HmmModel model_from_json(const nlohmann::json& j);

}  // namespace mimic::hmm
