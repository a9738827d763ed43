#include "core/sdk/workspace_params.hpp"

#include "core/common/error.hpp"

namespace mimic::sdk {

ParamTable<WorkspaceParams> workspace_params() {
  ParamTable<WorkspaceParams> t;
  t.number("workspace_margin", &WorkspaceParams::margin, 0.25)
      .min(0)
      .doc(
          "Workspace W of Eq. (4) when workspace_lower/upper are empty: the demos' bounding box "
          "widened by this fraction of its extent on each side");
  t.numbers("workspace_lower", &WorkspaceParams::lower)
      .per_dimension()
      .doc("Lower corner of W (D values); empty = from the demonstrations");
  t.numbers("workspace_upper", &WorkspaceParams::upper)
      .per_dimension()
      .doc("Upper corner of W (D values); empty = from the demonstrations");
  t.check([](const WorkspaceParams& w, const std::string& section) {
    if (w.lower.size() != w.upper.size())
      throw Error(section + ".workspace_lower and workspace_upper must have the same length");
    for (std::size_t d = 0; d < w.lower.size(); ++d)
      if (!(w.lower[d] < w.upper[d]))
        throw Error(section + ".workspace_lower[" + std::to_string(d) +
                    "] must be below workspace_upper[" + std::to_string(d) + "]");
  });
  t.all_learning_only();  // the box is stored in the model
  return t;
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
