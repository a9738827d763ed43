#include "commands.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <thread>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/common/error.hpp"
#include "core/params/param_schema.hpp"
#include "core/runtime/analyze.hpp"
#include "core/runtime/cancellation.hpp"
#include "core/runtime/compare.hpp"
#include "core/runtime/evaluate.hpp"
#include "core/runtime/experiment.hpp"
#include "core/runtime/pipeline.hpp"
#include "core/runtime/pipeline_settings.hpp"
#include "core/runtime/plugin_probe.hpp"
#include "core/runtime/plugin_registry.hpp"
#include "core/runtime/robot_joints.hpp"
#include "core/runtime/run.hpp"
#include "core/runtime/slurm_job.hpp"

extern const char* const mimic_default_pipeline;
extern char** environ;

namespace mimic::host {

namespace fs = std::filesystem;

namespace {

PluginRegistry scan(const PluginArgs& args) {
  for (const auto& d : args.plugin_dirs)
    if (!fs::is_directory(d)) throw Error("--plugin-dir " + d.string() + ": no such folder");
  PluginLoadOptions options;
  options.allow_unsafe_permissions = args.allow_unsafe_plugins;
  options.first_plugin_wins = args.first_plugin_wins;
  options.probe_cache = default_probe_cache();
  return PluginRegistry(plugin_search_path(args.plugin_dirs), options);
}

/// What opening the libraries so far found wrong (the registry opens them as they are needed).
void report(const PluginRegistry& r) {
  for (const auto& w : r.warnings()) spdlog::warn("{}", w);
  for (const auto& c : r.conflicts()) spdlog::warn("{}", c);
  for (const auto& f : r.failures()) spdlog::warn("skipping {}", f.message);
}

/// The pipeline a run starts from: the file, or the embedded default when `file` is empty.
BasePipeline load_pipeline(const fs::path& file) {
  BasePipeline b;
  if (file.empty()) {
    b.origin = "<default pipeline>";
    b.doc = parse_pipeline_text(mimic_default_pipeline, b.origin);
    b.default_name = "default";
  } else {
    b.origin = file.string();
    b.doc = read_pipeline_file(file);
    b.base_dir = file.parent_path();
    b.default_name = file.stem().string();
  }
  return b;
}

std::string about(double seconds) {
  char s[32];
  if (seconds < 90)
    std::snprintf(s, sizeof s, "%.0f s", seconds);
  else if (seconds < 5400)
    std::snprintf(s, sizeof s, "%.1f min", seconds / 60);
  else
    std::snprintf(s, sizeof s, "%.1f h", seconds / 3600);
  return s;
}

/// The arguments every cell of `mimic evaluate` is given besides its own: where the plugins are.
std::vector<std::string> cell_host_arguments(const EvaluateArgs& args) {
  std::vector<std::string> words;
  for (const auto& d : args.plugin.plugin_dirs) words.insert(words.end(), {"--plugin-dir", d});
  if (args.plugin.allow_unsafe_plugins) words.emplace_back("--allow-unsafe-plugins");
  if (args.plugin.first_plugin_wins) words.emplace_back("--first-plugin-wins");
  return words;
}

/// `mimic evaluate --slurm [--submit]`: the job array of the cells not done, and its merge job.
int write_slurm(const Experiment& e, const std::vector<Cell>& cells, const fs::path& out,
                const EvaluateArgs& args) {
  (void)load_pipeline(e.pipeline);  // a base pipeline that does not parse stops it here
  std::vector<int> todo;
  for (const Cell& c : cells)
    if (cell_state(e, c, out) != CellState::done) todo.push_back(c.index);
  if (todo.empty()) {
    std::printf(
        "experiment '%s': all %zu cells are done; nothing to submit (--merge combines "
        "them)\n",
        e.name.c_str(), cells.size());
    return 0;
  }
  SlurmSettings settings;
  settings.mimic = fs::read_symlink("/proc/self/exe");
  settings.experiment = args.experiment;
  settings.out = out;
  settings.host_arguments = cell_host_arguments(args);
  settings.sbatch_options = args.sbatch;
  const SlurmJob job = write_slurm_job(e, settings, todo);
  std::printf("experiment '%s': %zu of %zu cells to run as %zu job array(s)\nwrote %s\nwrote %s\n",
              e.name.c_str(), todo.size(), cells.size(), job.arrays.size(),
              job.cells_script.string().c_str(), job.merge_script.string().c_str());
  if (!args.submit) {
    std::string again = "mimic evaluate " + args.experiment + " --out " + out.string() + " --slurm";
    for (const auto& o : args.sbatch) again += " '--sbatch=" + o + "'";
    std::printf("submit with: %s --submit\n", again.c_str());
    if (job.arrays.size() == 1)
      std::printf(
          "(or by hand: jobid=$(sbatch --parsable %s) && sbatch "
          "--dependency=afterany:$jobid %s)\n",
          job.cells_script.string().c_str(), job.merge_script.string().c_str());
    else
      std::printf(
          "(the cells span %zu arrays of at most %d tasks: submit with --submit, which "
          "gives each its --array and offset)\n",
          job.arrays.size(), kSlurmArrayChunk);
    return 0;
  }
  const SlurmSubmission s = submit_slurm_job(job);
  std::string arrays;
  for (const auto& id : s.array_jobs) arrays += (arrays.empty() ? "" : ",") + id;
  std::printf(
      "submitted: the cells as job %s, the merge as job %s (after them); logs in %s\n"
      "watch with: squeue -j %s,%s\n",
      arrays.c_str(), s.merge_job.c_str(), job.logs.string().c_str(), arrays.c_str(),
      s.merge_job.c_str());
  return 0;
}

/// Starts `mimic evaluate FILE --out OUT --cell N` (`self`: this executable), its output into
/// `log`.
pid_t spawn_cell(const fs::path& self, const EvaluateArgs& args, const fs::path& out, int index,
                 const fs::path& log) {
  std::vector<std::string> words = {self.string(), "evaluate", args.experiment,      "--out",
                                    out.string(),  "--cell",   std::to_string(index)};
  const std::vector<std::string> host_words = cell_host_arguments(args);
  words.insert(words.end(), host_words.begin(), host_words.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw Error("cannot start cell " + std::to_string(index) + " (" + self.string() +
                "): " + std::strerror(rc));
  return pid;
}

/// The cells' processes. Unwinding (an error in the loop) interrupts and reaps those still
/// running, so none writes rows after the sweep has stopped.
struct CellProcesses {
  struct Running {
    int index;
    std::chrono::steady_clock::time_point started;
  };
  std::map<pid_t, Running> running;
  bool interrupted = false;

  /// SIGINT to every cell still running, once (a Ctrl-C that reached the parent alone).
  void interrupt() {
    if (interrupted) return;
    interrupted = true;
    for (const auto& [pid, r] : running) kill(pid, SIGINT);
  }
  ~CellProcesses() {
    if (running.empty()) return;
    interrupt();
    for (const auto& [pid, r] : running) {
      int status = 0;
      while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
};

/// Whether a cell's process was stopped by Ctrl-C (its cell is not a result: it runs again).
bool interrupted_by_user(int status) {
  return (WIFSIGNALED(status) && WTERMSIG(status) == SIGINT) ||
         (WIFEXITED(status) && WEXITSTATUS(status) == 130);
}

const char* state_name(CellState s) {
  return s == CellState::done ? "done" : s == CellState::stale ? "stale" : "-";
}

/// Why a cell's process ended without its rows.
std::string ended(int status) {
  if (WIFSIGNALED(status))
    return "the cell's process ended on signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "the cell's process ended with exit code " + std::to_string(WEXITSTATUS(status)) +
         " without writing its rows";
}

}  // namespace

int evaluate(const EvaluateArgs& args) {
  const Experiment e = read_experiment(args.experiment);
  const std::vector<Cell> cells = experiment_cells(e);
  const fs::path out = args.out.empty() ? fs::path("evaluations") / e.name : fs::path(args.out);
  if (args.list) {
    for (const Cell& c : cells)
      std::printf("%4d  %-5s  %s\n", c.index, state_name(cell_state(e, c, out)),
                  c.label(e).c_str());
    return 0;
  }
  if (args.cell >= 0) {
    // The sweep passes a Ctrl-C on to its cells (CellProcesses::interrupt), which the terminal's
    // reached too when they share its process group: one Ctrl-C, not two.
    parents_sigint_is_no_second_ctrl_c();
    if (args.cell >= static_cast<int>(cells.size()))
      throw Error(args.experiment + ": no cell " + std::to_string(args.cell) + " (it has " +
                  std::to_string(cells.size()) + ", 0 to " + std::to_string(cells.size() - 1) +
                  ")");
    PluginRegistry registry = scan(args.plugin);
    const Cell& cell = cells[static_cast<std::size_t>(args.cell)];
    spdlog::info("cell {}: {}", cell.index, cell.label(e));
    const bool ran = run_cell(e, cell, load_pipeline(e.pipeline), out, registry);
    report(registry);
    std::printf("wrote %s\n", fs::absolute(cell_rows_file(out, cell.index)).string().c_str());
    return ran ? 0 : 3;
  }
  if (args.slurm) return write_slurm(e, cells, out, args);
  if (!args.merge) {
    // A base pipeline that does not parse stops the sweep before it starts.
    (void)load_pipeline(e.pipeline);
    std::vector<int> todo;
    int stale = 0;
    for (const Cell& c : cells) {
      const CellState state = cell_state(e, c, out);
      if (state != CellState::done) todo.push_back(c.index);
      stale += state == CellState::stale ? 1 : 0;
    }
    if (stale > 0)
      spdlog::warn(
          "{} cells have rows of another cell at their index (the experiment changed since "
          "they ran): they run again",
          stale);
    const std::size_t jobs = args.jobs > 0
                                 ? static_cast<std::size_t>(args.jobs)
                                 : std::max<std::size_t>(1, std::thread::hardware_concurrency());
    spdlog::info("experiment '{}': {} cells, {} done before, {} to run, {} at a time, into {}",
                 e.name, cells.size(), cells.size() - todo.size(), todo.size(), jobs,
                 fs::absolute(out).string());
    make_folder(out / "logs");
    const fs::path self = fs::read_symlink("/proc/self/exe");
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    CellProcesses cells_running;
    auto& running = cells_running.running;
    std::size_t next = 0, finished = 0;
    const auto log_of = [&](int index) {
      return out / "logs" / (cell_folder(out, index).filename().string() + ".log");
    };
    while (next < todo.size() || !running.empty()) {
      if (cancel_requested()) cells_running.interrupt();
      while (!cancel_requested() && next < todo.size() && running.size() < jobs) {
        const int index = todo[next++];
        running[spawn_cell(self, args, out, index, log_of(index))] = {index, Clock::now()};
      }
      if (running.empty()) break;
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);  // polled: a Ctrl-C is seen within 20 ms
      if (pid == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        continue;
      }
      if (pid < 0) {
        if (errno == EINTR) continue;
        throw Error(std::string("waiting for the cells: ") + std::strerror(errno));
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const int index = it->second.index;
      const Cell& cell = cells[static_cast<std::size_t>(index)];
      const double seconds =
          std::chrono::duration<double>(Clock::now() - it->second.started).count();
      running.erase(it);
      const bool done = cell_state(e, cell, out) == CellState::done;
      if (!done && (cancel_requested() || interrupted_by_user(status))) {
        std::fprintf(stderr, "cell %d (%s): interrupted; it runs again on resume\n", index,
                     cell.label(e).c_str());
        continue;
      }
      ++finished;
      std::string outcome = "ok";
      if (!done) {
        const std::string why = ended(status) + " (log: " + log_of(index).string() + ")";
        write_failed_cell(e, cell, out, why, seconds);
        outcome = "FAILED: " + why;
      } else if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
        outcome = "FAILED (its row says why; log: " + log_of(index).string() + ")";
      }
      const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
      const double left =
          elapsed / static_cast<double>(finished) * static_cast<double>(todo.size() - finished);
      std::fprintf(stderr, "[%zu/%zu] cell %d (%s): %s, %.1f s; about %s left\n", finished,
                   todo.size(), index, cell.label(e).c_str(), outcome.c_str(), seconds,
                   about(left).c_str());
    }
    if (cancel_requested())
      throw Error(std::to_string(finished) + " of " + std::to_string(todo.size()) +
                      " cells finished; the same command again resumes (finished cells are kept)",
                  ErrorKind::cancelled);
  }
  const MergeReport r = merge_rows(e, out);
  for (const auto& f : {r.results, r.summary, r.table, r.ranking})
    if (!f.empty()) std::printf("wrote %s\n", fs::absolute(f).string().c_str());
  if (!r.figures.empty())
    std::printf("wrote %zu figures in %s\n", r.figures.size(),
                fs::absolute(out / "figures").string().c_str());
  if (r.missing > 0)
    spdlog::warn("{} of {} cells have no rows yet (not run, or still running)", r.missing, r.cells);
  if (r.failed > 0)
    spdlog::warn("{} of {} cells failed (status \"failed\" in results.csv, with the error)",
                 r.failed, r.cells);
  return r.failed > 0 || r.missing > 0 ? 3 : 0;
}

int run(const RunArgs& args) {
  PluginRegistry registry = scan(args.plugin);

  BasePipeline base = load_pipeline(args.pipeline);
  if (args.pipeline.empty())
    spdlog::info(
        "no pipeline given: running the embedded default pipeline "
        "(configs/pipelines/default.toml)");
  for (const auto& notice : apply_overrides(base.doc, args.overrides)) spdlog::info("{}", notice);
  const Pipeline pipeline =
      resolve_pipeline(base.doc, base.origin, base.base_dir, base.default_name, registry);
  report(registry);
  for (const auto& w : pipeline.warnings) spdlog::warn("{}", w);

  fs::path out = args.out;
  if (out.empty()) out = pipeline.output.dir;
  if (out.empty()) out = fs::path("runs") / pipeline.name;
  spdlog::info("pipeline '{}': encoder {}, controller {}, robot {}", pipeline.name,
               pipeline.encoder_lib->id, pipeline.controller_lib->id, pipeline.robot_lib->id);
  const RunResult result = run_pipeline(pipeline, out);
  std::printf("wrote %s\n", fs::absolute(result.dir).string().c_str());
  if (result.stopped_attempts > 0) {
    // The run folder is whole; some attempts in it are not (metrics.json says which and why).
    std::string first;
    for (const auto& a : result.attempts)
      if (!a.failure.empty()) {
        first = a.failure;
        break;
      }
    std::fprintf(stderr, "mimic: %d of %zu attempts stopped early (see metrics.json): %s\n",
                 result.stopped_attempts, result.attempts.size(), first.c_str());
    return 3;
  }
  return 0;
}

int analyze(const fs::path& run_dir) {
  const nlohmann::json report = analyze_run(run_dir);
  std::printf("%-6s %-14s %-26s %-26s\n", "STATE", "BASIC", "EXTENDED kP=0 (c / d)",
              "EXTENDED kP=max (c / d)");
  auto verdict = [](bool ok) { return ok ? "stable" : "UNSTABLE"; };
  for (const auto& st : report["states"]) {
    const auto& e = st["extended"];
    std::printf("%-6d %-14s %-8s / %-15s %-8s / %-15s\n", st["state"].get<int>(),
                verdict(st["basic"]["stable"]), verdict(e[0]["continuous"]["stable"]),
                verdict(e[0]["discrete"]["stable"]), verdict(e[1]["continuous"]["stable"]),
                verdict(e[1]["discrete"]["stable"]));
  }
  std::printf("wrote %s\n", fs::absolute(run_dir / "stability.json").string().c_str());
  return 0;
}

int plugins(const PluginArgs& args) {
  PluginRegistry registry = scan(args);
  std::printf("%-11s %-14s %-9s %-5s %s\n", "KIND", "ID", "VERSION", "ABI", "PATH");
  for (const auto& p : registry.plugins())
    std::printf("%-11s %-14s %-9s %u.%-3u %s\n", kind_name(p->kind).c_str(), p->id.c_str(),
                p->version.c_str(), p->abi_major, p->abi_minor, p->path.string().c_str());
  for (const auto& f : registry.failures()) std::printf("broken: %s\n", f.message.c_str());
  for (const auto& w : registry.warnings()) spdlog::warn("{}", w);
  for (const auto& c : registry.conflicts()) spdlog::warn("{}", c);
  std::printf("searched:");
  for (const auto& d : registry.search_path()) std::printf(" %s", d.string().c_str());
  std::printf("\n");
  return 0;
}

int describe(const std::string& id, bool as_schema, const PluginArgs& args) {
  struct HostSection {
    const char* name;
    ParamSchema schema;
  };
  const HostSection host_sections[] = {{"data", data_table().schema()},
                                       {"reproduction", reproduction_table().schema()},
                                       {"perturbation", perturbation_table().schema()},
                                       {"metrics", metrics_table().schema()},
                                       {"output", output_table().schema()}};
  for (const auto& s : host_sections)
    if (id == s.name) {
      if (as_schema)
        std::printf("%s", s.schema.to_toml().c_str());
      else
        std::printf("[%s] (pipeline section of the host)\n%s", s.name, s.schema.describe().c_str());
      return 0;
    }
  PluginRegistry registry = scan(args);
  bool found = false;
  for (const auto& p : registry.plugins()) {
    if (p->id != id) continue;
    found = true;
    const ParamSchema schema = ParamSchema::parse(p->params_toml, p->describe());
    if (as_schema) {  // the schema document (mimic_plugin.params_toml), as the host reads it
      std::printf("%s", schema.to_toml().c_str());
      continue;
    }
    std::printf(
        "%s '%s' %s (ABI %u.%u)\n  %s\n  %s\n  provides: %s\n  needs: %s\n\n"
        "[%s] parameters (plugin = \"%s\"):\n%s\n",
        kind_name(p->kind).c_str(), p->id.c_str(), p->version.c_str(), p->abi_major, p->abi_minor,
        p->summary.c_str(), p->path.string().c_str(), capability_names(p->provides).c_str(),
        capability_names(p->needs).c_str(), kind_name(p->kind).c_str(), p->id.c_str(),
        schema.describe().c_str());
    // A robot with kinematics: its joints, limits and frames, as its default configuration has
    // them (the sources are cited in the plugin's summary and description files).
    if (p->kind == MIMIC_KIND_ROBOT && (p->provides & MIMIC_CAP_KINEMATICS)) {
      const RobotHandle robot(p, "");
      if (const auto joints = robot_joints(robot))
        std::printf("%s\n", describe_robot_joints(*joints).c_str());
    }
  }
  report(registry);
  if (!found)
    throw Error(
        "no plugin or pipeline section '" + id +
        "' (try `mimic plugins`, or one of: data, reproduction, perturbation, metrics, output)");
  return 0;
}

int compare(const std::vector<std::string>& runs, const std::string& out) {
  std::vector<fs::path> dirs(runs.begin(), runs.end());
  const ComparisonFiles f =
      compare_runs(dirs, out.empty() ? fs::path("comparison") : fs::path(out));
  for (const auto& file : {f.csv, f.markdown, f.figure})
    if (!file.empty()) std::printf("wrote %s\n", fs::absolute(file).string().c_str());
  return 0;
}

}  // namespace mimic::host
