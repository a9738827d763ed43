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
  DemoSet demos;     ///< the training demonstrations
  DemoSet held_out;  ///< [data] test (empty: none)
  std::vector<Attempt> attempts;
  double learning_seconds = 0.0;  ///< M4 (0 when the model was loaded)
  std::string metrics_json;
  int stopped_attempts = 0;  ///< attempts stopped early (Attempt::failure)
};

/// The reproduction settings of a pipeline, given its demonstrations and the held-out ones
/// (whose starts follow the training ones' and come before the explicit starts).
ReproductionOptions reproduction_options(const Pipeline& pipeline, const DemoSet& demos,
                                         const DemoSet& held_out = {});

/// Runs the pipeline and writes the run folder `target`:
///   pipeline.toml, demos.csv (held_out.csv), reproductions.csv, metrics.json, model.json,
///   plots/.
/// The folder is written whole into a private folder beside it and put in place at the end
/// (run_folder.hpp); a run that fails leaves that folder, named as incomplete, and says where.
RunResult run_pipeline(const Pipeline& pipeline, const std::filesystem::path& target);

}  // namespace mimic
