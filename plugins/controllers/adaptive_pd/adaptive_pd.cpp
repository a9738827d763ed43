// The extended control model (Sec. II-B): a PD controller tracking the
// encoder's desired position and velocity, Eq. (3),
//   ẍ = (ẋ̂ - ẋ) κV + (x̂ - x) κP(x),
// with κV = 1/Δt and κP(x) adapted to the likelihood of the current position
// under the model, Eq. (4). Fixed gains are an option (the paper's DMP uses them).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "core/sdk/controller.hpp"
#include "euler_stability.hpp"
#include "stiffness.hpp"

namespace {

/// The parameters of adaptive_pd.
struct PdSettings {
  std::optional<double> kp_max;  ///< κP_max of Eq. (4); empty: "auto", from the time scale
  double stiffness_rate{};       ///< kp_max = "auto": κP_max = stiffness_rate κV / T
  bool fixed_gain{};             ///< gain = "fixed": κP = kp
  double kp{};                   ///< the fixed κP
  std::optional<double> kv;      ///< κV of Eq. (3); empty: "inverse_dt", κV = 1/Δt (Eq. 4)
};

const mimic::ParamTable<PdSettings>& table() {
  static const mimic::ParamTable<PdSettings> t = [] {
    mimic::ParamTable<PdSettings> t;
    t.number("kp_max", &PdSettings::kp_max, 2000.0)
        .min(0)
        .keyword("auto")
        .default_keyword("auto")
        .doc(
            "Maximum stiffness κP_max of Eq. (4) (the paper fixes 2000 empirically, at Δt = "
            "0.003 s on 0.6 s motions). With κV = 1/Δt a position error decays at the rate "
            "κP Δt (1/s), so the same κP_max pulls harder at a coarser Δt and, relative to "
            "the motion, on a longer one. \"auto\": κP_max = stiffness_rate κV / T with T the "
            "demonstrations' mean duration (the host gives it, mimic.controller.time_scale/1), "
            "so that at κP_max an error decays by e^stiffness_rate over one demonstration at "
            "every time scale. κP is capped at (2 - κV Δt)/Δt², the deadbeat gain 1/Δt² "
            "with κV = 1/Δt, which the Euler step cannot exceed without overshooting (at "
            "twice it, every position error grows)");
    t.number("stiffness_rate", &PdSettings::stiffness_rate, 3.6)  // 2000 × 0.003 × 0.6
        .above(0)
        .doc(
            "With kp_max = \"auto\": how many e-foldings a position error decays by over one "
            "demonstration's duration at κP_max. The default 3.6 is the paper's own setting "
            "(κP_max = 2000 at Δt = 0.003 s over 0.6 s motions: 2000 × 0.003 × 0.6)");
    t.choice("gain", &PdSettings::fixed_gain, "adaptive", {{"adaptive", false}, {"fixed", true}})
        .doc("adaptive: κP(x) from the encoder's log-likelihood, Eq. (4); fixed: κP = kp");
    t.number("kp", &PdSettings::kp, 0.0)
        .min(0)
        .doc(
            "Stiffness κP used when gain = \"fixed\"; reset refuses kp >= (4 - 2 κV "
            "Δt)/Δt², where the Euler step amplifies every position error");
    t.number("kv", &PdSettings::kv, 0.0)
        .min(0)
        .keyword("inverse_dt")
        .default_keyword("inverse_dt")
        .doc("Damping κV of Eq. (3); \"inverse_dt\" is the paper's κV = 1/Δt (Eq. 4)");
    return t;
  }();
  return t;
}

class AdaptivePd final : public mimic::sdk::Controller,
                         public mimic::sdk::GainRange,
                         public mimic::sdk::TimeScale {
 public:
  /// ẋ̂ always; x̂ for the position term; L(x) for the adaptive κP (Eq. 4).
  static constexpr mimic_capabilities kNeeds =
      MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_LOG_LIKELIHOOD;

  explicit AdaptivePd(const mimic::sdk::Config& c) : s_(c.read(table())) {}

  /// With a fixed gain there is no L(x) to read; with κP = 0, no x̂ either.
  void capabilities(mimic_capability_set& c) const {
    if (s_.fixed_gain) c.needs &= ~MIMIC_CAP_LOG_LIKELIHOOD;
    if (s_.fixed_gain && s_.kp == 0.0) c.needs &= ~MIMIC_CAP_TARGET_POSITION;
  }

  /// mimic.controller.time_scale/1: the demonstrations' duration, for kp_max = "auto".
  void set_time_scale(const mimic_time_scale& scale) override { duration_ = scale.duration; }

  /// mimic.controller.gain_range/1: κV, and κP between 0 and κP_max capped at the deadbeat
  /// gain (adaptive), or the fixed κP. The cap is computed here and nowhere else.
  mimic_gain_range gain_range(double dt) const override {
    check_gains(dt);
    const double kv = damping(dt);
    mimic_gain_range g{};
    g.kv_min = g.kv_max = kv;
    if (s_.fixed_gain) {
      g.kp_min = g.kp_max = s_.kp;
    } else {
      g.kp_min = 0.0;
      g.kp_max = std::min(kp_max(dt), mimic::adaptive_pd::euler_stiffness_cap(kv, dt));
    }
    return g;
  }

  void reset(int dim, double dt) override {
    check_gains(dt);
    kp_max_ = s_.fixed_gain ? 0.0 : kp_max(dt);
    dim_ = dim;
  }

  mimic_status step(const mimic_state& now, const mimic_target& target, double dt,
                    mimic_command& out, mimic_error* err) noexcept override {
    using mimic::sdk::fail;
    if (now.dim != dim_ || target.dim != dim_ || out.dim != dim_)
      return fail(err, MIMIC_E_ARGUMENT, "adaptive_pd", "step: dimension differs from reset");
    if (!(target.valid & MIMIC_TARGET_VELOCITY))
      return fail(err, MIMIC_E_ARGUMENT, "adaptive_pd",
                  "step: the encoder gave no desired velocity");
    const bool has_position = (target.valid & MIMIC_TARGET_POSITION) != 0;
    const double kv = damping(dt);  // Eq. (4): κV = 1/Δt
    double kp = s_.kp;
    if (!s_.fixed_gain) {
      if (!(target.valid & MIMIC_TARGET_LOG_LIKELIHOOD))
        return fail(err, MIMIC_E_ARGUMENT, "adaptive_pd",
                    "step: the encoder gives no log-likelihood; set controller.gain = \"fixed\"");
      kp = mimic::adaptive_pd::adaptive_stiffness(
          kp_max_, target.log_likelihood, target.log_likelihood_min, target.log_likelihood_max);
      // At a coarse Δt, κP_max can exceed what the Euler step can use: cap κP at the deadbeat
      // gain (euler_stability.hpp), 1/Δt² with κV = 1/Δt, above which the pull overshoots.
      kp = std::min(kp, mimic::adaptive_pd::euler_stiffness_cap(kv, dt));
    }
    if (!has_position) kp = 0.0;
    for (int d = 0; d < dim_; ++d) {
      const double velocity_term = (target.velocity[d] - now.velocity[d]) * kv;  // ẍ^V of Eq. (3)
      const double position_term = has_position ? (target.position[d] - now.position[d]) * kp : 0.0;
      out.acceleration[d] = velocity_term + position_term;  // Eq. (3)
    }
    out.kp = kp;
    out.kv = kv;
    return MIMIC_OK;
  }

 private:
  /// Rejects gains for which the Euler step diverges (euler_stability.hpp): a damping with
  /// κV·Δt >= 2, or a fixed stiffness at or above (4 - 2 κV·Δt)/Δt². The adaptive stiffness is
  /// capped in step instead, so that the paper's κP_max works at any control period.
  void check_gains(double dt) const {
    const double kv = damping(dt);
    if (!(kv * dt < 2.0)) {
      std::ostringstream m;
      m << "controller.kv = " << kv << " at dt = " << dt << " s: κV·Δt = " << kv * dt
        << ", the Euler step diverges (expected kv < 2/Δt = " << 2.0 / dt << ")";
      throw mimic::Error(m.str());
    }
    const double limit = mimic::adaptive_pd::euler_stiffness_limit(kv, dt);
    if (s_.fixed_gain && !(s_.kp < limit)) {
      std::ostringstream m;
      m << "controller.kp = " << s_.kp << " at dt = " << dt
        << " s: the Euler step diverges at that stiffness (expected kp < " << limit
        << ", i.e. (4 - 2 κV·Δt)/Δt²)";
      throw mimic::Error(m.str());
    }
  }

  /// κV: the given one, or the paper's 1/Δt (Eq. 4).
  double damping(double dt) const { return s_.kv.value_or(1.0 / dt); }

  /// κP_max: the given one, or ("auto") stiffness_rate κV / T, under which a position error
  /// decays as e^(-(κP/κV) t) (the velocity loop settles first), i.e. by e^stiffness_rate over
  /// the demonstrations' mean duration T.
  double kp_max(double dt) const {
    if (s_.kp_max) return *s_.kp_max;
    if (!(duration_ > 0))
      throw mimic::Error(
          "controller.kp_max = \"auto\" needs the demonstrations' duration, which this host did "
          "not give (mimic.controller.time_scale/1); give kp_max a number");
    return s_.stiffness_rate * damping(dt) / duration_;
  }

  PdSettings s_;
  double duration_ = 0.0;  ///< T from the host, for kp_max = "auto"
  double kp_max_ = 0.0;    ///< κP_max at the reset's Δt
  int dim_ = 0;
};

}  // namespace

MIMIC_EXPORT_CONTROLLER(
    AdaptivePd, "adaptive_pd", "1.2.0",
    "Extended model (Eq. 3): PD tracking of the target with likelihood-adaptive stiffness (Eq. "
    "4)",
    mimic::sdk::params_toml(table()))
