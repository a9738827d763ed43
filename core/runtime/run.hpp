// `mimic run`: a resolved pipeline from demonstrations to a run folder.
#pragma once

#include <filesystem>
#include <string>

#include "core/runtime/pipeline.hpp"
#include "core/runtime/reproduction.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

struct RunResult {
  std::filesystem::path dir;
  DemoSet demos;
  std::vector<Attempt> attempts;
  double learning_seconds = 0.0;  ///< M4 (0 when the model was loaded)
  std::string metrics_json;
};

/// The reproduction settings of a pipeline, given its demonstrations.
ReproductionOptions reproduction_options(const Pipeline& pipeline, const DemoSet& demos);

/// Runs the pipeline and writes the run folder `out_dir`:
///   pipeline.toml, demos.csv, reproductions.csv, metrics.json, model.json, plots/.
/// Every file is written to a temporary name and renamed.
RunResult run_pipeline(const Pipeline& pipeline, const std::filesystem::path& out_dir);

}  // namespace mimic
