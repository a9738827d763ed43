#include "core/runtime/pipeline_schema.hpp"

namespace mimic {

namespace {

constexpr char kTopLevel[] = R"toml(
[name]
type = "string"
default = ""
doc = "Name of the pipeline (default: the file's stem); names the run folder runs/<name>"

[description]
type = "string"
default = ""
doc = "Free text"
)toml";

constexpr char kData[] = R"toml(
[source]
type = "string"
default = "vite"
choices = ["vite", "csv", "lasa", "letters"]
doc = "vite: the paper's synthetic generator (Sec. III-A); csv: one CSV file; lasa, letters: the MATLAB files of ../shared/data"

[path]
type = "string"
default = ""
doc = "File to read (csv, lasa, letters). Relative paths are tried against the pipeline file's folder, then the working directory"

[demos]
type = "integer|array|string"
default = "all"
choices = ["all"]
min = 1
doc = "vite: number of demonstrations (\"all\" = the paper's 3); files: a 1-based selection [1,2,3,4], or N for the first N, or \"all\""

[subsample]
type = "integer"
default = 1
min = 1
max = 1000000
doc = "Keep every n-th sample of each demonstration (csv, lasa, letters)"

[velocity]
type = "string"
default = "auto"
choices = ["auto", "central_differences"]
doc = "auto: the file's velocities where it has them, central differences otherwise; central_differences: always recompute"

[dims]
type = "integer"
default = 2
min = 1
max = 10000
doc = "vite: dimension D of the generated data"

[keypoints]
type = "integer"
default = 4
min = 2
max = 10000
doc = "vite: number of keypoints X drawn from U(0,1)^D"

[noise]
type = "float"
default = 0.1
min = 0.0
doc = "vite: standard deviation of the Gaussian noise on the keypoints, per demonstration"

[seed]
type = "integer"
default = 1
min = 0
doc = "vite: random seed"

[dt]
type = "float"
default = 0.003
min = 1e-9
doc = "vite: integration step (s)"
)toml";

constexpr char kReproduction[] = R"toml(
[dt]
type = "float|string"
default = "data"
choices = ["data"]
min = 1e-9
doc = "Control period Δt (s); \"data\" = the demonstrations' median sample interval"

[steps]
type = "integer|string"
default = "demos"
choices = ["demos"]
min = 1
doc = "Steps per reproduction; \"demos\" = as long as the longest demonstration"

[starts]
type = "array|string"
default = "demos"
choices = ["demos"]
doc = "Start positions: \"demos\" = each demonstration's first sample, or a list of points [[x1, x2], ...]"

[extra_starts]
type = "array"
default = []
doc = "More start positions [[x1, x2], ...] (at rest) after those of starts, e.g. a start the demonstrations did not cover"

[start_velocity]
type = "string"
default = "demos"
choices = ["demos", "zero"]
doc = "Start velocity for demonstration starts: the demonstration's own, or zero (explicit starts are at rest)"
)toml";

constexpr char kPerturbation[] = R"toml(
[sigma]
type = "float"
default = 0.0
min = 0.0
doc = "Spread σ of the perturbation force (Sec. III-C); 0 disables it"

[keypoints]
type = "integer"
default = 4
min = 1
max = 10000
doc = "Random instants along the motion, joined by a cubic spline"

[seed]
type = "integer"
default = 1
min = 0
doc = "Random seed of the perturbation (attempt a uses seed + a)"
)toml";

constexpr char kOutput[] = R"toml(
[dir]
type = "string"
default = ""
doc = "Run folder (default runs/<name>); --out overrides it"

[plots]
type = "boolean"
default = true
doc = "Write PNG plots with gnuplot (skipped with a warning when gnuplot is absent)"

[save_model]
type = "boolean"
default = true
doc = "Write model.json"
)toml";

}  // namespace

const ParamSchema& top_level_schema() {
  static const ParamSchema s = ParamSchema::parse(kTopLevel, "pipeline top level schema");
  return s;
}
const ParamSchema& data_schema() {
  static const ParamSchema s = ParamSchema::parse(kData, "[data] schema");
  return s;
}
const ParamSchema& reproduction_schema() {
  static const ParamSchema s = ParamSchema::parse(kReproduction, "[reproduction] schema");
  return s;
}
const ParamSchema& perturbation_schema() {
  static const ParamSchema s = ParamSchema::parse(kPerturbation, "[perturbation] schema");
  return s;
}
const ParamSchema& output_schema() {
  static const ParamSchema s = ParamSchema::parse(kOutput, "[output] schema");
  return s;
}

}  // namespace mimic
