// The workspace W of Eq. (4), shared by the encoders that give an adaptive stiffness
// (`hmm`, `tgmr`, `lwr`, `lwpr`): "the robot's workspace or a predetermined range of
// situations fixed a priori for the reproduction attempts", as an axis-aligned box, either
// given or the demonstrations' bounding box widened by a margin.
#pragma once

#include <string>
#include <vector>

#include "core/math/likelihood_bounds.hpp"
#include "core/params/param_table.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic::sdk {

struct WorkspaceParams {
  double margin{};                   ///< workspace_margin
  std::vector<double> lower, upper;  ///< empty = from the demonstrations
};

/// workspace_margin, workspace_lower, workspace_upper, and the check that lower is below upper
/// with the same length (the data's dimension is checked by workspace_box).
ParamTable<WorkspaceParams> workspace_params();

/// W for these demonstrations: the given box (its size must be D), or their bounding box
/// widened by the margin.
math::Box workspace_box(const WorkspaceParams& w, const DemoSet& demos);

}  // namespace mimic::sdk
