#include "stiffness.hpp"

#include <algorithm>
#include <cmath>

namespace mimic::adaptive_pd {

double adaptive_stiffness(double kp_max, double log_likelihood, double log_likelihood_min,
                          double log_likelihood_max) noexcept {
  const double range = log_likelihood_max - log_likelihood_min;
  if (std::isnan(log_likelihood)) return kp_max;  // no information: attract as far as allowed
  if (!(range > 0)) return log_likelihood < log_likelihood_max ? kp_max : 0.0;
  const double kp = kp_max * (log_likelihood_max - log_likelihood) / range;  // Eq. (4)
  return std::clamp(kp, 0.0, kp_max);
}

}  // namespace mimic::adaptive_pd
