// The [data] section of a pipeline turned into demonstrations: CSV, the LASA
// and pbdlib letters MAT files, or the paper's VITE generator (Sec. III-A).
#pragma once

#include <string>
#include <vector>

#include "core/runtime/pipeline.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// Loads (or generates) and validates the pipeline's demonstrations. A CSV file with
/// [data] space = "joint" or "task" has named columns: their names go into `columns` (when
/// given), in the file's order; otherwise `columns` is left empty.
DemoSet load_demonstrations(const Pipeline& pipeline, std::vector<std::string>* columns = nullptr);

/// The median sample interval over all demonstrations (s).
double median_sample_interval(const DemoSet& demos);

}  // namespace mimic
