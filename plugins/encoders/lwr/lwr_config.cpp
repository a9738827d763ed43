#include "lwr_config.hpp"

#include <string>

#include "core/common/error.hpp"

namespace mimic::lwr {

const char* params() {
  static const std::string text = R"toml(
[bandwidth]
type = "float|string"
default = "fit"
min = 0.0
choices = ["fit"]
doc = "Width of the Gaussian kernel in each position dimension, as a fraction of that dimension's standard deviation over the demonstrations (a diagonal metric), or \"fit\": fitted per dimension with Ceres by minimising the held-out error of the desired velocity (see cross_validation), from bandwidth_init"

[bandwidth_init]
type = "float"
default = 0.3
min = 0.0
doc = "Starting point of the bandwidth fit (same units as bandwidth)"

[cross_validation]
type = "string"
default = "leave_one_demo_out"
choices = ["leave_one_demo_out", "leave_one_out"]
doc = "Held-out error the bandwidth fit minimises: each sample predicted without its own demonstration (with one demonstration: without itself), or without itself only. Neighbouring samples of a trajectory are nearly equal, so leave-one-out favours widths too narrow to generalise across demonstrations"

[cv_points]
type = "integer"
default = 200
min = 1
doc = "How many samples (evenly strided) the held-out error is evaluated on during the fit; every sample still serves as a neighbour"

[ridge]
type = "float"
default = 1e-6
min = 0.0
doc = "Ridge on the local regression's slopes, relative to the total kernel weight at the query"
)toml" + sdk::workspace_params();
  return text.c_str();
}

LwrConfig parse_config(const sdk::Config& c) {
  LwrConfig l;
  if (c.is_string("bandwidth")) {
    if (c.get_string("bandwidth") != "fit")
      throw Error(c.qualified("bandwidth") + ": expected a number > 0 or \"fit\"");
    l.fit_bandwidth = true;
    l.bandwidth = c.get_double("bandwidth_init");
  } else {
    l.fit_bandwidth = false;
    l.bandwidth = c.get_double("bandwidth");
  }
  if (!(l.bandwidth > 0))
    throw Error(c.qualified(l.fit_bandwidth ? "bandwidth_init" : "bandwidth") +
                ": expected a width > 0 (a fraction of each dimension's standard deviation), got " +
                std::to_string(l.bandwidth));
  l.cross_validation = c.get_choice<CrossValidation>(
      "cross_validation", {{"leave_one_demo_out", CrossValidation::leave_one_demo_out},
                           {"leave_one_out", CrossValidation::leave_one_out}});
  const int64_t points = c.get_int("cv_points");
  if (points < 1 || points > 1000000)
    throw Error(c.qualified("cv_points") + ": expected 1..1000000");
  l.cv_points = static_cast<int>(points);
  l.ridge = c.get_double("ridge");
  if (l.ridge < 0) throw Error(c.qualified("ridge") + ": expected >= 0");
  l.box = sdk::read_workspace_params(c);
  return l;
}

}  // namespace mimic::lwr
