#include "core/sdk/encoder.hpp"

#include <string>

namespace mimic::sdk {

DemoSet to_demo_set(const mimic_demo_set& view) {
  if (view.dim <= 0) throw Error("demonstration set has dimension " + std::to_string(view.dim));
  if (view.count < 0 || (view.count > 0 && !view.demos))
    throw Error("demonstration set has no demonstrations array");
  DemoSet set;
  set.source = "host";
  const int D = view.dim;
  for (int64_t m = 0; m < view.count; ++m) {
    const mimic_demo& d = view.demos[m];
    if (d.length < 0 || (d.length > 0 && (!d.t || !d.position || !d.velocity)))
      throw Error("demonstration " + std::to_string(m + 1) + " has null arrays");
    Demonstration demo;
    demo.t = Eigen::Map<const Eigen::VectorXd>(d.t, d.length);
    demo.position = Eigen::Map<const Eigen::MatrixXd>(d.position, D, d.length);
    demo.velocity = Eigen::Map<const Eigen::MatrixXd>(d.velocity, D, d.length);
    demo.label = "demonstration " + std::to_string(m + 1);
    set.demos.push_back(std::move(demo));
  }
  return set;
}

}  // namespace mimic::sdk
