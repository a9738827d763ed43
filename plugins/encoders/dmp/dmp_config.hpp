// Parameters of the `dmp` encoder (`mimic describe dmp`): Dynamic Movement Primitives in the
// reformulation of the paper's Appendix B, discrete and periodic.
#pragma once

#include "core/sdk/config.hpp"

namespace mimic::dmp {

enum class Mode { discrete, periodic };
/// Where the kernel centres μ_i^s sit (discrete mode).
enum class Spacing {
  time,   ///< equally spaced in time over the demonstrations' duration: μ_i^s = exp(-α t_i)
  phase,  ///< equally spaced in s between 1 and 0, as printed in Appendix B
};

/// Every member is set from the configuration by the parameter table (table()), which holds
/// each parameter's one default.
struct DmpConfig {
  Mode mode{};
  int num_basis{};       ///< K kernels
  double alpha{};        ///< decay of ṡ = -α s; 0 = from the demonstrations' duration
  double final_phase{};  ///< s at the end of the mean demonstration when alpha = 0
  double period{};       ///< T of ṡ = 2π/T (s), periodic mode
  double kv{};           ///< κV; κP = κV² / 4 (critically damped)
  double width{};        ///< kernel standard deviation / centre spacing
  Spacing spacing{};
  double ridge{};          ///< λ of the least squares, relative to mean(diag(HᵀH))
  bool goal_from_demos{};  ///< discrete: μ_K^x = the demonstrations' mean final position
};

/// Reads and checks the configuration; errors name the key (num_basis = 0, negative width,
/// period missing in periodic mode, ...).
/// The parameters of `dmp`: its schema (`mimic describe dmp`) and how each is read.
const ParamTable<DmpConfig>& table();

/// Reads and checks the configuration; errors name the key.
DmpConfig parse_config(const sdk::Config& c);

}  // namespace mimic::dmp
