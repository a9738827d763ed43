#include "lwr_config.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::lwr {

const ParamTable<LwrConfig>& table() {
  static const ParamTable<LwrConfig> t = [] {
    ParamTable<LwrConfig> t;
    t.number("bandwidth", &LwrConfig::bandwidth, 0.3)
        .above(0)
        .keyword("fit")
        .default_keyword("fit")
        .learning_only()
        .doc(
            "Width of the Gaussian kernel in each position dimension, as a fraction of that "
            "dimension's standard deviation over the demonstrations (a diagonal metric), or "
            "\"fit\": fitted per dimension with Ceres by minimising the held-out error of the "
            "desired velocity (see cross_validation), from bandwidth_init");
    t.number("bandwidth_init", &LwrConfig::bandwidth_init, 0.3)
        .above(0)
        .learning_only()
        .doc("Starting point of the bandwidth fit (same units as bandwidth)");
    t.choice("cross_validation", &LwrConfig::cross_validation, "leave_one_demo_out",
             {{"leave_one_demo_out", CrossValidation::leave_one_demo_out},
              {"leave_one_out", CrossValidation::leave_one_out}})
        .learning_only()
        .doc(
            "Held-out error the bandwidth fit minimises: each sample predicted without its own "
            "demonstration (with one demonstration: without itself), or without itself only. "
            "Neighbouring samples of a trajectory are nearly equal, so leave-one-out favours "
            "widths too narrow to generalise across demonstrations");
    t.number("cv_points", &LwrConfig::cv_points, 200)
        .min(1)
        .max(1000000)
        .learning_only()
        .doc(
            "How many samples (evenly strided) the held-out error is evaluated on during the "
            "fit; every sample still serves as a neighbour");
    t.number("ridge", &LwrConfig::ridge, 1e-6)
        .min(0)
        .learning_and_reproduction()
        .doc(
            "Ridge on the local regression's slopes, relative to the total kernel weight at the "
            "query");
    t.include(&LwrConfig::box, sdk::workspace_params());
    return t;
  }();
  return t;
}

LwrConfig parse_config(const sdk::Config& c) { return c.read(table()); }

}  // namespace mimic::lwr
