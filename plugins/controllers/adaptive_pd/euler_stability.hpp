// Whether the PD command of Eq. (3), integrated by the robot's semi-implicit Euler step
// (ẋ <- ẋ + ẍ Δt, then x <- x + ẋ Δt: the point_mass robot's default), damps a position error
// or amplifies it. With a fixed target the error e = x - x̂ and its rate v follow
//   v' = (1 - κV Δt) v - κP Δt e,   e' = e + Δt v',
// a 2x2 linear map of trace 2 - κV Δt - κP Δt² and determinant 1 - κV Δt. By the Jury
// criterion its eigenvalues lie inside the unit circle iff
//   0 < κV Δt < 2   and   κP Δt² < 4 - 2 κV Δt,
// which with the paper's κV = 1/Δt is κP < 2/Δt². Above the bound every step makes the error
// larger, whatever the encoder does. Half the bound, (2 - κV Δt)/Δt², is with κV = 1/Δt the
// deadbeat gain 1/Δt² (the error map's eigenvalues are both 0): the stiffest pull that does
// not overshoot.
#pragma once

namespace mimic::adaptive_pd {

/// The largest stiffness for which the Euler step is stable with damping kv at period dt:
/// (4 - 2 kv dt) / dt². Not positive when kv dt >= 2 (the damping alone already diverges).
double euler_stiffness_limit(double kv, double dt) noexcept;

/// Half of euler_stiffness_limit, (2 - kv dt) / dt²: 1/Δt², the deadbeat gain, with κV = 1/Δt.
/// Never negative (0 when kv dt >= 2).
double euler_stiffness_cap(double kv, double dt) noexcept;

}  // namespace mimic::adaptive_pd
