#include "lwpr_config.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::lwpr {

const ParamTable<LwprConfig>& table() {
  static const ParamTable<LwprConfig> t = [] {
    using O = math::LwprOptions;
    ParamTable<O> o;
    o.number("w_gen", &O::w_gen, 0.1)
        .above(0)
        .max(1)
        .doc("A receptive field is created where no field is activated above w_gen");
    o.number("w_prune", &O::w_prune, 1.0)
        .above(0)
        .max(1)
        .doc("Of two fields both activated above w_prune, the narrower one is pruned (1: never)");
    o.number("init_D", &O::init_D, 25.0)
        .above(0)
        .doc(
            "Initial distance metric of a new field, init_D times the identity, on inputs "
            "normalised by their range");
    o.number("init_alpha", &O::init_alpha, 50.0)
        .above(0)
        .doc("Initial learning rate of the distance metric's gradient descent");
    o.number("penalty", &O::penalty, 1e-6)
        .min(0)
        .doc("γ of the smoothness penalty (γ/n) Σ D_ij² of the leave-one-out cost");
    o.flag("diag_only", &O::diag_only, false)
        .doc("Diagonal distance metrics; false: full metrics, as the paper uses");
    o.flag("meta", &O::meta, false)
        .doc("Meta learning of the metric's learning rates (incremental delta-bar-delta)");
    o.number("init_lambda", &O::init_lambda, 0.999)
        .above(0)
        .max(1)
        .doc("Initial forgetting factor λ");
    o.number("final_lambda", &O::final_lambda, 0.99999)
        .above(0)
        .max(1)
        .doc("Forgetting factor λ is annealed towards this");
    o.number("tau_lambda", &O::tau_lambda, 0.9999)
        .min(0)
        .max(1)
        .doc("Annealing rate of λ: λ ← τ λ + (1 - τ) final_lambda");
    o.number("add_threshold", &O::add_threshold, 0.5)
        .above(0)
        .max(1)
        .doc("A PLS projection is added when mse(R) / mse(R - 1) falls below this");
    o.number("seed", &O::seed, 1).min(0).doc("Seed of the shuffled order of the passes");
    o.check([](const O& options, const std::string& section) {
      try {
        math::validate(options, 1, 1);  // the options' own ranges (w_gen below w_prune, ...)
      } catch (const Error& e) {
        throw Error(section + " (lwpr): " + std::string(e.what()));
      }
    });

    ParamTable<LwprConfig> t;
    t.number("passes", &LwprConfig::passes, 10)
        .min(1)
        .max(100000)
        .doc(
            "Passes over the demonstrations, each in a fresh shuffled order (the paper: 10; one "
            "pass is about ten times faster)");
    t.number("num_receptive_fields", &LwprConfig::num_receptive_fields, 0)
        .min(0)
        .max(100000)
        .doc(
            "Target number of receptive fields (per velocity dimension, the largest count over "
            "them): w_gen is moved by bisection until the count matches, as the paper matched "
            "K. 0: use w_gen as given");
    t.include(&LwprConfig::options, o);
    t.include(&LwprConfig::box, sdk::workspace_params());
    t.all_learning_only();  // the model holds the receptive fields and their options
    return t;
  }();
  return t;
}

LwprConfig parse_config(const sdk::Config& c) { return c.read(table()); }

}  // namespace mimic::lwpr
