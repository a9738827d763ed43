// Stability analysis of a fitted model (Sec. II-A, Figs. 1-2, Appendix A), written
// to stability.json: per state, the poles and equilibrium of the basic model
// (Eq. 2) and the 2D poles of the extended model (Eq. 3) in continuous and
// discrete time (the semi-implicit Euler map of the reproduction loop), with a
// stable/unstable verdict, at κP = 0 and at κP = κP_max.
//
// The extended model depends on how the encoder forms x̂; each reading is an
// affine target x̂ = P x + Q ẋ + r per state:
//   gmr_on_velocity (Appendix A):  P = 0,      Q = M',  r = v'
//   gmr_on_desired_velocity:       P = M' A,   Q = 0,   r = M' b + v'
//   weighted_centers:              P = 0,      Q = 0,   r = μ^x
// so ẍ = (A x + b - ẋ) κV + (x̂ - x) κP = C ẋ + C' x + C'' with
//   C = κP Q - κV I,  C' = κV A + κP (P - I),  C'' = κV b + κP r.
#pragma once

#include <toml++/toml.h>
#include <nlohmann/json.hpp>
#include <string>

namespace mimic {

struct StabilitySettings {
  double dt = 0.003;
  double kv = 1.0 / 0.003;
  double kp_max = 2000.0;
  std::string target_position = "gmr_on_desired_velocity";
};

/// `inspect` is an encoder's inspect document ({"dim", "gaussians": [...]}).
/// Returns the stability.json document; states without Gaussians give an empty list.
nlohmann::json stability_report(const nlohmann::json& inspect, const StabilitySettings& settings);

}  // namespace mimic
