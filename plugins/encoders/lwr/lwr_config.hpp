// Parameters of the `lwr` encoder (`mimic describe lwr`): memory-based Locally Weighted
// Regression (Atkeson, Moore & Schaal [25]), the LWR baseline of Sec. III-B.
#pragma once

#include <optional>

#include "core/sdk/config.hpp"
#include "core/sdk/workspace_params.hpp"

namespace mimic::lwr {

enum class CrossValidation { leave_one_out, leave_one_demo_out };

/// Every member is set from the configuration by the parameter table (table()), which holds
/// each parameter's one default.
struct LwrConfig {
  /// Kernel width / each dimension's standard deviation; empty: bandwidth = "fit".
  std::optional<double> bandwidth;
  double bandwidth_init{};  ///< the fit's start
  bool fit_bandwidth() const { return !bandwidth; }
  /// The given width, or the fit's start.
  double initial_bandwidth() const { return bandwidth.value_or(bandwidth_init); }
  CrossValidation cross_validation{};
  int cv_points{};           ///< samples whose held-out error the fit minimises
  double ridge{};            ///< on the local slopes, relative to the total kernel weight
  sdk::WorkspaceParams box;  ///< W of Eq. (4)
};

/// The parameters of `lwr`: its schema (`mimic describe lwr`) and how each is read.
const ParamTable<LwrConfig>& table();

/// Reads and checks the configuration; errors name the key.
LwrConfig parse_config(const sdk::Config& c);

}  // namespace mimic::lwr
