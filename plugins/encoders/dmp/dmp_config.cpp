#include "dmp_config.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::dmp {

const ParamTable<DmpConfig>& table() {
  static const ParamTable<DmpConfig> t = [] {
    ParamTable<DmpConfig> t;
    t.choice("mode", &DmpConfig::mode, "discrete",
             {{"discrete", Mode::discrete}, {"periodic", Mode::periodic}})
        .doc(
            "discrete: canonical system ṡ = -α s from s = 1, the attractor converges to the "
            "last centre (Appendix B); periodic: ṡ = 2π/T, kernels on the circle (von "
            "Mises), the motion repeats with period T");
    t.number("num_basis", &DmpConfig::num_basis, 4)
        .min(1)
        .max(10000)
        .doc("Number K of kernels h_i(s) and attractor centres μ_i^x");
    t.number("alpha", &DmpConfig::alpha, 0.0)
        .min(0)
        .doc(
            "Decay α of ṡ = -α s (1/s). 0: chosen so that s falls from 1 to final_phase "
            "over the demonstrations' mean duration (the printed α = 0.1 leaves s near 1 over "
            "a 0.6 s VITE movement)");
    t.number("final_phase", &DmpConfig::final_phase, 0.01)
        .min(1e-12)
        .max(0.999)
        .doc("s at the end of the demonstrations when alpha = 0");
    t.number("period", &DmpConfig::period, 0.0)
        .min(0)
        .doc(
            "Period T (s) of ṡ = 2π/T; required (> 0) when mode = \"periodic\" (the paper "
            "gives it explicitly)");
    t.number("kv", &DmpConfig::kv, 25.0)
        .above(0)
        .doc(
            "Damping κV of Eq. (5); κP = κV²/4 (critically damped). Give the controller the "
            "same fixed gains (adaptive_pd: gain = \"fixed\", kv, kp = kv²/4)");
    t.number("width", &DmpConfig::width, 1.0)
        .above(0)
        .doc(
            "Kernel standard deviation as a fraction of the spacing between neighbouring "
            "centres (in time, in s, or in angle)");
    t.choice("spacing", &DmpConfig::spacing, "time",
             {{"time", Spacing::time}, {"phase", Spacing::phase}})
        .doc(
            "Discrete mode: centres equally spaced in time over the demonstrations (μ_i^s = "
            "exp(-α t_i), Gaussians in the canonical time -ln(s)/α), or equally spaced in s "
            "between 1 and 0 as printed (which crowds them into the first part of the motion)");
    t.choice("goal", &DmpConfig::goal_from_demos, "demonstrations",
             {{"demonstrations", true}, {"fit", false}})
        .doc(
            "Discrete mode: the last centre μ_K^x, where the motion converges (s → 0), is "
            "the demonstrations' mean final position (the DMP's goal; the other centres are "
            "fitted around it), or fitted by the least squares like the others (it then "
            "extrapolates the attractors and can miss the goal)");
    t.number("ridge", &DmpConfig::ridge, 0.0)
        .min(0)
        .doc(
            "Ridge λ of the least squares for μ_i^x (Ceres), relative to the mean diagonal of "
            "HᵀH");
    t.check([](const DmpConfig& d, const std::string& section) {
      if (d.mode == Mode::periodic && !(d.period > 0))
        throw Error(section +
                    ".period: missing; mode = \"periodic\" needs the period T in seconds (> 0)");
    });
    t.all_learning_only();  // a DMP's step reads its model alone
    return t;
  }();
  return t;
}

DmpConfig parse_config(const sdk::Config& c) { return c.read(table()); }

}  // namespace mimic::dmp
