// Stability analysis of a fitted model (Sec. II-A, Figs. 1-2, Appendix A), written to
// stability.json: per state, the poles and equilibrium of the basic model (Eq. 2) and the 2D
// poles of the extended model (Eq. 3) in continuous and discrete time (the semi-implicit
// Euler map of the reproduction loop), with a stable/unstable verdict, at κP = 0 and at the
// largest κP the controller reaches.
//
// Everything comes through the ABI: the states from the encoder's mimic.encoder.state_space/1
// (A, b and the affine target x̂ = P x + Q ẋ + r each state gives), the gains from the
// controller's mimic.controller.gain_range/1. With ẋ̂ = A x + b,
//   ẍ = (A x + b - ẋ) κV + (x̂ - x) κP = C ẋ + C' x + C'',
//   C = κP Q - κV I,  C' = κV A + κP (P - I),  C'' = κV b + κP r.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/runtime/handles.hpp"

namespace mimic {

struct StabilitySettings {
  double dt = 0.003;
  double kv = 1.0 / 0.003;  ///< κV (the controller's largest)
  double kp_max = 0.0;      ///< the largest κP the controller reaches at dt
  std::string gains_from;   ///< "controller 'adaptive_pd'", or why the gains are assumed
};

/// The gains of `controller` at dt (its gain_range extension), or the paper's κV = 1/Δt with
/// κP = 0 and a note when it has none.
StabilitySettings stability_settings(ControllerHandle& controller, double dt);

/// Returns the stability.json document.
nlohmann::json stability_report(const std::vector<LinearState>& states,
                                const StabilitySettings& settings);

/// state_space.json of a run: the states and the gains, so that `mimic analyze` can redo the
/// analysis from the run folder alone.
nlohmann::json state_space_json(const std::vector<LinearState>& states,
                                const StabilitySettings& settings);
/// Reads it back; throws mimic::Error naming `where` and the member on anything malformed.
std::pair<std::vector<LinearState>, StabilitySettings> state_space_from_json(
    const nlohmann::json& j, const std::string& where);

}  // namespace mimic
