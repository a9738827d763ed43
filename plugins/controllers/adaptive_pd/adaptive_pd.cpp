// The extended control model (Sec. II-B): a PD controller tracking the
// encoder's desired position and velocity, Eq. (3),
//   ẍ = (ẋ̂ - ẋ) κV + (x̂ - x) κP(x),
// with κV = 1/Δt and κP(x) adapted to the likelihood of the current position
// under the model, Eq. (4). Fixed gains are an option (the paper's DMP uses them).
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/sdk/controller.hpp"
#include "euler_stability.hpp"
#include "stiffness.hpp"

namespace {

constexpr char kParams[] = R"toml(
[kp_max]
type = "float"
default = 2000.0
min = 0.0
doc = "Maximum stiffness κP_max of Eq. (4) (the paper fixes 2000 empirically, at Δt = 0.003 s). With κV = 1/Δt a position error decays at the rate κP Δt (1/s), so the same κP_max pulls harder at a coarser Δt; it should exceed the demonstrations' own dynamics to bring the robot back. κP is capped at (2 - κV Δt)/Δt², the deadbeat gain 1/Δt² with κV = 1/Δt, which the Euler step cannot exceed without overshooting (at twice it, every position error grows)"

[gain]
type = "string"
default = "adaptive"
choices = ["adaptive", "fixed"]
doc = "adaptive: κP(x) from the encoder's log-likelihood, Eq. (4); fixed: κP = kp"

[kp]
type = "float"
default = 0.0
min = 0.0
doc = "Stiffness κP used when gain = \"fixed\"; reset refuses kp >= (4 - 2 κV Δt)/Δt², where the Euler step amplifies every position error"

[kv]
type = "float|string"
default = "inverse_dt"
choices = ["inverse_dt"]
min = 0.0
doc = "Damping κV of Eq. (3); \"inverse_dt\" is the paper's κV = 1/Δt (Eq. 4)"
)toml";

class AdaptivePd final : public mimic::sdk::Controller, public mimic::sdk::GainRange {
 public:
  /// ẋ̂ always; x̂ for the position term; L(x) for the adaptive κP (Eq. 4).
  static constexpr mimic_capabilities kNeeds =
      MIMIC_CAP_TARGET_VELOCITY | MIMIC_CAP_TARGET_POSITION | MIMIC_CAP_LOG_LIKELIHOOD;

  explicit AdaptivePd(const mimic::sdk::Config& c)
      : kp_max_(c.get_double("kp_max")),
        fixed_gain_(c.get_string("gain") == "fixed"),
        kp_fixed_(c.get_double("kp")),
        kv_inverse_dt_(!c.has("kv") || c.is_string("kv")),
        kv_fixed_(kv_inverse_dt_ ? 0.0 : c.get_double("kv")) {
    const std::string gain = c.get_string("gain");
    if (gain != "adaptive" && gain != "fixed")
      throw mimic::Error("controller.gain: expected \"adaptive\" or \"fixed\", got \"" + gain +
                         "\"");
    if (c.is_string("kv") && c.get_string("kv") != "inverse_dt")
      throw mimic::Error("controller.kv: expected a number or \"inverse_dt\"");
    if (kp_max_ < 0 || kp_fixed_ < 0 || kv_fixed_ < 0)
      throw mimic::Error("controller: gains must be >= 0");
  }

  /// With a fixed gain there is no L(x) to read; with κP = 0, no x̂ either.
  void capabilities(mimic_capability_set& c) const {
    if (fixed_gain_) c.needs &= ~MIMIC_CAP_LOG_LIKELIHOOD;
    if (fixed_gain_ && kp_fixed_ == 0.0) c.needs &= ~MIMIC_CAP_TARGET_POSITION;
  }

  /// mimic.controller.gain_range/1: κV, and κP between 0 and κP_max capped at the deadbeat
  /// gain (adaptive), or the fixed κP. The cap is computed here and nowhere else.
  mimic_gain_range gain_range(double dt) const override {
    check_gains(dt);
    const double kv = kv_inverse_dt_ ? 1.0 / dt : kv_fixed_;
    mimic_gain_range g{};
    g.kv_min = g.kv_max = kv;
    if (fixed_gain_) {
      g.kp_min = g.kp_max = kp_fixed_;
    } else {
      g.kp_min = 0.0;
      g.kp_max = std::min(kp_max_, mimic::adaptive_pd::euler_stiffness_cap(kv, dt));
    }
    return g;
  }

  void reset(int dim, double dt) override {
    check_gains(dt);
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
    const double kv = kv_inverse_dt_ ? 1.0 / dt : kv_fixed_;  // Eq. (4): κV = 1/Δt
    double kp = kp_fixed_;
    if (!fixed_gain_) {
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
    const double kv = kv_inverse_dt_ ? 1.0 / dt : kv_fixed_;
    if (!(kv * dt < 2.0)) {
      std::ostringstream m;
      m << "controller.kv = " << kv << " at dt = " << dt << " s: κV·Δt = " << kv * dt
        << ", the Euler step diverges (expected kv < 2/Δt = " << 2.0 / dt << ")";
      throw mimic::Error(m.str());
    }
    const double limit = mimic::adaptive_pd::euler_stiffness_limit(kv, dt);
    if (fixed_gain_ && !(kp_fixed_ < limit)) {
      std::ostringstream m;
      m << "controller.kp = " << kp_fixed_ << " at dt = " << dt
        << " s: the Euler step diverges at that stiffness (expected kp < " << limit
        << ", i.e. (4 - 2 κV·Δt)/Δt²)";
      throw mimic::Error(m.str());
    }
  }

  double kp_max_;
  bool fixed_gain_;
  double kp_fixed_;
  bool kv_inverse_dt_;
  double kv_fixed_;
  int dim_ = 0;
};

}  // namespace

MIMIC_EXPORT_CONTROLLER(
    AdaptivePd, "adaptive_pd", "1.1.0",
    "Extended model (Eq. 3): PD tracking of the target with likelihood-adaptive "
    "stiffness (Eq. 4)",
    kParams)
