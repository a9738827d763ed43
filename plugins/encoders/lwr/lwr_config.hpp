// Parameters of the `lwr` encoder (`mimic describe lwr`): memory-based Locally Weighted
// Regression (Atkeson, Moore & Schaal [25]), the LWR baseline of Sec. III-B.
#pragma once

#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::lwr {

/// The parameter schema (TOML).
const char* params();

enum class CrossValidation { leave_one_out, leave_one_demo_out };

/// Every member is set by parse_config from the configuration, whose absent keys the plugin's
/// schema (params()) fills: the schema holds each default, once.
struct LwrConfig {
  bool fit_bandwidth{};  ///< bandwidth = "fit"
  double bandwidth{};    ///< kernel width / each dimension's std (given, or the fit's start)
  CrossValidation cross_validation{};
  int cv_points{};           ///< samples whose held-out error the fit minimises
  double ridge{};            ///< on the local slopes, relative to the total kernel weight
  sdk::WorkspaceParams box;  ///< W of Eq. (4)
};

/// Reads and checks the configuration; errors name the key (a negative bandwidth, ...).
LwrConfig parse_config(const sdk::Config& c);

}  // namespace mimic::lwr
