// Parameters of the `tgmr` encoder (`mimic describe tgmr`): time-dependent GMR, the first
// baseline of Sec. III-B (Calinon et al. [12]).
#pragma once

#include "core/eval/time_alignment.hpp"
#include "core/math/em_options.hpp"
#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::tgmr {

/// Every member is set from the configuration by the parameter table (table()), which holds
/// each parameter's one default.
struct TgmrConfig {
  math::EmOptions em;  ///< num_states, init, iterations, tolerance, seed, ridge
  AlignmentOptions alignment;
  sdk::WorkspaceParams box;  ///< W of Eq. (4)
  bool hold_at_end{};        ///< after_end: t stays at the duration T
  double terminal_rate{};    ///< then x̂ = g, ẋ̂ = -(terminal_rate / T)(x - g)
};

/// The parameters of `tgmr`: its schema (`mimic describe tgmr`) and how each is read.
const ParamTable<TgmrConfig>& table();

/// Reads and checks the configuration; errors name the key.
TgmrConfig parse_config(const sdk::Config& c);

}  // namespace mimic::tgmr
