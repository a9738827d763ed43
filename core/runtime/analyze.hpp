// `mimic analyze RUN_DIR`: stability analysis of a run's model (stability.json)
// and its pole plot, from the run folder's pipeline.toml, metrics.json and inspect.json.
#pragma once

#include <filesystem>

#include "core/runtime/stability.hpp"

namespace mimic {

/// The analysis settings of a resolved pipeline document (dt of the run, the
/// controller's κV and κP_max, the encoder's target_position). controller_id is the
/// controller plugin's own id (the pipeline may name it by a .so path).
StabilitySettings stability_settings(const toml::table& resolved_pipeline, double dt,
                                     const std::string& controller_id);

/// Writes RUN_DIR/stability.json and RUN_DIR/plots/poles.{dat,gp,png}. Returns the report.
nlohmann::json analyze_run(const std::filesystem::path& run_dir);

/// Writes stability.json and the pole plot for a report.
void write_stability(const std::filesystem::path& run_dir, const nlohmann::json& report,
                     bool plots);

}  // namespace mimic
