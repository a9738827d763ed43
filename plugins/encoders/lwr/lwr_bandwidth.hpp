// The kernel widths of `lwr`, fitted with Ceres (bandwidth = "fit"): h_d = b_d σ_d, with σ_d
// each position dimension's standard deviation over the demonstrations, and log b (D values,
// bounded to b in [0.01, 10]) minimising the held-out error of the desired velocity,
//   Σ_{e ∈ E} || (ẋ̂_{-e}(x_e) - ẋ_e) ./ σ^ẋ ||²,
// where ẋ̂_{-e} is the local regression without sample e's own demonstration
// (leave_one_demo_out; leave_one_out drops only e) and E is `cv_points` evenly strided samples.
// Levenberg-Marquardt with the analytic Jacobian of the held-out residuals
// (LocalRegression::velocity_width_gradient): one more pass over the neighbours per point, where
// forward differences cost D more predictions.
#pragma once

#include <functional>

#include "lwr_config.hpp"
#include "lwr_model.hpp"

namespace mimic::lwr {

/// Per-dimension standard deviations of the demonstrated positions (floored away from 0).
Eigen::VectorXd position_scale(const LwrModel& m);

/// Fits m.bandwidth from c.bandwidth (the start) and records the fit in m.fit.
/// progress(iteration, max_iterations, held-out cost) after every solver iteration (may be empty).
void fit_bandwidth(LwrModel& m, const LwrConfig& c,
                   const std::function<void(int, int, double)>& progress = {});

}  // namespace mimic::lwr
