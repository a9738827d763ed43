// Parameters of the `lwpr` encoder (`mimic describe lwpr`): Locally Weighted Projection
// Regression (Vijayakumar, D'Souza & Schaal 2005) of ẋ on x, the LWPR baseline of Sec. III-B.
#pragma once

#include "core/math/lwpr_options.hpp"
#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::lwpr {

/// The parameter schema (TOML).
const char* params();

/// Every member is set by parse_config from the configuration, whose absent keys the plugin's
/// schema (params()) fills: the schema holds each default, once.
struct LwprConfig {
  math::LwprOptions options;   ///< the algorithm's parameters (normalisation set from the data)
  int passes{};                ///< shuffled passes over the data (the paper: 10)
  int num_receptive_fields{};  ///< target field count (0: keep w_gen as given)
  sdk::WorkspaceParams box;    ///< W of Eq. (4)
};

/// Reads and checks the configuration; errors name the key.
LwprConfig parse_config(const sdk::Config& c);

}  // namespace mimic::lwpr
