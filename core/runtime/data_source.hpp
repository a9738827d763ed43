// The [data] section of a pipeline turned into demonstrations: CSV, the LASA
// and pbdlib letters MAT files, or the paper's VITE generator (Sec. III-A).
#pragma once

#include <string>
#include <vector>

#include "core/runtime/pipeline.hpp"
#include "core/signal/demonstration.hpp"

namespace mimic {

/// The demonstrations to learn from and the held-out ones ([data] test), the same source.
struct DemoSplit {
  DemoSet train, test;
  /// Their 1-based numbers in the source (the file's, or the generator's order).
  std::vector<int> train_numbers, test_numbers;
};

/// Loads (or generates) and validates the pipeline's demonstrations, split into the training
/// and the held-out ones; the columns as load_demonstrations.
DemoSplit load_demonstration_split(const Pipeline& pipeline,
                                   std::vector<std::string>* columns = nullptr);

/// The training demonstrations of load_demonstration_split. Loads (or generates) and validates
/// the pipeline's demonstrations. A CSV file with
/// [data] space = "joint" or "task" has named columns: their names go into `columns` (when
/// given), in the file's order; otherwise `columns` is left empty.
DemoSet load_demonstrations(const Pipeline& pipeline, std::vector<std::string>* columns = nullptr);

/// The median sample interval over all demonstrations (s).
double median_sample_interval(const DemoSet& demos);

}  // namespace mimic
