// Parameters of the `tgmr` encoder (`mimic describe tgmr`): time-dependent GMR, the first
// baseline of Sec. III-B (Calinon et al. [12]).
#pragma once

#include "core/eval/time_alignment.hpp"
#include "core/math/em_options.hpp"
#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::tgmr {

/// The parameter schema (TOML).
const char* params();

/// Every member is set by parse_config from the configuration, whose absent keys the plugin's
/// schema (params()) fills: the schema holds each default, once.
struct TgmrConfig {
  math::EmOptions em;  ///< num_states, init, iterations, tolerance, seed, ridge
  AlignmentOptions alignment;
  sdk::WorkspaceParams box;  ///< W of Eq. (4)
  bool hold_at_end{};        ///< after_end: t stays at the duration T
  double terminal_rate{};    ///< then x̂ = g, ẋ̂ = -(terminal_rate / T)(x - g)
};

/// Reads and checks the configuration; errors name the key.
TgmrConfig parse_config(const sdk::Config& c);

}  // namespace mimic::tgmr
