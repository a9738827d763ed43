#include "lwpr_config.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::lwpr {

const char* params() {
  static const std::string text = R"toml(
[passes]
type = "integer"
default = 10
min = 1
doc = "Passes over the demonstrations, each in a fresh shuffled order (the paper: 10; one pass is about ten times faster)"

[num_receptive_fields]
type = "integer"
default = 0
min = 0
doc = "Target number of receptive fields (per velocity dimension, the largest count over them): w_gen is moved by bisection until the count matches, as the paper matched K. 0: use w_gen as given"

[w_gen]
type = "float"
default = 0.1
min = 0.0
max = 1.0
doc = "A receptive field is created where no field is activated above w_gen"

[w_prune]
type = "float"
default = 1.0
min = 0.0
max = 1.0
doc = "Of two fields both activated above w_prune, the narrower one is pruned (1: never)"

[init_D]
type = "float"
default = 25.0
min = 0.0
doc = "Initial distance metric of a new field, init_D times the identity, on inputs normalised by their range"

[init_alpha]
type = "float"
default = 50.0
min = 0.0
doc = "Initial learning rate of the distance metric's gradient descent"

[penalty]
type = "float"
default = 1e-6
min = 0.0
doc = "γ of the smoothness penalty (γ/n) Σ D_ij² of the leave-one-out cost"

[diag_only]
type = "boolean"
default = false
doc = "Diagonal distance metrics; false: full metrics, as the paper uses"

[meta]
type = "boolean"
default = false
doc = "Meta learning of the metric's learning rates (incremental delta-bar-delta)"

[init_lambda]
type = "float"
default = 0.999
min = 0.0
max = 1.0
doc = "Initial forgetting factor λ"

[final_lambda]
type = "float"
default = 0.99999
min = 0.0
max = 1.0
doc = "Forgetting factor λ is annealed towards this"

[tau_lambda]
type = "float"
default = 0.9999
min = 0.0
max = 1.0
doc = "Annealing rate of λ: λ ← τ λ + (1 - τ) final_lambda"

[add_threshold]
type = "float"
default = 0.5
min = 0.0
max = 1.0
doc = "A PLS projection is added when mse(R) / mse(R - 1) falls below this"

[seed]
type = "integer"
default = 1
min = 0
doc = "Seed of the shuffled order of the passes"
)toml" + sdk::workspace_params();
  return text.c_str();
}

LwprConfig parse_config(const sdk::Config& c) {
  LwprConfig l;
  const int64_t passes = c.get_int("passes");
  if (passes < 1 || passes > 100000) throw Error(c.qualified("passes") + ": expected 1..100000");
  l.passes = static_cast<int>(passes);
  const int64_t fields = c.get_int("num_receptive_fields");
  if (fields < 0 || fields > 100000)
    throw Error(c.qualified("num_receptive_fields") + ": expected 0..100000");
  l.num_receptive_fields = static_cast<int>(fields);
  math::LwprOptions& o = l.options;
  o.w_gen = c.get_double("w_gen");
  o.w_prune = c.get_double("w_prune");
  o.init_D = c.get_double("init_D");
  o.init_alpha = c.get_double("init_alpha");
  o.penalty = c.get_double("penalty");
  o.diag_only = c.get_bool("diag_only");
  o.meta = c.get_bool("meta");
  o.init_lambda = c.get_double("init_lambda");
  o.final_lambda = c.get_double("final_lambda");
  o.tau_lambda = c.get_double("tau_lambda");
  o.add_threshold = c.get_double("add_threshold");
  const int64_t seed = c.get_int("seed");
  if (seed < 0) throw Error(c.qualified("seed") + ": expected >= 0");
  o.seed = static_cast<uint64_t>(seed);
  try {
    math::validate(o, 1, 1);  // the options' own ranges (w_gen in (0, 1), below w_prune, ...)
  } catch (const Error& e) {
    throw Error("encoder (lwpr): " + std::string(e.what()));
  }
  l.box = sdk::read_workspace_params(c);
  return l;
}

}  // namespace mimic::lwpr
