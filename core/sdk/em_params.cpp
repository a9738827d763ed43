#include "core/sdk/em_params.hpp"

namespace mimic::sdk {

ParamTable<math::EmOptions> em_params(const EmDefaults& d) {
  using math::EmOptions;
  ParamTable<EmOptions> t;
  t.number("max_iterations", &EmOptions::max_iterations, 200)
      .min(1)
      .max(1000000)
      .doc("Maximum EM iterations");
  t.number("tolerance", &EmOptions::tolerance, 1e-4)
      .min(0)
      .doc("Stop when the relative log-likelihood gain falls below this (after 5 iterations)");
  t.number("seed", &EmOptions::seed, 1).min(0).doc("Seed of the k-means++ initialisation");
  t.number("regularization", &EmOptions::regularization, d.regularization)
      .min(0)
      .doc(
          "Ridge added to the diagonal of every covariance at every M-step, relative to the "
          "data's variance (see ridge_scale; plus an absolute 1e-9)");
  t.choice("ridge_scale", &EmOptions::ridge_scale, d.ridge_scale,
           {{"mean_variance", math::RidgeScale::mean_variance},
            {"per_dimension", math::RidgeScale::per_dimension}})
      .doc(
          "What the regularization is relative to: the mean variance over all dimensions of the "
          "data (one ridge for all; on [x, ẋ] it is mostly the velocities' scale, so on the "
          "position block it is a strong shrinkage of A_i = Σ^ẋx (Σ^x)⁻¹, which keeps "
          "the states' linear systems stable in high D), or each dimension's own variance "
          "(invariant to units)");
  t.number("state_regularization", &EmOptions::state_regularization, d.state_regularization)
      .min(0)
      .doc(
          "Ridge scaled to each state's own variances, added at every M-step: Σ_i += "
          "state_regularization · diag(Σ_i), which shrinks the state's correlations by 1 / (1 + "
          "state_regularization). It damps A_i = Σ^ẋx (Σ^x)⁻¹ across the state's stretch of "
          "path, where the data hardly spread, and keeps it along the path; unlike "
          "regularization it does not depend on how large the state is against all the data");
  t.all_learning_only();
  return t;
}

}  // namespace mimic::sdk
