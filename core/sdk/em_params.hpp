// The EM parameters shared by the encoders fitted by Expectation-Maximisation (`hmm`:
// Baum-Welch, Sec. II; `tgmr`: a GMM, Sec. III-B), as a parameter group their tables include.
#pragma once

#include <string>

#include "core/math/em_options.hpp"
#include "core/params/param_table.hpp"

namespace mimic::sdk {

/// Schema defaults that differ between encoders.
struct EmDefaults {
  double regularization = 1e-2;
  const char* ridge_scale = "mean_variance";  ///< "mean_variance" | "per_dimension"
  double state_regularization = 0.0;
};

/// max_iterations, tolerance, seed, regularization, ridge_scale (num_states, init and the
/// callbacks are the encoder's own).
ParamTable<math::EmOptions> em_params(const EmDefaults& defaults);

}  // namespace mimic::sdk
