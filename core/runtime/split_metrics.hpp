// The "train" and "test" blocks of metrics.json (issue 11): every rollout that started from a
// demonstration is scored against that demonstration alone, over the time it took
// (core/eval/demo_comparison.hpp: M1-M3, DTWD, SEA), the encoder's velocities on the
// demonstration's own points are compared with the demonstrated ones (velocity RMSE, ė), and
// every rollout's end is checked against the goal (goal_reaching.hpp). The training
// demonstrations' rollouts go into "train", the held-out ones' ([data] test) into "test".
//
// Choice (the paper's encoders are not all fields f(x) of the position alone): the velocity
// the encoder gives at a demonstration's point is its target velocity ẋ̂ there, with the encoder
// reset at the demonstration's first sample and stepped through its samples in order, each
// with its own interval: one call per point and no rollout, the forward variable (or a DMP's
// phase) advancing along the demonstration as it would along a reproduction that follows it.
// An encoder that gives no velocity target, or one that is zero at every point (the dmp
// encoder's ẋ̂ = 0: its velocity comes from the PD term of Eq. 5, a second-order system with no
// velocity field), has no velocity RMSE or ė (null).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "core/runtime/data_source.hpp"
#include "core/runtime/handles.hpp"
#include "core/runtime/pipeline_settings.hpp"
#include "core/runtime/reproduction.hpp"

namespace mimic {

/// The encoder's target velocity at each sample of `demo` (D x T), stepped as above; nullopt
/// when it gave a velocity target at none of them, zero at all of them, or refused the start or
/// a step.
std::optional<Eigen::MatrixXd> velocity_along(EncoderHandle& encoder, const Demonstration& demo);

/// Adds to metrics.json's attempts (in the order of `attempts`): "split" and the
/// demonstration's number in its source, the comparison with that demonstration, the velocity
/// errors on its points, and for every completed attempt its final distance to the goal (the
/// training demonstrations' mean end), its final speed and whether it reached the goal; then the
/// "train" and "test" blocks (means over their completed attempts, the count that reached the
/// goal, the tolerances used). Steps the encoder (it is reset for each demonstration).
void add_split_metrics(nlohmann::json& metrics, EncoderHandle& encoder,
                       const std::vector<Attempt>& attempts, const DemoSplit& split,
                       const MetricsSettings& settings);

}  // namespace mimic
