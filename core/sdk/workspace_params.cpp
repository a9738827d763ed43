#include "core/sdk/workspace_params.hpp"

#include "core/common/error.hpp"

namespace mimic::sdk {

std::string workspace_params() {
  return R"toml(
[workspace_margin]
type = "float"
default = 0.25
min = 0.0
doc = "Workspace W of Eq. (4) when workspace_lower/upper are empty: the demos' bounding box widened by this fraction of its extent on each side"

[workspace_lower]
type = "array"
default = []
doc = "Lower corner of W (D values); empty = from the demonstrations"

[workspace_upper]
type = "array"
default = []
doc = "Upper corner of W (D values); empty = from the demonstrations"
)toml";
}

WorkspaceParams read_workspace_params(const Config& c) {
  WorkspaceParams w;
  w.margin = c.get_double("workspace_margin");
  if (w.margin < 0) throw Error(c.qualified("workspace_margin") + ": expected >= 0");
  w.lower = c.get_doubles("workspace_lower");
  w.upper = c.get_doubles("workspace_upper");
  if (w.lower.size() != w.upper.size())
    throw Error(c.qualified("workspace_lower") + " and workspace_upper must have the same length");
  for (std::size_t d = 0; d < w.lower.size(); ++d)
    if (!(w.lower[d] < w.upper[d]))
      throw Error(c.qualified("workspace_lower") + "[" + std::to_string(d) +
                  "] must be below workspace_upper[" + std::to_string(d) + "]");
  return w;
}

math::Box workspace_box(const WorkspaceParams& w, const DemoSet& demos) {
  const int D = demos.dim();
  if (!w.lower.empty()) {
    if (static_cast<int>(w.lower.size()) != D)
      throw Error("encoder.workspace_lower has " + std::to_string(w.lower.size()) +
                  " values but the data has D = " + std::to_string(D));
    return {Eigen::Map<const Eigen::VectorXd>(w.lower.data(), D),
            Eigen::Map<const Eigen::VectorXd>(w.upper.data(), D)};
  }
  return math::bounding_box(demos.all_positions(), w.margin);
}

}  // namespace mimic::sdk
