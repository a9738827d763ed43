// Learning the `hmm` encoder's model: Baum-Welch over [x; ẋ] of every
// demonstration (Sec. II), optionally for every K of a range with the lowest
// BIC kept (Sec. V, [41]).
#pragma once

#include "core/sdk/encoder.hpp"
#include "core/signal/demonstration.hpp"
#include "hmm_config.hpp"
#include "hmm_model.hpp"

namespace mimic::hmm {

/// Each demonstration as ξ = [x; ẋ], 2D x T.
std::vector<Eigen::MatrixXd> joint_sequences(const DemoSet& demos);

HmmModel fit_model(const DemoSet& demos, const HmmConfig& config, const sdk::Host& host);

}  // namespace mimic::hmm
