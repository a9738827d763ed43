// `mimic evaluate --slurm` (issue 11): an experiment's cells as a Slurm job array, each array
// task one cell (`mimic evaluate FILE --out DIR --cell N`, which writes its rows atomically), and
// a merge job that runs once they have all ended (`--dependency=afterany`), so a sweep runs
// unchanged on a cluster. The scripts go into <out>/slurm/: cells.sbatch, merge.sbatch and the
// tasks' logs (logs/%A_%a.out).
//
// Choices:
// - Only the cells that are not done are in the array (a resubmitted sweep resumes), as ranges
//   of their indices ("0-3,7,9-12").
// - Slurm refuses array indices at or above its MaxArraySize (1001 by default): the cells are
//   submitted in arrays of at most kSlurmArrayChunk indices each, task i of a chunk running cell
//   offset + i (MIMIC_CELL_OFFSET, exported to the chunk); cells.sbatch's own #SBATCH --array is
//   the first chunk's, so `sbatch cells.sbatch` by hand runs it.
// - Paths in the scripts are absolute: the experiment, the output folder and this mimic must be
//   where the compute nodes see them (a shared file system).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/runtime/experiment.hpp"

namespace mimic {

inline constexpr int kSlurmArrayChunk = 1000;

/// Sorted, distinct indices as a Slurm --array list: "0-3,7,9-12".
std::string array_ranges(const std::vector<int>& indices);

struct SlurmArray {
  int offset = 0;     ///< task i runs cell offset + i
  std::string array;  ///< the --array list (indices minus offset)
};

struct SlurmJob {
  std::filesystem::path cells_script, merge_script, logs;
  std::vector<SlurmArray> arrays;  ///< one per chunk
};

struct SlurmSettings {
  std::filesystem::path mimic;              ///< this executable
  std::filesystem::path experiment;         ///< the experiment file
  std::filesystem::path out;                ///< the output folder
  std::vector<std::string> host_arguments;  ///< passed to every cell (--plugin-dir ...)
  std::vector<std::string> sbatch_options;  ///< more #SBATCH lines ("--partition=short")
};

/// Writes cells.sbatch and merge.sbatch (atomically) for the cells `todo` (their indices, not
/// empty). Throws mimic::Error (argument) for an #SBATCH option with a newline, (io) when the
/// files cannot be written.
SlurmJob write_slurm_job(const Experiment& e, const SlurmSettings& settings, std::vector<int> todo);

struct SlurmSubmission {
  std::vector<std::string> array_jobs;  ///< the job id of each chunk's array
  std::string merge_job;
};

/// Submits the job with `sbatch` (found on PATH; SLURM_CONF and the rest of the environment are
/// passed on): each chunk's array, then the merge job after all of them. Throws mimic::Error
/// naming sbatch and what it printed when it fails or is not there.
SlurmSubmission submit_slurm_job(const SlurmJob& job);

}  // namespace mimic
