#include "core/runtime/pipeline_settings.hpp"

#include "core/common/error.hpp"

namespace mimic {

namespace {

/// "file:line:col" of a node of a pipeline (the file its parser was given), or "--set key".
std::string located(const toml::node& n, const std::string& key) {
  const auto& path = n.source().path;
  return where(n, path ? *path : std::string("pipeline"), key);
}

/// A list of points [[x1, x2], ...] of finite numbers (any dimension, checked later).
std::vector<StartPoint> points(const toml::node& n, const std::string& key) {
  const toml::array& list = *n.as_array();
  std::vector<StartPoint> out;
  const std::string section = key.substr(0, key.find('.'));
  const std::string name = key.substr(key.find('.') + 1);
  for (std::size_t i = 0; i < list.size(); ++i) {
    StartPoint p;
    p.where = located(list[i], key) + ": [" + section + "] " + name + "[" + std::to_string(i) + "]";
    const toml::array* point = list[i].as_array();
    if (!point) throw Error(p.where + ": expected a point [x1, x2, ...]");
    for (const toml::node& x : *point) {
      auto v = x.value<double>();
      if (!v || !std::isfinite(*v)) throw Error(p.where + ": expected finite numbers");
      p.position.push_back(*v);
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace

const ParamTable<TopSettings>& top_level_table() {
  static const ParamTable<TopSettings> t = [] {
    ParamTable<TopSettings> t;
    t.text("name", &TopSettings::name, "")
        .doc("Name of the pipeline (default: the file's stem); names the run folder runs/<name>");
    t.text("description", &TopSettings::description, "").doc("Free text");
    return t;
  }();
  return t;
}

const ParamTable<DataSettings>& data_table() {
  static const ParamTable<DataSettings> t = [] {
    using S = DataSettings;
    ParamTable<S> t;
    t.custom("source", {"string"}, toml::value<std::string>("vite"),
             [](S& s, const toml::node& n, const std::string&) {
               s.source_name = *n.value<std::string>();  // one of the choices
               s.source = s.source_name == "csv"       ? S::Source::csv
                          : s.source_name == "lasa"    ? S::Source::lasa
                          : s.source_name == "letters" ? S::Source::letters
                                                       : S::Source::vite;
             })
        .choices({"vite", "csv", "lasa", "letters"})
        .doc(
            "vite: the paper's synthetic generator (Sec. III-A); csv: one CSV file; lasa, "
            "letters: the MATLAB files of ../shared/data");
    t.text("path", &S::path, "")
        .doc(
            "File to read (csv, lasa, letters). Relative paths are tried against the pipeline "
            "file's folder, then the working directory");
    // A selection of demonstrations, [data] `name` at `where`: N (a count, at most `most`) or
    // a list of 1-based numbers.
    const auto read_numbers = [](const toml::node& n, const std::string& key,
                                 const std::string& name, const std::string& where, int most,
                                 std::optional<int>& count, std::vector<int>& list) {
      count.reset();
      list.clear();
      if (auto c = n.value_exact<int64_t>()) {
        if (*c > most) throw Error(where + ": at most " + std::to_string(most));
        count = static_cast<int>(*c);
        return;
      }
      for (const toml::node& e : *n.as_array()) {
        auto v = e.value_exact<int64_t>();
        if (!v || *v < 1 || *v > 1000000)
          throw Error(located(e, key) + ": [data] " + name +
                      ": expected 1-based demonstration numbers");
        list.push_back(static_cast<int>(*v));
      }
    };
    // demos and train: one selection (the training demonstrations), two names.
    const auto read_selection = [read_numbers](S& s, const toml::node& n, const std::string& key,
                                               const std::string& name) {
      s.demos_where = located(n, key) + ": [data] " + name;
      if (n.is_string()) return;  // "all"
      read_numbers(n, key, name, s.demos_where, 1000000, s.demo_count, s.demo_list);
      if (!s.demo_count && s.demo_list.empty())
        throw Error(s.demos_where + ": an empty list (\"all\"?)");
    };
    t.custom("demos", {"integer", "array"}, toml::value<std::string>("all"),
             [read_selection](S& s, const toml::node& n, const std::string& key) {
               read_selection(s, n, key, "demos");  // read before train (declaration order)
             })
        .min(1)
        .keyword("all")
        .doc(
            "vite: number of demonstrations (\"all\" = the paper's 3); files: a 1-based "
            "selection [1,2,3,4], or N for the first N, or \"all\"");
    t.custom("train", {"integer", "array"}, toml::value<std::string>("demos"),
             [read_selection](S& s, const toml::node& n, const std::string& key) {
               if (n.is_string()) return;  // "demos": the demos key says
               if (s.demo_count || !s.demo_list.empty())
                 throw Error(located(n, key) +
                             ": [data] train and [data] demos name the same selection (the "
                             "training demonstrations): give one of them");
               s.train_given = true;
               read_selection(s, n, key, "train");
             })
        .min(1)
        .keyword("demos")
        .doc(
            "The training demonstrations, as demos (the same selection under the name that "
            "pairs with test); \"demos\" = the demos key says");
    t.custom("test", {"integer", "array"}, toml::value<std::string>("none"),
             [read_numbers](S& s, const toml::node& n, const std::string& key) {
               s.test_where = located(n, key) + ": [data] test";
               if (n.is_string()) return;  // "none"
               read_numbers(n, key, "test", s.test_where, 100000, s.test_count, s.test_list);
               if (!s.test_count && s.test_list.empty())
                 throw Error(s.test_where + ": an empty list (\"none\"?)");
             })
        .min(1)
        .keyword("none")
        .doc(
            "Held-out demonstrations, never learned from: reproduced from their starts after "
            "the training ones and scored in metrics.json's \"test\" block (the training ones "
            "in \"train\"). \"none\"; N = the N after the training ones (vite: N more "
            "generated with the same seed; files: those numbered after the last training "
            "one); or a 1-based list [5,6,7] (files)");
    t.number("subsample", &S::subsample, 1)
        .min(1)
        .max(1000000)
        .doc("Keep every n-th sample of each demonstration (csv, lasa, letters)");
    t.choice("velocity", &S::central_differences, "auto",
             {{"auto", false}, {"central_differences", true}})
        .doc(
            "auto: the file's velocities where it has them, central differences otherwise; "
            "central_differences: always recompute");
    t.number("dims", &S::dims, 2).min(1).max(10000).doc("vite: dimension D of the generated data");
    t.number("keypoints", &S::keypoints, 4)
        .min(2)
        .max(10000)
        .doc("vite: number of keypoints X drawn from U(0,1)^D");
    t.number("noise", &S::noise, 0.1)
        .min(0)
        .doc("vite: standard deviation of the Gaussian noise on the keypoints, per demonstration");
    t.number("seed", &S::seed, 1).min(0).doc("vite: random seed");
    t.number("dt", &S::dt, 0.003).min(1e-9).doc("vite: integration step (s)");
    t.numbers("lower", &S::lower)
        .doc(
            "vite: with upper, the box the generator's unit box is mapped onto, one value per "
            "dimension: x -> lower + (upper - lower) x for positions, (upper - lower) x for "
            "velocities (the VITE system is linear, so the result is VITE data over that box: "
            "a robot's joint ranges, or the space its hand reaches; the keypoints' noise takes "
            "the data out of the box by about noise times its size, so leave that margin to a "
            "robot's limits); empty: the unit box");
    t.numbers("upper", &S::upper).doc("vite: the other corner of that box");
    t.custom("space", {"string"}, toml::value<std::string>("plain"),
             [](S& s, const toml::node& n, const std::string&) {
               s.space_name = *n.value<std::string>();  // one of the choices
               s.space = s.space_name == "joint"  ? S::Space::joint
                         : s.space_name == "task" ? S::Space::task
                                                  : S::Space::plain;
             })
        .choices({"plain", "joint", "task"})
        .doc(
            "What the demonstrations are in robot terms. plain: numbered coordinates (csv "
            "header demo,t,x1,...,xD), learned as they are. joint: the robot's joint angles "
            "(csv: demo,t then one column per joint, named as `mimic describe <robot>` lists "
            "them, in any order; vite: dims = the robot's joints). task: a frame's position, "
            "or position and orientation (csv: demo,t,x,y,z or demo,t,x,y,z,qw,qx,qy,qz, in m "
            "and a unit quaternion in the robot's base frame; vite: dims = 3). Joint or task "
            "data are converted into the space the robot is commanded in ([robot] space): "
            "joint angles into the commanded frame's pose by forward kinematics (velocities by "
            "its Jacobian), a frame's poses into joint angles by the robot's inverse kinematics "
            "(each sample from the previous one's solution)");
    t.text("frame", &S::frame, "")
        .doc(
            "space = \"task\": the frame the data hold (empty: the frame the robot commands "
            "in task space, its first frame, the end effector, in joint space)");
    t.check([](const S& s, const std::string& section) {
      if (s.space != S::Space::plain &&
          (s.source == S::Source::lasa || s.source == S::Source::letters))
        throw Error(section + ".space = \"" + s.space_name + "\" applies to source = \"csv\" or " +
                    "\"vite\"; the " + s.source_name + " files are plain 2-D handwriting");
      if (!s.frame.empty() && s.space != S::Space::task)
        throw Error(section +
                    ".frame applies to space = \"task\" (it names the frame the data "
                    "hold)");
      if (s.space == S::Space::task && s.source == S::Source::vite && s.dims != 3)
        throw Error(section +
                    ".space = \"task\" with source = \"vite\" generates a frame's "
                    "position: dims must be 3, not " +
                    std::to_string(s.dims));
      if (s.lower.size() != s.upper.size())
        throw Error(section + ".lower has " + std::to_string(s.lower.size()) + " values and " +
                    section + ".upper " + std::to_string(s.upper.size()));
      if (!s.lower.empty() && static_cast<int>(s.lower.size()) != s.dims)
        throw Error(section + ".lower and .upper have " + std::to_string(s.lower.size()) +
                    " values but dims = " + std::to_string(s.dims));
      for (std::size_t d = 0; d < s.lower.size(); ++d)
        if (!(s.lower[d] < s.upper[d]))
          throw Error(section + ".lower[" + std::to_string(d) + "] must be below " + section +
                      ".upper[" + std::to_string(d) + "]");
    });
    return t;
  }();
  return t;
}

const ParamTable<ReproductionSettings>& reproduction_table() {
  static const ParamTable<ReproductionSettings> t = [] {
    using S = ReproductionSettings;
    ParamTable<S> t;
    t.number("dt", &S::dt, 0.0)
        .min(1e-9)
        .default_keyword("data")
        .doc("Control period Δt (s); \"data\" = the demonstrations' median sample interval");
    t.number("steps", &S::steps, 0)
        .min(1)
        .default_keyword("demos")
        .doc("Steps per reproduction; \"demos\" = as long as the longest demonstration");
    t.number("demo_durations", &S::demo_durations, 1.0)
        .min(1e-6)
        .max(1e6)
        .doc(
            "With steps = \"demos\": the reproduction lasts this many times the longest "
            "demonstration's duration (3 lets a rollout show where it comes to rest; the "
            "held-out metrics compare it with its demonstration over that one's duration); with "
            "steps given, not used (the run says so)");
    t.custom("starts", {"array"}, toml::value<std::string>("demos"),
             [](S& s, const toml::node& n, const std::string& key) {
               s.starts_where = located(n, key) + ": [reproduction] starts";
               if (!n.is_string()) s.starts = points(n, key);
             })
        .keyword("demos")
        .doc(
            "Start positions: \"demos\" = each demonstration's first sample, or a list of "
            "points [[x1, x2], ...]");
    t.custom(
         "extra_starts", {"array"}, toml::array{},
         [](S& s, const toml::node& n, const std::string& key) { s.extra_starts = points(n, key); })
        .doc(
            "More start positions [[x1, x2], ...] (at rest) after those of starts, e.g. a start "
            "the demonstrations did not cover");
    t.choice("start_velocity", &S::start_velocity_from_demos, "demos",
             {{"demos", true}, {"zero", false}})
        .doc(
            "Start velocity for demonstration starts: the demonstration's own, or zero "
            "(explicit starts are at rest)");
    t.choice("at_robot_limit", &S::stop_at_robot_limit, "clamp", {{"clamp", false}, {"stop", true}})
        .doc(
            "A command beyond a joint's position, velocity or effort limit: \"clamp\" = the robot "
            "holds the joint at the limit and the steps are counted (metrics.json), as a real "
            "arm's controller does; \"stop\" = the attempt stops at the first such step, named "
            "(robots that count their clamps; the host reads the counts after every step)");
    t.number("kept_samples", &S::kept_samples, 65536)
        .min(2)
        .max(int64_t{1} << 28)
        .doc(
            "Samples of each attempt kept in memory for the metrics and plots: every step when "
            "steps <= kept_samples, else every ⌈steps / kept_samples⌉-th (metrics.json: "
            "record_stride); reproductions.csv and joints.csv always hold every step");
    return t;
  }();
  return t;
}

const ParamTable<PerturbationSettings>& perturbation_table() {
  static const ParamTable<PerturbationSettings> t = [] {
    using S = PerturbationSettings;
    ParamTable<S> t;
    t.number("sigma", &S::sigma, 0.0)
        .min(0)
        .doc("Spread σ of the perturbation force (Sec. III-C); 0 disables it");
    t.number("keypoints", &S::keypoints, 4)
        .min(1)
        .max(10000)
        .doc("Random instants along the motion, joined by a cubic spline");
    t.number("seed", &S::seed, 1)
        .min(0)
        .doc("Random seed of the perturbation (attempt a uses seed + a)");
    return t;
  }();
  return t;
}

const ParamTable<MetricsSettings>& metrics_table() {
  static const ParamTable<MetricsSettings> t = [] {
    using S = MetricsSettings;
    ParamTable<S> t;
    t.number("goal_tolerance", &S::goal_tolerance, 0.01)
        .min(0)
        .max(1e12)
        .doc(
            "A rollout reached the goal (the training demonstrations' mean end point) when it "
            "ends this close to it and slower than rest_speed; relative: a fraction of the "
            "demonstrations' extent (the diagonal of their bounding box)");
    t.number("rest_speed", &S::rest_speed, 0.001)
        .min(0)
        .max(1e12)
        .doc(
            "At rest below this speed (the goal test, and where a rollout's motion ends for "
            "DTWD); relative: a fraction of the demonstrations' mean peak speed");
    t.choice("tolerances", &S::absolute, "relative", {{"relative", false}, {"absolute", true}})
        .doc(
            "relative: goal_tolerance and rest_speed scale with the data (one default for "
            "metres and millimetres); absolute: both in the data's own units (mm, mm/s)");
    return t;
  }();
  return t;
}

const ParamTable<OutputSettings>& output_table() {
  static const ParamTable<OutputSettings> t = [] {
    using S = OutputSettings;
    ParamTable<S> t;
    t.text("dir", &S::dir, "")
        .doc(
            "Run folder (default runs/<name>): a relative path without '..', under the working "
            "directory; --out overrides it and may be anywhere");
    t.flag("plots", &S::plots, true)
        .doc("Write PNG plots with gnuplot (skipped with a warning when gnuplot is absent)");
    t.flag("save_model", &S::save_model, true).doc("Write model.json");
    return t;
  }();
  return t;
}

}  // namespace mimic
