// The [data] section of a pipeline turned into demonstrations: CSV, the LASA
// and pbdlib letters MAT files, or the paper's VITE generator (Sec. III-A).
#pragma once

#include "core/runtime/pipeline.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// Loads (or generates) and validates the pipeline's demonstrations.
DemoSet load_demonstrations(const Pipeline& pipeline);

/// The median sample interval over all demonstrations (s).
double median_sample_interval(const DemoSet& demos);

}  // namespace mimic
