#include "core/sdk/em_params.hpp"

#include "core/common/error.hpp"

namespace mimic::sdk {

std::string em_params(const EmDefaults& d) {
  return R"toml(
[max_iterations]
type = "integer"
default = 200
min = 1
doc = "Maximum EM iterations"

[tolerance]
type = "float"
default = 1e-4
min = 0.0
doc = "Stop when the relative log-likelihood gain falls below this (after 5 iterations)"

[seed]
type = "integer"
default = 1
min = 0
doc = "Seed of the k-means++ initialisation"

[regularization]
type = "float"
default = )toml" +
         std::to_string(d.regularization) + R"toml(
min = 0.0
doc = "Ridge added to the diagonal of every covariance at every M-step, relative to the data's variance (see ridge_scale; plus an absolute 1e-9)"

[ridge_scale]
type = "string"
default = ")toml" +
         d.ridge_scale + R"toml("
choices = ["mean_variance", "per_dimension"]
doc = "What the regularization is relative to: the mean variance over all dimensions of the data (one ridge for all; on [x, ẋ] it is mostly the velocities' scale, so on the position block it is a strong shrinkage of A_i = Σ^ẋx (Σ^x)⁻¹, which keeps the states' linear systems stable in high D), or each dimension's own variance (invariant to units)"
)toml";
}

void read_em_options(const Config& c, math::EmOptions& em) {
  const int64_t iterations = c.get_int("max_iterations");
  if (iterations < 1 || iterations > 1000000)
    throw Error(c.qualified("max_iterations") + ": expected 1..1000000");
  em.max_iterations = static_cast<int>(iterations);
  em.tolerance = c.get_double("tolerance");
  if (em.tolerance < 0) throw Error(c.qualified("tolerance") + ": expected >= 0");
  const int64_t seed = c.get_int("seed");
  if (seed < 0) throw Error(c.qualified("seed") + ": expected >= 0");
  em.seed = static_cast<uint64_t>(seed);
  em.regularization = c.get_double("regularization");
  if (em.regularization < 0) throw Error(c.qualified("regularization") + ": expected >= 0");
  em.ridge_scale = c.get_choice<math::RidgeScale>(
      "ridge_scale", {{"mean_variance", math::RidgeScale::mean_variance},
                      {"per_dimension", math::RidgeScale::per_dimension}});
}

}  // namespace mimic::sdk
