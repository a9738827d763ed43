#include "hmm_config.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"
#include "core/sdk/em_params.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::hmm {

const ParamTable<HmmConfig>& table() {
  static const ParamTable<HmmConfig> t = [] {
    ParamTable<HmmConfig> t;
    t.number("num_states", &HmmConfig::num_states, 4)
        .min(1)
        .max(1000)
        .keyword("bic", 0)
        .learning_only()
        .doc(
            "Number of HMM states K, or \"bic\": fit every K in bic_range and keep the lowest "
            "BIC (Sec. V)");
    t.custom("bic_range", {"array"}, toml::value<std::string>("auto"),
             [](HmmConfig& h, const toml::node& n, const std::string& key) {
               if (n.is_string()) {  // "auto"
                 h.bic_min = 2;
                 h.bic_max = kAutoBicMax;
                 return;
               }
               const auto range = ParamTable<HmmConfig>::finite_numbers(*n.as_array(), key);
               if (range.size() != 2 || range[0] < 1 || range[1] < range[0] || range[1] > 1000 ||
                   range[0] != std::floor(range[0]) || range[1] != std::floor(range[1]))
                 throw Error(key +
                             ": expected [min, max] integers with 1 <= min <= max <= 1000, or "
                             "\"auto\"");
               h.bic_min = static_cast<int>(range[0]);
               h.bic_max = static_cast<int>(range[1]);
             })
        .keyword("auto")
        .learning_only()
        .doc(
            "[min, max] number of states tried when num_states = \"bic\"; auto: [2, T̄ / 25] "
            "with T̄ the demonstrations' mean sample count (each state at least 25 samples of "
            "a demonstration on average), at least [2, 8] and at most [2, 30]. A K at the top "
            "of the range is reported: the range was too narrow");
    t.custom("init", {"string"}, toml::value<std::string>("kmeans"),
             [](HmmConfig& h, const toml::node& n, const std::string&) {
               const std::string v = *n.value<std::string>();  // one of the choices
               h.em.init =
                   v == "kbins" ? math::EmOptions::Init::kbins : math::EmOptions::Init::kmeans;
               h.em.standardize_kmeans = v == "kmeans_standardized";
             })
        .choices({"kmeans", "kmeans_standardized", "kbins"})
        .learning_only()
        .doc(
            "Initialisation of Baum-Welch: k-means on [x, ẋ] (the paper), k-means on [x, ẋ] "
            "with every dimension divided by its standard deviation, or k equal time bins per "
            "demonstration");
    t.custom("topology", {"string"}, toml::value<std::string>("left_right"),
             [](HmmConfig& h, const toml::node& n, const std::string&) {
               h.em.topology = *n.value<std::string>() == "ergodic" ? math::Topology::ergodic
                                                                    : math::Topology::left_right;
             })
        .choices({"ergodic", "left_right"})
        .learning_only()
        .doc(
            "Transition structure: left_right (each state goes on to the next, Π = state 1: a "
            "discrete motion from its start to its end, whose last state the forward variable "
            "knows it is in) or ergodic (any transition: cyclic motion, Sec. IV; with "
            "convergence = \"none\" for a cycle that should not end)");
    t.choice("weights", &HmmConfig::weights, "forward",
             {{"forward", Weights::forward}, {"spatial", Weights::spatial}})
        .doc(
            "Weights h_i of GMR: the HMM forward variable (Sec. II-A), or spatial GMM "
            "responsibilities h_i ∝ π_i N(x)");
    t.flag("spatial_priors", &HmmConfig::spatial_priors, true)
        .doc(
            "Spatial weights (and the forward variable's underflow fallback) use the states' "
            "occupancies as π_i; false: h_i ∝ N(x) as printed in the paper");
    t.choice("target_position", &HmmConfig::target_position, "gmr_on_desired_velocity",
             {{"gmr_on_velocity", TargetPosition::gmr_on_velocity},
              {"gmr_on_desired_velocity", TargetPosition::gmr_on_desired_velocity},
              {"weighted_centers", TargetPosition::weighted_centers}})
        .doc(
            "Desired position x̂: GMR of x given the current ẋ (Appendix A as printed), GMR "
            "of x given the desired ẋ̂, or Σ h_i μ_i^x");
    t.choice("likelihood", &HmmConfig::likelihood, "closest",
             {{"closest", Likelihood::closest}, {"mixture", Likelihood::mixture}})
        .doc(
            "L(x) of Eq. (4): max_i log N(x; μ_i^x, Σ_i^x) (the closest Gaussian), or log "
            "Σ_i π_i N(x; μ_i^x, Σ_i^x)");
    t.choice("workspace", &HmmConfig::workspace, "box",
             {{"box", Workspace::box}, {"demos", Workspace::demos}})
        .doc(
            "W of Eq. (4). box (the paper): an axis-aligned box (workspace_lower/upper, or the "
            "demos' bounding box widened by workspace_margin), L_min at its worst vertex, so "
            "κP is near 0 on the demonstrations; demos: W = the demonstrated positions, L_min "
            "= min_n L(x_n), so κP reaches κP_max wherever the robot is less likely than "
            "every demonstrated sample (stiffer, helps in high D)");
    t.choice("likelihood_min", &HmmConfig::likelihood_min, "closest",
             {{"closest", LikelihoodMin::closest}, {"paper", LikelihoodMin::paper}})
        .doc(
            "L_min of Eq. (4) over a box W. paper: min over i and x of log N(x; μ_i^x, "
            "Σ_i^x), set by the narrowest Gaussian at the farthest vertex (usually far below "
            "anything the robot meets, so κP stays near 0); closest: min over x in W of L(x) "
            "itself, the controller's reading of L, so κP spans [0, κP_max] over W (estimated "
            "on the vertices and 4096 Halton points)");
    t.choice("convergence", &HmmConfig::convergence, "terminal",
             {{"terminal", Convergence::terminal},
              {"none", Convergence::none},
              {"all_states", Convergence::all_states},
              {"lyapunov", Convergence::lyapunov}})
        .learning_and_reproduction()
        .doc(
            "How the reproduction ends. terminal: every state in which at least half a "
            "demonstration ends gets the linear system of Eq. (2) with its equilibrium at the "
            "demonstrations' mean end point g, ẋ̂ = A*(x - g) (the state's least-squares "
            "regression through g, its symmetric part made negative definite as in SEDS), and "
            "x̂ = g + A*⁻¹ ẋ̂, so that once the forward variable is in those states the "
            "robot comes to rest at g; all_states: the same for every state (SEDS's stability "
            "constraints, Khansari-Zadeh & Billard 2011, imposed on the fitted states: globally "
            "stable whatever the weights, but every state then heads for g); lyapunov: ẋ̂ "
            "corrected online so that V = ||x - g||² decreases at least at 2 terminal_rate / T "
            "under ẋ = ẋ̂ (CLF-DM, Khansari-Zadeh & Billard 2014, with a quadratic V; the "
            "position target is not corrected, so with adaptive_pd its pull can hold the robot "
            "short of g); none: the paper's plain GMR, whose last state keeps its mean velocity "
            "at the goal");
    t.number("terminal_rate", &HmmConfig::terminal_rate, 4.0)
        .min(0)
        .doc(
            "With convergence = \"terminal\" or \"all_states\": the anchored states contract "
            "towards g at least at terminal_rate / T (with \"lyapunov\": the decay rate of V) "
            "(T the demonstrations' mean duration), so an error shrinks by at least "
            "e^terminal_rate over one demonstration's duration (4: by 55x), whatever the time "
            "scale of the data");
    t.number("max_state_expansion", &HmmConfig::max_state_expansion, 0.0)
        .min(0)
        .keyword("free", INFINITY)
        .learning_and_reproduction()
        .doc(
            "A state's linear system ẋ = μ^ẋ + A_i (x - μ^x) may push the robot away from the "
            "state's centre at most at max_state_expansion / T (T the demonstrations' mean "
            "duration; the eigenvalues of A_i's symmetric part above it are lowered to it, in "
            "the states state_bound names: by default those with a pole right of it), so that a "
            "state whose data say little cannot carry the robot off; \"free\": A_i as fitted "
            "(the paper)");
    t.choice("state_regression", &HmmConfig::state_regression, "held_out",
             {{"fitted", HmmConfig::StateRegression::fitted},
              {"held_out", HmmConfig::StateRegression::held_out}})
        .learning_only()
        .doc(
            "Each state's linear system A_i = Σ^ẋx (Σ^x)⁻¹ of Eq. (2). fitted: as EM gives it, "
            "with the regularization ridges; held_out: refitted on the state's γ-weighted "
            "samples with the largest ridge (1, 10⁻¹, ..., 10⁻¹⁰ times the ridge EM applied to "
            "Σ^x) whose error on the demonstration left out of the fit, each in turn, is within "
            "10 % of the least, and whose poles are stable about the centre and slower than "
            "half the sampling rate: identical or noise-free demonstrations keep their own "
            "poles, and demonstrations that differ keep EM's ridge (needs 2 or more "
            "demonstrations in the state; the position marginal is kept; terminal states keep "
            "EM's Gaussian)");
    t.number("max_velocity_spread", &HmmConfig::max_velocity_spread, 15.0)
        .min(1)
        .learning_only()
        .doc(
            "With state_regression = \"held_out\": a refit is not taken if, over EM's position "
            "marginal, it would spread the state's velocities more than this many times its "
            "samples' own (standard deviations): where EM's ridge widened Σ^x across a thin "
            "stretch of path, a steep A_i claims velocities the demonstrations never had. 15: "
            "on noise-free VITE data the refits that helped spread them 9-12 times, the two "
            "that made the rollouts jerkier and farther off 18 and 460 times");
    t.choice("state_bound", &HmmConfig::state_bound, "unstable",
             {{"symmetric_part", HmmConfig::StateBound::symmetric_part},
              {"poles", HmmConfig::StateBound::poles},
              {"unstable", HmmConfig::StateBound::unstable}})
        .doc(
            "What max_state_expansion bounds. unstable: the symmetric part (below), but only "
            "for a state whose A_i has a pole right of the bound; a stable state keeps its A_i "
            "even where it is far from normal (there the symmetric-part bound turns a pair of "
            "real poles into a fast rotation: -16 and -11 /s into -40 ± 54i on noise-free VITE "
            "data); symmetric_part: the eigenvalues of (A_i + A_iᵀ) / 2 of every state, so "
            "||x - μ^x|| never grows faster than max_state_expansion / T (a contraction about "
            "the centre, SEDS's condition per state); poles: the real parts of A_i's "
            "eigenvalues only (through its real Schur form), so each state's own system is "
            "stable and its other poles and directions are kept as fitted");
    t.number("forward_likelihood_scale", &HmmConfig::forward_likelihood_scale, 1.0)
        .min(0)
        .max(1)
        .keyword("per_state", kPerStateScale)
        .default_keyword("per_state")
        .doc(
            "β in h_i,t ∝ (Σ_j h_j,t-1 a_ji) N(x_t; μ_i^x, Σ_i^x)^β: how much the "
            "forward variable trusts the position against the transitions. 1 is the paper, "
            "which counts every sample as independent evidence, so at a stroke reversal (where "
            "the robot slows down inside the current state) the position outweighs the "
            "transitions and the state never advances. \"per_state\": β = (K / T̄) min(1, 2 / D) "
            "(T̄ the demonstrations' mean sample count), i.e. the samples of one state's visit "
            "together weigh as one observation, as speech recognisers scale their acoustic "
            "model; and as one of a 2-D position: the log-density gap between two states grows "
            "with D (for the same gap per dimension), so in 14-D an unscaled K / T̄ lets a "
            "robot that strays hold the forward variable in a state the motion has left");
    t.choice("duration", &HmmConfig::duration, "semi_markov",
             {{"semi_markov", HmmConfig::Duration::semi_markov},
              {"demonstrated", HmmConfig::Duration::demonstrated},
              {"geometric", HmmConfig::Duration::geometric}})
        .doc(
            "How long the forward variable stays in a state. geometric: a_ii alone (the paper), "
            "the same chance of leaving after one step as after a thousand, so where the robot "
            "slows down inside a state (a stroke reversal) the position keeps it there; "
            "demonstrated: the paper's transitions times the survival of a Gaussian duration "
            "N(μ_i, σ_i²) of the time the demonstrations spent in the state (Σ_t γ_t(i) "
            "Δt over demonstrations, σ_i >= μ_i / 4), so a state that has lasted well beyond "
            "μ_i gives way (an explicit-duration HMM, Yu 2010; Calinon et al. 2011), but a_ii "
            "still leaks weight into the next state from the first step, so GMR blends the "
            "velocities of states ahead of the robot and the reproduction cuts corners; "
            "semi_markov: that survival alone, in place of a_ii (a hidden semi-Markov model's "
            "zero self-transitions, the exits shared as a_ij / (1 - a_ii)), so a state is left "
            "around μ_i ± 2σ_i after it was entered (2-D VITE data: median M1 over the spread "
            "0.76 against demonstrated's 0.95)");
    t.choice(
         "forward_time", &HmmConfig::forward_time, "seconds",
         {{"seconds", HmmConfig::ForwardTime::seconds}, {"update", HmmConfig::ForwardTime::update}})
        .doc(
            "What one step of the forward variable is in time. seconds: one sample interval "
            "Δt_d of the demonstrations (their median), the step a_ij and β were fitted for, so "
            "a control period Δt stays in state i with a_ii^(Δt / Δt_d) (leaving as "
            "a_ij / (1 - a_ii) says) and weighs the observation as N(x)^(β Δt / Δt_d): the "
            "forward variable keeps the demonstrations' pace at any control rate, is the "
            "paper's when Δt = Δt_d (reproduction.dt = \"data\"), and a step of no time "
            "moves nothing; update: a_ij and N(x)^β once per control step whatever Δt, so at "
            "Δt = Δt_d / 10 the transitions would advance ten times slower than the "
            "demonstrations did and the position would weigh ten times more per second");
    t.choice("observation_outside", &HmmConfig::observation_outside, "ignored_once_joined",
             {{"ignored_once_joined", HmmConfig::ObservationOutside::ignored_once_joined},
              {"read", HmmConfig::ObservationOutside::read},
              {"ignored", HmmConfig::ObservationOutside::ignored}})
        .doc(
            "With weights = \"forward\": what the forward variable reads of a position "
            "outside the demonstrated region, "
            "where the robot is less likely (for its closest state) than every demonstrated "
            "position. read: its likelihood N(x)^β, as anywhere (the paper): far from every "
            "state the least unlikely one holds the weights, and where the robot has left the "
            "path mid-motion that state's linear system can carry it further away, each step "
            "strengthening the hold. ignored_once_joined: after the robot has first been inside "
            "the region, a step outside it reads nothing (the transitions and durations alone "
            "move the state on): from an uncovered start the weights still follow where the "
            "robot comes back, as the paper's. ignored: nothing outside, from the first step");
    t.include(&HmmConfig::em, sdk::em_params({3e-3, "mean_variance", 1e-2}));
    t.include(&HmmConfig::box, sdk::workspace_params());
    return t;
  }();
  return t;
}

int auto_bic_max(double mean_samples) {
  return static_cast<int>(std::clamp(std::floor(mean_samples / 25.0), 8.0, 30.0));
}

HmmConfig parse_config(const sdk::Config& c) { return c.read(table()); }

}  // namespace mimic::hmm
