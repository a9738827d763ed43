// The host's sections of a pipeline as typed settings: the top level, [data], [reproduction],
// [perturbation] and [output], each declared once in a parameter table that gives its schema
// (`mimic describe data`), its validation (file:line messages) and its defaults. Plugin
// sections ([encoder], [controller], [robot]) are the plugins' own: the host checks them
// against the plugin's schema and hands them over the ABI as TOML.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/params/param_table.hpp"

namespace mimic {

struct TopSettings {
  std::string name;  ///< empty: the pipeline file's stem
  std::string description;
};

struct DataSettings {
  enum class Source { vite, csv, lasa, letters };
  Source source{};
  std::string source_name;  ///< as written: "vite", "csv", ...
  std::string path;         ///< csv, lasa, letters
  /// demos: "all" (empty count and list), N (count), or a 1-based selection (list).
  std::optional<int> demo_count;
  std::vector<int> demo_list;
  std::string demos_where;  ///< where demos was given, for messages
  /// train: the same selection as demos, under the name that pairs with test (give one of them).
  bool train_given = false;
  /// test: held-out demonstrations, loaded from the same source and never learned from; their
  /// starts are reproduced after the training ones and metrics.json scores them in its "test"
  /// block. "none" (both empty); N: the N demonstrations after the training ones (vite: N more
  /// generated with the same seed; files: those numbered after the last training one); a list:
  /// 1-based numbers in the file, none of them a training one.
  std::optional<int> test_count;
  std::vector<int> test_list;
  std::string test_where;
  int subsample{};
  bool central_differences{};  ///< velocity = "central_differences"
  // The VITE generator (Sec. III-A).
  int dims{};
  int keypoints{};
  double noise{};
  uint64_t seed{};
  double dt{};
  /// The box the generated data are mapped onto, x -> lower + (upper - lower) x per dimension
  /// (empty: the generator's unit box), so a robot's joint ranges or reachable space can hold it.
  std::vector<double> lower, upper;
  /// What the demonstrations are in robot terms (robot_terms.hpp): plain coordinates, the
  /// robot's joint angles, or a frame's pose; and that frame (empty: the robot's).
  enum class Space { plain, joint, task };
  Space space{};
  std::string space_name;
  std::string frame;
};

/// A start position as given ([reproduction] starts or extra_starts), its dimension checked
/// against the data's once they are read.
struct StartPoint {
  std::vector<double> position;
  std::string where;  ///< "file:line:col: [reproduction] starts[i]"
};

struct ReproductionSettings {
  std::optional<double> dt;      ///< empty: "data", the demonstrations' median sample interval
  std::optional<int64_t> steps;  ///< empty: "demos", as long as the longest demonstration
  double demo_durations{};       ///< steps = "demos": this many times its duration
  std::optional<std::vector<StartPoint>> starts;  ///< empty: "demos", each one's first sample
  std::string starts_where;
  std::vector<StartPoint> extra_starts;
  bool start_velocity_from_demos{};  ///< start_velocity = "demos"
  bool stop_at_robot_limit{};        ///< at_robot_limit = "stop"
  int64_t kept_samples{};            ///< samples of each attempt kept for metrics and plots
};

struct PerturbationSettings {
  double sigma{};
  int keypoints{};
  uint64_t seed{};
};

/// How the held-out metrics decide that a rollout reached the goal, at rest (goal_reaching.hpp),
/// and where a rollout's motion ends for DTWD (demo_comparison.hpp).
struct MetricsSettings {
  double goal_tolerance{};  ///< relative: a fraction of the demonstrations' extent
  double rest_speed{};      ///< relative: a fraction of their mean peak speed
  bool absolute{};          ///< tolerances = "absolute": both in the data's own units
};

struct OutputSettings {
  std::string dir;  ///< empty: runs/<name>
  bool plots{};
  bool save_model{};
};

const ParamTable<TopSettings>& top_level_table();
const ParamTable<DataSettings>& data_table();
const ParamTable<ReproductionSettings>& reproduction_table();
const ParamTable<PerturbationSettings>& perturbation_table();
const ParamTable<MetricsSettings>& metrics_table();
const ParamTable<OutputSettings>& output_table();

}  // namespace mimic
