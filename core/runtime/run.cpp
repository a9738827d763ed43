#include "core/runtime/run.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/data/csv_loader.hpp"
#include "core/data/validate.hpp"
#include "core/eval/metrics.hpp"
#include "core/runtime/analyze.hpp"
#include "core/runtime/data_source.hpp"
#include "core/runtime/joint_record.hpp"
#include "core/runtime/json_values.hpp"
#include "core/runtime/plots.hpp"
#include "core/runtime/robot_joints.hpp"
#include "core/runtime/robot_terms.hpp"
#include "core/runtime/run_folder.hpp"
#include "core/runtime/split_metrics.hpp"
#include "core/runtime/step_files.hpp"
#include "core/runtime/task_record.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

std::string section_toml(const toml::table& t) {
  std::ostringstream s;
  s << toml::toml_formatter(t);
  return s.str();
}

std::string read_file(const fs::path& path) {
  return read_input_file(path, kMaxModelBytes, "model file");
}

/// One log line on where the completed rollouts ended (metrics.json's "reached": within
/// [metrics] goal_tolerance of the demonstrations' mean end and slower than rest_speed), those
/// from the demonstrations' starts apart from those from other starts.
void log_goal_reaching(const nlohmann::json& metrics) {
  int reached[2] = {0, 0}, ended[2] = {0, 0};  // from a demonstration's start, from another
  for (const auto& a : metrics["attempts"]) {
    if (!a.contains("reached")) continue;  // stopped early
    const int other = a["demo"].is_null() ? 1 : 0;
    ++ended[other];
    reached[other] += a["reached"].get<bool>() ? 1 : 0;
  }
  if (ended[0] + ended[1] == 0) return;
  std::string line = "at the goal at rest at the end: " + std::to_string(reached[0]) + " of " +
                     std::to_string(ended[0]) + " rollout(s) from the demonstrations' starts";
  if (ended[1] > 0)
    line += ", " + std::to_string(reached[1]) + " of " + std::to_string(ended[1]) +
            " from other starts";
  if (metrics.contains("train") && metrics["train"]["M1"].is_number())
    line += fmt::format("; M1 against each one's own demonstration over its duration = {:.4g}",
                        metrics["train"]["M1"].get<double>());
  spdlog::info("{}", line);
}

}  // namespace

ReproductionOptions reproduction_options(const Pipeline& p, const DemoSet& demos,
                                         const DemoSet& held_out) {
  ReproductionOptions o;
  const ReproductionSettings& r = p.reproduction;
  o.dt = r.dt ? *r.dt : median_sample_interval(demos);
  // The longest demonstration, held-out ones included (each rollout covers its demonstration).
  double longest = 0.0;
  for (const DemoSet* set : {&demos, &held_out})
    for (const auto& d : set->demos) longest = std::max(longest, d.t(d.length() - 1) - d.t(0));
  // A control period of a good part of the motion is no reproduction of it (and its metrics
  // would resample the rollout at the data's rate over its whole, far longer, duration).
  if (r.dt && longest > 0 && *r.dt > longest / 2)
    throw Error("[reproduction] dt = " + std::to_string(*r.dt) +
                " s: expected at most half the longest demonstration's duration (" +
                std::to_string(longest) + " s), so that a reproduction takes a few steps at least");
  o.stop_at_robot_limit = r.stop_at_robot_limit;
  o.kept_samples = r.kept_samples;
  if (r.steps) {
    o.steps = *r.steps;
    // A --set of steps on a pipeline that sets demo_durations (the default one does): steps wins.
    if (r.demo_durations != 1.0)
      spdlog::warn(
          "[reproduction] steps = {} gives the length itself: demo_durations = {} is not used",
          *r.steps, r.demo_durations);
  } else {
    // As long as the longest demonstration, in time: its duration at the control rate.
    const double duration = r.demo_durations * longest;
    o.steps = std::max<int64_t>(2, static_cast<int64_t>(std::llround(duration / o.dt)) + 1);
  }
  const int D = demos.dim();
  if (!r.starts) {
    for (std::size_t m = 0; m < demos.size(); ++m) {
      ReproductionStart s;
      s.position = demos.demos[m].position.col(0);
      if (r.start_velocity_from_demos) s.velocity = demos.demos[m].velocity.col(0);
      s.demo = static_cast<int>(m);
      o.starts.push_back(std::move(s));
    }
  }
  // The held-out demonstrations' starts, whatever the starts key says: the test block scores
  // them.
  for (std::size_t m = 0; m < held_out.size(); ++m) {
    ReproductionStart s;
    s.position = held_out.demos[m].position.col(0);
    if (r.start_velocity_from_demos) s.velocity = held_out.demos[m].velocity.col(0);
    s.demo = static_cast<int>(m);
    s.held_out = true;
    o.starts.push_back(std::move(s));
  }
  // Explicit points: [reproduction] starts (when a list) and extra_starts, at rest.
  auto add_points = [&](const std::vector<StartPoint>& points) {
    for (const StartPoint& point : points) {
      if (static_cast<int>(point.position.size()) != D)
        throw Error(point.where + ": expected a point of " + std::to_string(D) +
                    " numbers (the data's dimension)");
      ReproductionStart s;
      s.position = Eigen::Map<const Eigen::VectorXd>(point.position.data(), D);
      o.starts.push_back(std::move(s));
    }
  };
  if (r.starts) add_points(*r.starts);
  add_points(r.extra_starts);
  if (o.starts.empty()) throw Error(r.starts_where + ": no start positions");
  o.duration = demos.mean_duration();
  o.sample_interval = median_sample_interval(demos);
  o.perturbation.sigma = p.perturbation.sigma;
  o.perturbation.keypoints = p.perturbation.keypoints;
  o.perturbation.seed = p.perturbation.seed;
  return o;
}

namespace {

RunResult write_run(const Pipeline& p, const fs::path& out_dir) {
  RunResult result;
  result.dir = out_dir;

  // The plugins first: their configurations and capabilities are checked before any data is
  // read or model fitted.
  EncoderHandle encoder(p.encoder_lib, section_toml(p.encoder));
  ControllerHandle controller(p.controller_lib, section_toml(p.controller));
  RobotHandle robot(p.robot_lib, section_toml(p.robot));
  check_compatible(encoder, controller);

  std::vector<std::string> columns;
  DemoSplit split = load_demonstration_split(p, &columns);
  result.demos =
      in_robot_terms(std::move(split.train), columns, p.data, robot, p.origin + ": [data]");
  if (!split.test.empty())
    result.held_out =
        in_robot_terms(std::move(split.test), columns, p.data, robot, p.origin + ": [data] test");
  split.train = result.demos;
  split.test = result.held_out;
  const DemoSet& demos = result.demos;
  spdlog::info("data: {} demonstration(s) of D = {} from {}", demos.size(), demos.dim(),
               demos.source);
  if (!result.held_out.empty())
    spdlog::info("data: {} held-out demonstration(s) ([data] test), never learned from",
                 result.held_out.size());

  // Everything that depends on the data's dimension is checked before the fit: the plugins'
  // per-dimension parameters (a workspace box, joint limits), the robot's command space, the
  // start points and extra starts.
  const std::pair<const toml::table*, const Plugin*> sections[] = {
      {&p.encoder, p.encoder_lib.get()},
      {&p.controller, p.controller_lib.get()},
      {&p.robot, p.robot_lib.get()}};
  const char* section_names[] = {"encoder", "controller", "robot"};
  for (int i = 0; i < 3; ++i)
    ParamSchema::parse(sections[i].second->params_toml, sections[i].second->describe())
        .check_dimension(*sections[i].first, section_names[i], p.origin, demos.dim(), p.given);
  const mimic_robot_info robot_info = robot.info();
  if (robot_info.dim != 0 && robot_info.dim != demos.dim())
    throw Error(p.robot_lib->describe() + ": command space has dimension " +
                std::to_string(robot_info.dim) +
                " but the data has D = " + std::to_string(demos.dim()));
  const ReproductionOptions options = reproduction_options(p, demos, result.held_out);

  if (p.encoder_model.empty()) {
    auto last_report = std::chrono::steady_clock::now();
    const auto t0 = std::chrono::steady_clock::now();
    encoder.fit(demos, [&](const char* stage, int64_t done, int64_t total, double value) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_report > std::chrono::milliseconds(500) || done == total) {
        spdlog::info("{}: {} {}/{} (value {:.6g})", encoder.id(), stage, done, total, value);
        last_report = now;
      }
    });
    result.learning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    spdlog::info("{}: learned in {:.4f} s (M4)", encoder.id(), result.learning_seconds);
  } else {
    const fs::path model = resolve_data_path(p, p.encoder_model);
    try {
      encoder.load(read_file(model));
    } catch (const Error& e) {  // the plugin's reason, with the file it was about
      if (std::string(e.what()).find(model.string()) != std::string::npos) throw;
      throw Error(model.string() + " ([encoder] model): " + e.what(), e.kind());
    }
    spdlog::info("{}: model loaded from {}", encoder.id(), model.string());
  }
  const mimic_encoder_info info = encoder.info();
  check_dimension(demos, info.dim, "the encoder's model");

  spdlog::info("reproduction: {} attempt(s) of {} steps, dt = {:.6g} s", options.starts.size(),
               options.steps, options.dt);
  // The robot's joints and frames (robots with mimic.robot.kinematics/1): clamps' names,
  // joints.csv, task.csv.
  const std::optional<RobotJoints> joints = robot_joints(robot);
  {  // reproductions.csv and joints.csv, a row per step as the loop runs
    StepFiles step_files(
        out_dir, demos.dim(), joints ? &*joints : nullptr,
        static_cast<double>(options.steps) * static_cast<double>(options.starts.size()));
    result.attempts = reproduce(encoder, controller, robot, options, &step_files);
    step_files.commit();
  }
  const int64_t stride = result.attempts.empty() ? 1 : result.attempts.front().stride;
  if (stride > 1)
    spdlog::info(
        "reproduction: metrics and plots from one step in {} ([reproduction] kept_samples = {}); "
        "reproductions.csv holds every step",
        stride, options.kept_samples);

  // Metrics M1..M5 (Sec. III-C).
  std::vector<Eigen::MatrixXd> demo_positions;
  for (const auto& d : demos.demos) demo_positions.push_back(d.position);
  nlohmann::json m;
  m["pipeline"] = p.name;
  m["encoder"] = encoder.id();
  m["controller"] = controller.id();
  m["robot"] = robot.id();
  m["M4"] = result.learning_seconds;
  m["dt"] = options.dt;
  m["steps"] = options.steps;
  // The metrics of the attempts are computed from every record_stride-th step (1: every step).
  m["record_stride"] = stride;
  {  // M3 needs 4 samples for a third difference: shorter demonstrations are left out
    std::vector<Eigen::MatrixXd> long_enough;
    for (const auto& d : demo_positions)
      if (d.cols() >= 4) long_enough.push_back(d);
    m["demos_M3"] =
        long_enough.empty()
            ? nlohmann::json()
            : nlohmann::json(mean_demo_jerk(long_enough, median_sample_interval(demos)));
  }
  // The demonstrations' own spread: M1 and M2 of each demonstration against the others.
  if (demo_positions.size() > 1) {
    double spread1 = 0, spread2 = 0;
    for (std::size_t i = 0; i < demo_positions.size(); ++i) {
      std::vector<Eigen::MatrixXd> others;
      for (std::size_t j = 0; j < demo_positions.size(); ++j)
        if (j != i) others.push_back(demo_positions[j]);
      spread1 += metric_m1(demo_positions[i], others);
      spread2 += metric_m2(demo_positions[i], others);
    }
    m["demos_M1"] = spread1 / static_cast<double>(demo_positions.size());
    m["demos_M2"] = spread2 / static_cast<double>(demo_positions.size());
  }
  nlohmann::json attempts = nlohmann::json::array();
  double s1 = 0, s2 = 0, s3 = 0, s5 = 0;
  int completed = 0;
  // A rollout that never leaves its start while the demonstrations move: the controller's
  // command was zero throughout (gain = "fixed" with kp = 0 follows ẋ̂ alone, and dmp's ẋ̂ is 0).
  const Eigen::MatrixXd all_demo_positions = demos.all_positions();
  const double demo_extent =
      all_demo_positions.cols() > 0
          ? (all_demo_positions.rowwise().maxCoeff() - all_demo_positions.rowwise().minCoeff())
                .maxCoeff()
          : 0.0;
  int never_moved = 0;
  for (const Attempt& a : result.attempts) {
    nlohmann::json j;
    j["start"] = vector_json(a.start.position);
    j["demo"] = a.start.demo >= 0 ? nlohmann::json(a.start.demo + 1) : nlohmann::json();
    j["status"] = a.failure.empty() ? "completed" : "stopped";
    j["steps"] = a.steps;
    if (!a.failure.empty()) {  // stopped early: why, and no metrics of a partial motion
      j["error"] = a.failure;
      j["M1"] = j["M2"] = j["M3"] = nullptr;
      j["M5"] = a.retrieval_seconds;
      attempts.push_back(j);
      ++result.stopped_attempts;
      continue;
    }
    ++completed;
    if (a.position.cols() > 1 && demo_extent > 0 &&
        (a.position.colwise() - a.position.col(0)).colwise().norm().maxCoeff() <=
            1e-9 * demo_extent)
      ++never_moved;
    const double m1 = metric_m1(a.position, demo_positions);
    const double m2 = metric_m2(a.position, demo_positions);
    // M3 needs 4 samples for a third difference; shorter runs report it as null.
    const double m3 = a.position.cols() >= 4
                          ? metric_m3(a.position, options.dt * static_cast<double>(a.stride))
                          : std::nan("");
    j["M1"] = number_or_null(m1);
    j["M2"] = number_or_null(m2);
    j["M3"] = number_or_null(m3);
    j["M5"] = a.retrieval_seconds;
    if (a.clamps) {  // the steps that held a joint at a limit, in total and per joint
      nlohmann::json per_joint = nlohmann::json::object();
      int64_t totals[3] = {0, 0, 0};
      for (std::size_t q = 0; q < a.clamps->position.size(); ++q) {
        const int64_t n[3] = {a.clamps->position[q], a.clamps->velocity[q], a.clamps->effort[q]};
        for (int c = 0; c < 3; ++c) totals[c] += n[c];
        if (n[0] + n[1] + n[2] > 0 && joints && q < joints->joints.size())
          per_joint[joints->joints[q].name] = {
              {"position", n[0]}, {"velocity", n[1]}, {"effort", n[2]}};
      }
      j["clamps"] = {{"position", totals[0]},
                     {"velocity", totals[1]},
                     {"effort", totals[2]},
                     {"joints", per_joint}};
    }
    s1 += m1;
    s2 += m2;
    s3 += m3;
    s5 += a.retrieval_seconds;
    attempts.push_back(j);
  }
  m["attempts"] = attempts;
  m["stopped_attempts"] = result.stopped_attempts;
  m["never_moved"] = never_moved;
  if (never_moved > 0)
    spdlog::warn(
        "{} of {} completed rollout(s) never left their start, while the demonstrations move: the "
        "controller's command was zero throughout ({} with {}). With gain = \"fixed\" and kp = 0 "
        "the controller follows the encoder's target velocity alone, and an encoder such as dmp "
        "gives none (set controller.kp, e.g. kv² / 4 for dmp's critically damped Eq. (5))",
        never_moved, completed, encoder.id(), controller.id());
  // Over the attempts that ran every step (none: null).
  const double n = completed > 0 ? static_cast<double>(completed) : std::nan("");
  m["mean"] = {{"M1", number_or_null(s1 / n)},
               {"M2", number_or_null(s2 / n)},
               {"M3", number_or_null(s3 / n)},
               {"M5", number_or_null(s5 / n)}};
  // Each rollout against its own demonstration, the training ones and the held-out ones.
  add_split_metrics(m, encoder, result.attempts, split, p.metrics);
  for (const char* block : {"train", "test"})
    if (m.contains(block) && m[block].value("shorter_than_demonstration", 0) > 0)
      spdlog::warn(
          "{} rollout(s) of the {} demonstrations ended before their demonstration's duration: "
          "their M1-M3, SEA and DTWD cover only the time they ran (raise [reproduction] steps "
          "or demo_durations)",
          m[block]["shorter_than_demonstration"].get<int>(), block);
  result.metrics_json = m.dump(2) + "\n";

  // The run folder.
  write_file_atomically(
      out_dir / "pipeline.toml",
      "# Fully resolved pipeline written by mimic (every default filled in).\n# Origin: " +
          p.origin + "\n\n" + p.to_toml());
  write_csv(out_dir / "demos.csv", demos);
  if (!result.held_out.empty()) write_csv(out_dir / "held_out.csv", result.held_out);
  // Where the robot's joints were.
  const bool joint_record =
      joints && !result.attempts.empty() &&
      result.attempts.front().joints.rows() == static_cast<Eigen::Index>(joints->joints.size());
  std::optional<TaskPaths> task;  // where the robot's frame went (and the demonstrations')
  if (joint_record) {
    task = task_paths(demos, result.attempts, *joints, RobotKinematicsView(robot));
    if (task->attempts.empty())
      task.reset();
    else
      write_task_csv(out_dir / "task.csv", *task);
  }
  if (p.output.save_model) write_file_atomically(out_dir / "model.json", encoder.save());
  const std::string inspect = encoder.inspect();
  write_file_atomically(out_dir / "inspect.json", inspect + "\n");
  write_file_atomically(out_dir / "metrics.json", result.metrics_json);
  const bool plots = p.output.plots;
  // The model as linear systems (mimic.encoder.state_space/1), where the encoder offers it:
  // state_space.json, the stability analysis (Sec. II-A, Appendix A) and the field plot.
  // A model whose systems cannot be read (a singular state, say) still leaves a whole run folder:
  // the analysis is skipped with a warning naming why.
  std::optional<std::vector<LinearState>> states;
  bool unreadable = false;
  try {
    states = encoder.linear_states();
  } catch (const std::exception& e) {
    unreadable = true;
    spdlog::warn("stability analysis and field plot: skipped: {}", e.what());
  }
  if (plots) {
    FieldFn field;
    if (states) field = [&](const Eigen::VectorXd& x) { return encoder.field_velocity(x); };
    try {
      write_run_plots(out_dir, result.demos, result.attempts, inspect,
                      p.name + ": " + encoder.id() + " + " + controller.id() + ", " +
                          std::to_string(demos.size()) + " demonstrations" +
                          (result.held_out.empty()
                               ? std::string()
                               : " (+ " + std::to_string(result.held_out.size()) + " held out)") +
                          " in " + std::to_string(demos.dim()) + "-D",
                      field, result.held_out);
    } catch (const std::exception& e) {
      spdlog::warn("plots: skipped after an error (check {}'s inspect output): {}", encoder.id(),
                   e.what());
    }
    if (joint_record)
      write_joint_plots(out_dir, result.attempts, *joints, p.name + ": " + robot.id());
    if (task) write_task_plots(out_dir, *task, p.name + ": " + robot.id());
  }
  if (!states && !unreadable) {
    spdlog::info("stability analysis: skipped ({} offers no {})", encoder.id(),
                 MIMIC_EXT_ENCODER_STATE_SPACE);
  } else if (states) {
    try {
      const StabilitySettings settings = stability_settings(controller, options.dt);
      write_file_atomically(out_dir / "state_space.json",
                            state_space_json(*states, settings).dump(1) + "\n");
      write_stability(out_dir, stability_report(*states, settings), plots,
                      p.name + ": " + encoder.id() + " + " + controller.id());
    } catch (const std::exception& e) {
      spdlog::warn("stability analysis: skipped: {}", e.what());
    }
  }
  spdlog::info("mean M1 = {:.4g}, M2 = {:.4g}, M3 = {:.4g}, M5 = {:.3g} s", s1 / n, s2 / n, s3 / n,
               s5 / n);
  log_goal_reaching(m);
  return result;
}

}  // namespace

RunResult run_pipeline(const Pipeline& p, const fs::path& target) {
  // The folder replaced at the end must not take the model this run loads with it: only its
  // model.json is written again (output.save_model). Compared as RunFolder names the folder, and
  // by file identity, so that "..", symlinks and trailing slashes name what is replaced.
  if (!p.encoder_model.empty()) {
    std::error_code ec;
    const fs::path folder = run_folder_target(target);
    const fs::path model = fs::weakly_canonical(resolve_data_path(p, p.encoder_model), ec);
    bool inside = false;
    if (!ec && fs::is_directory(folder, ec))
      for (fs::path a = model.parent_path(); !inside && !a.empty(); a = a.parent_path()) {
        inside = fs::equivalent(a, folder, ec);
        if (a == a.root_path()) break;
      }
    const bool written_again = p.output.save_model && model.filename() == "model.json" &&
                               fs::equivalent(model.parent_path(), folder, ec);
    if (inside && !written_again)
      throw Error(model.string() + " ([encoder] model) lies in the run folder " + target.string() +
                  ", which this run replaces: give another --out (only its model.json is kept, "
                  "with output.save_model = true)");
  }
  // Written whole into a private folder, put in place at the end (run_folder.hpp).
  RunFolder folder(target);
  try {
    RunResult result = write_run(p, folder.path());
    folder.commit();
    result.dir = folder.target();
    return result;
  } catch (...) {
    if (folder.abandon())
      spdlog::warn("the run stopped; what it had written is in {} (incomplete)",
                   folder.path().string());
    throw;
  }
}

}  // namespace mimic
