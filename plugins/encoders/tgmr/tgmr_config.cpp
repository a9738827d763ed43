#include "tgmr_config.hpp"

#include <string>

#include "core/common/error.hpp"
#include "core/sdk/em_params.hpp"

namespace mimic::tgmr {

const ParamTable<TgmrConfig>& table() {
  static const ParamTable<TgmrConfig> t = [] {
    using math::EmOptions;
    ParamTable<EmOptions> em;
    em.number("num_states", &EmOptions::num_states, 4)
        .min(1)
        .max(1000)
        .doc("Number of Gaussians K of the GMM on [t, x, ẋ]");
    em.choice("init", &EmOptions::init, "time_split",
              {{"time_split", EmOptions::Init::kbins}, {"kmeans", EmOptions::Init::kmeans}})
        .doc(
            "Initialisation of EM: K equal time bins of the aligned demonstrations ([12]), or "
            "k-means on [t, x, ẋ]");
    ParamTable<AlignmentOptions> alignment;
    alignment.number("alignment_iterations", &AlignmentOptions::iterations, 3)
        .min(1)
        .max(100)
        .doc(
            "DTW alignment passes: align to the reference, replace the reference by the mean of "
            "the aligned demonstrations, repeat; the first reference is the medoid "
            "demonstration (smallest summed DTW cost to the others)");
    alignment.number("alignment_smoothing", &AlignmentOptions::smoothing, 5)
        .min(1)
        .max(10000)
        .doc("Samples of the moving average that smooths each demonstration's DTW time warp");

    em.all_learning_only();
    alignment.all_learning_only();
    ParamTable<TgmrConfig> t;
    t.include(&TgmrConfig::em, em);
    t.include(&TgmrConfig::alignment, alignment);
    t.choice("after_end", &TgmrConfig::hold_at_end, "hold",
             {{"hold", true}, {"extrapolate", false}})
        .doc(
            "Beyond the reference's duration T: hold (t stays at T; x̂ = g, the "
            "demonstrations' mean end point, and ẋ̂ = -(terminal_rate / T)(x - g), a "
            "first-order approach to it: the robot ends at the goal at rest, whatever the "
            "adaptive stiffness, which is near zero there) or extrapolate (GMR given t > T, "
            "outside the trained range: the components' linear trends carry the target away)");
    t.number("terminal_rate", &TgmrConfig::terminal_rate, 4.0)
        .min(0)
        .doc(
            "With after_end = \"hold\": the rate of the approach to g, in units of 1/T (as "
            "hmm's terminal_rate)");
    t.include(&TgmrConfig::em, sdk::em_params({1e-3, "per_dimension"}));
    t.include(&TgmrConfig::box, sdk::workspace_params());
    return t;
  }();
  return t;
}

TgmrConfig parse_config(const sdk::Config& c) { return c.read(table()); }

}  // namespace mimic::tgmr
