// Parameters of the `lwpr` encoder (`mimic describe lwpr`): Locally Weighted Projection
// Regression (Vijayakumar, D'Souza & Schaal 2005) of ẋ on x, the LWPR baseline of Sec. III-B.
#pragma once

#include "core/math/lwpr_options.hpp"
#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::lwpr {

/// Every member is set from the configuration by the parameter table (table()), which holds
/// each parameter's one default.
struct LwprConfig {
  math::LwprOptions options;   ///< the algorithm's parameters (normalisation set from the data)
  int passes{};                ///< shuffled passes over the data (the paper: 10)
  int num_receptive_fields{};  ///< target field count (0: keep w_gen as given)
  sdk::WorkspaceParams box;    ///< W of Eq. (4)
};

/// The parameters of `lwpr`: its schema (`mimic describe lwpr`) and how each is read.
const ParamTable<LwprConfig>& table();

/// Reads and checks the configuration; errors name the key.
LwprConfig parse_config(const sdk::Config& c);

}  // namespace mimic::lwpr
