// The Slurm job array of an experiment (slurm_job.hpp).
#include "core/runtime/slurm_job.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <sstream>
#include <string_view>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"

extern char** environ;

namespace mimic {

namespace fs = std::filesystem;

namespace {

/// A word for the shell, in single quotes ('\'' for a quote inside).
std::string shell_word(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string command_line(const std::vector<std::string>& words) {
  std::ostringstream s;
  for (std::size_t i = 0; i < words.size(); ++i) s << (i ? " " : "") << shell_word(words[i]);
  return s.str();
}

/// How long sbatch may take to answer (it retries an unreachable controller for about a minute).
constexpr int kSbatchSeconds = 120;

/// Runs `words` (words[0] looked up on PATH) and returns its exit status and what it printed
/// (stdout and stderr together); killed, and an error, after kSbatchSeconds.
std::pair<int, std::string> run_and_read(const std::vector<std::string>& words) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) throw Error(std::string("pipe: ") + std::strerror(errno), ErrorKind::io);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::vector<std::string> copy = words;
  std::vector<char*> argv;
  for (auto& w : copy) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (rc != 0) {
    close(pipe_fds[0]);
    throw Error(words[0] + ": cannot run it (" + std::strerror(rc) +
                    "); is Slurm's client on PATH? `mimic evaluate --slurm` without --submit "
                    "writes the scripts only",
                ErrorKind::io);
  }
  std::string output;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(kSbatchSeconds);
  pollfd fd{pipe_fds[0], POLLIN, 0};
  bool open = true;
  while (open) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      close(pipe_fds[0]);
      throw Error(command_line(words) + ": no answer within " + std::to_string(kSbatchSeconds) +
                      " s (is the Slurm controller reachable? SLURM_CONF)",
                  ErrorKind::io);
    }
    if (poll(&fd, 1, 200) <= 0) continue;
    char buffer[4096];
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0)
      output.append(buffer, static_cast<std::size_t>(n));
    else if (n == 0 || errno != EINTR)
      open = false;  // the end of its output
  }
  close(pipe_fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128, output};
}

/// sbatch --parsable prints "jobid" or "jobid;cluster".
std::string submit(const std::vector<std::string>& words) {
  const auto [status, output] = run_and_read(words);
  std::string id = output.substr(0, output.find_first_of(";\n"));
  const bool numeric =
      !id.empty() && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (status != 0)
    throw Error(command_line(words) + ": failed (exit " + std::to_string(status) + "): " + output,
                ErrorKind::io);
  if (!numeric)
    throw Error(command_line(words) + ": printed no job id (expected one, --parsable): " + output,
                ErrorKind::io);
  return id;
}

}  // namespace

std::string array_ranges(const std::vector<int>& indices) {
  std::vector<int> v = indices;
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::ostringstream s;
  for (std::size_t i = 0; i < v.size();) {
    std::size_t j = i;
    while (j + 1 < v.size() && v[j + 1] == v[j] + 1) ++j;
    s << (i ? "," : "") << v[i];
    if (j > i) s << "-" << v[j];
    i = j + 1;
  }
  return s.str();
}

SlurmJob write_slurm_job(const Experiment& e, const SlurmSettings& settings,
                         std::vector<int> todo) {
  if (todo.empty()) throw Error("slurm: no cells to run");
  for (const auto& o : settings.sbatch_options) {
    if (o.find_first_of("\n\r#") != std::string::npos || o.empty() || o.front() != '-')
      throw Error("--sbatch '" + o +
                  "': expected one sbatch option, as --partition=short or -p short (no newline, "
                  "no #)");
    // The array, the environment and the tasks (one, on one core) map an array task onto its
    // cell; the job's name and log files are what mimic prints. sbatch takes a unique prefix of a
    // long option too.
    const std::string name = o.substr(0, o.find_first_of("= \t"));
    std::string ours;
    if (name.rfind("--", 0) == 0 && name.size() >= 4) {
      for (const char* option : {"--array", "--export", "--ntasks", "--cpus-per-task", "--wrap",
                                 "--output", "--error", "--job-name"})
        if (std::string_view(option).starts_with(name)) ours = option;
    } else if (name.size() >= 2 && name[0] == '-' && name[1] != '-') {
      for (const char* option : {"-a", "-n", "-c", "-o", "-e", "-J"})
        if (name[1] == option[1]) ours = option;
    }
    if (!ours.empty())
      throw Error("--sbatch '" + o + "': mimic sets " + ours +
                  " itself (each array task runs one cell, its log where mimic says)");
  }
  std::sort(todo.begin(), todo.end());
  const fs::path out = fs::absolute(settings.out).lexically_normal();
  SlurmJob job;
  job.cells_script = out / "slurm" / "cells.sbatch";
  job.merge_script = out / "slurm" / "merge.sbatch";
  job.logs = out / "slurm" / "logs";
  std::error_code ec;
  fs::create_directories(job.logs, ec);
  if (ec)
    throw Error(job.logs.string() + ": cannot create the folder: " + ec.message(), ErrorKind::io);
  // Chunks of at most kSlurmArrayChunk consecutive indices' worth of task ids.
  for (std::size_t i = 0; i < todo.size();) {
    SlurmArray a;
    a.offset = todo[i] / kSlurmArrayChunk * kSlurmArrayChunk;
    std::vector<int> tasks;
    while (i < todo.size() && todo[i] < a.offset + kSlurmArrayChunk)
      tasks.push_back(todo[i++] - a.offset);
    a.array = array_ranges(tasks);
    job.arrays.push_back(std::move(a));
  }
  const std::string experiment = fs::absolute(settings.experiment).lexically_normal().string();
  std::vector<std::string> cell = {fs::absolute(settings.mimic).string(), "evaluate", experiment,
                                   "--out", out.string()};
  cell.insert(cell.end(), settings.host_arguments.begin(), settings.host_arguments.end());
  const auto header = [&](std::ostream& os, const std::string& name, const std::string& log) {
    os << "#!/bin/bash\n# Written by `mimic evaluate --slurm` for experiment '" << e.name << "' ("
       << experiment << ").\n#SBATCH --job-name=" << name
       << "\n#SBATCH --output=" << (job.logs / log).string()
       << "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    for (const auto& o : settings.sbatch_options) os << "#SBATCH " << o << "\n";
  };
  write_file_atomically(job.cells_script, [&](std::ostream& os) {
    header(os, "mimic-" + e.name, "%A_%a.out");
    os << "#SBATCH --array=" << job.arrays.front().array << "\n"
       << "# One cell per array task: task i runs cell MIMIC_CELL_OFFSET + i, its rows written\n"
       << "# atomically to rows/NNNN.csv (a task that runs again redoes only its cell).\n";
    if (job.arrays.size() > 1)
      os << "# The cells span " << job.arrays.size() << " arrays of at most " << kSlurmArrayChunk
         << " tasks (Slurm's MaxArraySize); mimic evaluate --slurm --submit submits each with\n"
         << "# --array and --export=ALL,MIMIC_CELL_OFFSET=<offset>:";
    for (std::size_t k = 1; k < job.arrays.size(); ++k)
      os << (k > 1 ? "," : "") << " offset " << job.arrays[k].offset << ": " << job.arrays[k].array;
    if (job.arrays.size() > 1) os << "\n";
    os << "set -eu\ncell=$(( SLURM_ARRAY_TASK_ID + ${MIMIC_CELL_OFFSET:-"
       << job.arrays.front().offset << "} ))\nexec " << command_line(cell) << " --cell \"$cell\"\n";
  });
  write_file_atomically(job.merge_script, [&](std::ostream& os) {
    header(os, "mimic-" + e.name + "-merge", "merge_%j.out");
    os << "# Run once every cell's task has ended (sbatch --dependency=afterany:<array jobs>).\n"
       << "set -eu\nexec " << command_line(cell) << " --merge\n";
  });
  return job;
}

SlurmSubmission submit_slurm_job(const SlurmJob& job) {
  SlurmSubmission s;
  for (const SlurmArray& a : job.arrays)
    s.array_jobs.push_back(submit({"sbatch", "--parsable", "--array=" + a.array,
                                   "--export=ALL,MIMIC_CELL_OFFSET=" + std::to_string(a.offset),
                                   job.cells_script.string()}));
  std::string after = "afterany";
  for (const auto& id : s.array_jobs) after += ":" + id;
  s.merge_job =
      submit({"sbatch", "--parsable", "--dependency=" + after, job.merge_script.string()});
  return s;
}

}  // namespace mimic
