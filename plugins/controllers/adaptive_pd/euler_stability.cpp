#include "euler_stability.hpp"

#include <algorithm>

namespace mimic::adaptive_pd {

double euler_stiffness_limit(double kv, double dt) noexcept {
  return (4.0 - 2.0 * kv * dt) / (dt * dt);  // Jury: 1 + trace + det > 0
}

double euler_stiffness_cap(double kv, double dt) noexcept {
  return std::max(0.0, 0.5 * euler_stiffness_limit(kv, dt));
}

}  // namespace mimic::adaptive_pd
