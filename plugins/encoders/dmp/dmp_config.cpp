#include "dmp_config.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::dmp {

const char* params() {
  return R"toml(
[mode]
type = "string"
default = "discrete"
choices = ["discrete", "periodic"]
doc = "discrete: canonical system ṡ = -α s from s = 1, the attractor converges to the last centre (Appendix B); periodic: ṡ = 2π/T, kernels on the circle (von Mises), the motion repeats with period T"

[num_basis]
type = "integer"
default = 4
min = 1
doc = "Number K of kernels h_i(s) and attractor centres μ_i^x"

[alpha]
type = "float"
default = 0.0
min = 0.0
doc = "Decay α of ṡ = -α s (1/s). 0: chosen so that s falls from 1 to final_phase over the demonstrations' mean duration (the printed α = 0.1 leaves s near 1 over a 0.6 s VITE movement)"

[final_phase]
type = "float"
default = 0.01
min = 1e-12
max = 0.999
doc = "s at the end of the demonstrations when alpha = 0"

[period]
type = "float"
default = 0.0
min = 0.0
doc = "Period T (s) of ṡ = 2π/T; required (> 0) when mode = \"periodic\" (the paper gives it explicitly)"

[kv]
type = "float"
default = 25.0
min = 0.0
doc = "Damping κV of Eq. (5); κP = κV²/4 (critically damped). Give the controller the same fixed gains (adaptive_pd: gain = \"fixed\", kv, kp = kv²/4)"

[width]
type = "float"
default = 1.0
min = 0.0
doc = "Kernel standard deviation as a fraction of the spacing between neighbouring centres (in time, in s, or in angle)"

[spacing]
type = "string"
default = "time"
choices = ["time", "phase"]
doc = "Discrete mode: centres equally spaced in time over the demonstrations (μ_i^s = exp(-α t_i), Gaussians in the canonical time -ln(s)/α), or equally spaced in s between 1 and 0 as printed (which crowds them into the first part of the motion)"

[goal]
type = "string"
default = "demonstrations"
choices = ["demonstrations", "fit"]
doc = "Discrete mode: the last centre μ_K^x, where the motion converges (s → 0), is the demonstrations' mean final position (the DMP's goal; the other centres are fitted around it), or fitted by the least squares like the others (it then extrapolates the attractors and can miss the goal)"

[ridge]
type = "float"
default = 0.0
min = 0.0
doc = "Ridge λ of the least squares for μ_i^x (Ceres), relative to the mean diagonal of HᵀH"
)toml";
}

DmpConfig parse_config(const sdk::Config& c) {
  DmpConfig d;
  d.mode = c.get_choice<Mode>("mode", {{"discrete", Mode::discrete}, {"periodic", Mode::periodic}});
  const int64_t K = c.get_int("num_basis");
  if (K < 1 || K > 10000)
    throw Error(c.qualified("num_basis") + ": expected 1..10000, got " + std::to_string(K));
  d.num_basis = static_cast<int>(K);
  d.alpha = c.get_double("alpha");
  if (d.alpha < 0) throw Error(c.qualified("alpha") + ": expected >= 0 (0 = from the data)");
  d.final_phase = c.get_double("final_phase");
  if (!(d.final_phase > 0 && d.final_phase < 1))
    throw Error(c.qualified("final_phase") + ": expected in (0, 1)");
  d.period = c.get_double("period");
  if (d.period < 0) throw Error(c.qualified("period") + ": expected > 0 seconds");
  if (d.mode == Mode::periodic && !(d.period > 0))
    throw Error(c.qualified("period") +
                ": missing; mode = \"periodic\" needs the period T in seconds (> 0)");
  d.kv = c.get_double("kv");
  if (!(d.kv > 0)) throw Error(c.qualified("kv") + ": expected > 0");
  d.width = c.get_double("width");
  if (!(d.width > 0)) throw Error(c.qualified("width") + ": expected > 0");
  d.spacing =
      c.get_choice<Spacing>("spacing", {{"time", Spacing::time}, {"phase", Spacing::phase}});
  d.goal_from_demos = c.get_choice<bool>("goal", {{"demonstrations", true}, {"fit", false}});
  d.ridge = c.get_double("ridge");
  if (d.ridge < 0) throw Error(c.qualified("ridge") + ": expected >= 0");
  return d;
}

}  // namespace mimic::dmp
