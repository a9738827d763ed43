// `mimic analyze RUN_DIR`: stability analysis of a run's model (stability.json) and its pole
// plot, from the run folder's state_space.json (written by `mimic run` from the encoder's and
// the controller's extensions) and pipeline.toml.
#pragma once

#include <filesystem>
#include <string>

#include "core/runtime/stability.hpp"

namespace mimic {

/// Writes RUN_DIR/stability.json and RUN_DIR/plots/poles.{dat,gp,png,svg}. Returns the report.
nlohmann::json analyze_run(const std::filesystem::path& run_dir);

/// Writes stability.json and the pole plot for a report, `title` heading the plot (the pipeline
/// and its plugins).
void write_stability(const std::filesystem::path& run_dir, const nlohmann::json& report, bool plots,
                     const std::string& title = "");

}  // namespace mimic
