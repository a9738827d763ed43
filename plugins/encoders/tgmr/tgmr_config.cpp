#include "tgmr_config.hpp"

#include <string>

#include "core/common/error.hpp"
#include "core/sdk/em_params.hpp"

namespace mimic::tgmr {

const char* params() {
  static const std::string text = R"toml(
[num_states]
type = "integer"
default = 4
min = 1
doc = "Number of Gaussians K of the GMM on [t, x, ẋ]"

[init]
type = "string"
default = "time_split"
choices = ["time_split", "kmeans"]
doc = "Initialisation of EM: K equal time bins of the aligned demonstrations ([12]), or k-means on [t, x, ẋ]"

[alignment_iterations]
type = "integer"
default = 3
min = 1
doc = "DTW alignment passes: align to the reference, replace the reference by the mean of the aligned demonstrations, repeat; the first reference is the medoid demonstration (smallest summed DTW cost to the others)"

[alignment_smoothing]
type = "integer"
default = 5
min = 1
doc = "Samples of the moving average that smooths each demonstration's DTW time warp"

[after_end]
type = "string"
default = "hold"
choices = ["hold", "extrapolate"]
doc = "Beyond the reference's duration T: hold (t stays at T; x̂ = g, the demonstrations' mean end point, and ẋ̂ = -(terminal_rate / T)(x - g), a first-order approach to it: the robot ends at the goal at rest, whatever the adaptive stiffness, which is near zero there) or extrapolate (GMR given t > T, outside the trained range: the components' linear trends carry the target away)"

[terminal_rate]
type = "float"
default = 4.0
min = 0.0
doc = "With after_end = \"hold\": the rate of the approach to g, in units of 1/T (as hmm's terminal_rate)"
)toml" + sdk::em_params({1e-3, "per_dimension"}) +
                                  sdk::workspace_params();
  return text.c_str();
}

TgmrConfig parse_config(const sdk::Config& c) {
  TgmrConfig t;
  const int64_t K = c.get_int("num_states");
  if (K < 1 || K > 1000)
    throw Error(c.qualified("num_states") + ": expected 1..1000, got " + std::to_string(K));
  t.em.num_states = static_cast<int>(K);
  t.em.init = c.get_choice<math::EmOptions::Init>(
      "init",
      {{"time_split", math::EmOptions::Init::kbins}, {"kmeans", math::EmOptions::Init::kmeans}});
  sdk::read_em_options(c, t.em);
  const int64_t iterations = c.get_int("alignment_iterations");
  if (iterations < 1 || iterations > 100)
    throw Error(c.qualified("alignment_iterations") + ": expected 1..100");
  t.alignment.iterations = static_cast<int>(iterations);
  const int64_t smoothing = c.get_int("alignment_smoothing");
  if (smoothing < 1 || smoothing > 10000)
    throw Error(c.qualified("alignment_smoothing") + ": expected 1..10000");
  t.alignment.smoothing = static_cast<int>(smoothing);
  t.hold_at_end = c.get_choice<bool>("after_end", {{"hold", true}, {"extrapolate", false}});
  t.terminal_rate = c.get_double("terminal_rate");
  if (!(t.terminal_rate >= 0)) throw Error(c.qualified("terminal_rate") + ": expected >= 0");
  t.box = sdk::read_workspace_params(c);
  return t;
}

}  // namespace mimic::tgmr
