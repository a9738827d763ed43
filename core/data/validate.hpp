// Checks on a set of demonstrations before anything learns from it (Sec. II assumes D x T
// positions and velocities sampled at increasing times). Every loader and generator calls
// validate_demo_set last, so a model never sees a NaN, a ragged set or a 2-sample demo.
//
// Messages name the source, the demo (1-based, with its label), the row (1-based sample)
// and what was expected, e.g.
//   "GShape.mat: demo 3 (GShape.mat demo 3): row 12: position[2] is NaN (expected a finite value)"
#pragma once

#include <string_view>

#include "core/signal/demonstration.hpp"

namespace mimic {

/// The fewest samples a demonstration may have (central differences need three).
inline constexpr int kMinDemoSamples = 3;

/// Throws mimic::Error (argument) if `set` has no demonstrations; a demonstration with fewer
/// than kMinDemoSamples samples or zero dimensions; t, position or velocity of inconsistent
/// shape; a dimension different from the first demonstration's; a non-finite value in t,
/// position or velocity; or t not strictly increasing. `source` names the file or generator.
void validate_demo_set(const DemoSet& set, std::string_view source);

/// Throws mimic::Error (argument) unless every demonstration has `expected_dim` rows:
///   "<what>: data has D = 3 but the model was learned on D = 2".
/// `what` says who is asking ("hmm: reset"); an empty set is not checked.
void check_dimension(const DemoSet& set, int expected_dim, std::string_view what);

}  // namespace mimic
