// Input files bounded before they are read (issue 14): each must be a regular file (not a
// device, a FIFO or a directory: /dev/zero given as a pipeline, model or data file was read
// until memory ran out) no larger than a stated limit for its kind. $MIMIC_MAX_INPUT_BYTES (a
// number of bytes) replaces every limit, for a user with larger files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace mimic {

inline constexpr std::uintmax_t kMiB = std::uintmax_t{1} << 20;
inline constexpr std::uintmax_t kMaxPipelineBytes = 16 * kMiB;          ///< TOML pipelines
inline constexpr std::uintmax_t kMaxRobotDescriptionBytes = 64 * kMiB;  ///< URDF files
inline constexpr std::uintmax_t kMaxModelBytes = 2048 * kMiB;           ///< model and result files
inline constexpr std::uintmax_t kMaxDataBytes = 4096 * kMiB;            ///< CSV and MAT data

/// The limit in force: $MIMIC_MAX_INPUT_BYTES if set to a positive integer, else `bytes`.
std::uintmax_t input_limit(std::uintmax_t bytes);

/// Throws Error (io) naming the path and the kind of file (`what`, e.g. "pipeline file") unless
/// it is a regular file of at most input_limit(limit) bytes.
void check_input_file(const std::filesystem::path& path, std::uintmax_t limit,
                      const std::string& what);

/// check_input_file, then the whole file as bytes.
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t limit,
                            const std::string& what);

}  // namespace mimic
