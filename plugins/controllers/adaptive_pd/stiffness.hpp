// The likelihood-adaptive stiffness of Eq. (4).
#pragma once

namespace mimic::adaptive_pd {

/// Eq. (4): κP(x) = κP_max (L_max - L(x)) / (L_max - L_min), clamped to [0, κP_max].
/// Near the demonstrations (L close to L_max) the gain vanishes and the robot
/// follows the learned velocities; far away it rises to κP_max and pulls the
/// robot back towards the closest Gaussians. When L_max <= L_min (a degenerate
/// workspace) the gain is κP_max below L_max and 0 at or above it.
double adaptive_stiffness(double kp_max, double log_likelihood, double log_likelihood_min,
                          double log_likelihood_max) noexcept;

}  // namespace mimic::adaptive_pd
