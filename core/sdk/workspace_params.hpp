// The workspace W of Eq. (4), shared by the encoders that give an adaptive stiffness
// (`hmm`, `tgmr`, `lwr`, `lwpr`): "the robot's workspace or a predetermined range of
// situations fixed a priori for the reproduction attempts", as an axis-aligned box, either
// given or the demonstrations' bounding box widened by a margin.
#pragma once

#include <string>
#include <vector>

#include "core/math/likelihood_bounds.hpp"
#include "core/sdk/config.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic::sdk {

struct WorkspaceParams {
  double margin{};                   ///< workspace_margin (its default is in workspace_params())
  std::vector<double> lower, upper;  ///< empty = from the demonstrations
};

/// The schema entries (TOML) of workspace_margin, workspace_lower, workspace_upper.
std::string workspace_params();

/// Reads and checks them (lower below upper, same lengths); errors name the key.
WorkspaceParams read_workspace_params(const Config& c);

/// W for these demonstrations: the given box (its size must be D), or their bounding box
/// widened by the margin.
math::Box workspace_box(const WorkspaceParams& w, const DemoSet& demos);

}  // namespace mimic::sdk
