// Demonstrations as CSV: the simplest way to bring your own data, and the format in which
// run folders store trajectories.
//
// Format (one header line, then one row per sample, comma-separated):
//   demo,t,x1,...,xD            positions only: velocities by central_differences
//   demo,t,x1,...,xD,v1,...,vD  positions and velocities, taken as given
// `demo` is an integer id; the rows of one demo are contiguous and demos come in the order
// of their first appearance (ids need not be 1..N). Blank lines are skipped; a trailing
// '\r' (Windows line ends) and spaces around fields are ignored. Every value must be a finite
// number; t must increase strictly within a demo; each demo needs >= 3 samples.
// Errors name file:line and the column, e.g.
//   "demos.csv:7: column 3 ('x1'): 'abc' is not a number".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/signal/demonstration.hpp"

namespace mimic {

/// Reads a CSV file of demonstrations; labels are "<file name> demo <id>", source the path.
/// Throws mimic::Error (io if the file cannot be read, argument for bad content).
DemoSet load_csv(const std::filesystem::path& path);

/// A set read from named columns, with those names.
struct NamedDemoSet {
  DemoSet set;
  std::vector<std::string> columns;  ///< the position columns' names, in the file's order
};

/// Reads demonstrations whose position columns carry names, 'demo,t,<name>,...' (a robot's
/// joints, a frame's x,y,z,qw,qx,qy,qz: data in robot terms), positions only, velocities by
/// central differences; the names must be distinct and not empty. Otherwise as load_csv.
NamedDemoSet load_named_csv(const std::filesystem::path& path);

/// Writes `set` (validated first) in the format above, with velocities and demo ids 1..N,
/// every number in the shortest form that reads back bit-exactly. Atomic: written to
/// "<name>.tmp.XXXXXX" then renamed (core/common/atomic_file.hpp).
void write_csv(const std::filesystem::path& path, const DemoSet& set);

}  // namespace mimic
