// mimic: learn a time-independent model of demonstrated movements and replay
// it on a robot (Calinon et al.). See README.md.
#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>

#include "commands.hpp"
#include "core/common/error.hpp"
#include "core/runtime/cancellation.hpp"
#include "mimic/abi.h"

namespace {

// An error as one line of printable text (issue 14: a CR-only CSV was echoed whole with its raw
// bytes): line ends, other control bytes and bytes that are not UTF-8 are written as escapes
// (\r, \n, \x01, \xff); text in UTF-8 (κP, ẋ) stays. A message longer than 2000 bytes keeps
// its first and last 1000 (cut between characters).
std::string one_line(std::string_view message) {
  constexpr std::size_t kKeep = 1000;
  std::string out;
  const auto escape = [&](unsigned char u) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "\\x%02x", u);
    out += hex;
  };
  for (std::size_t i = 0; i < message.size();) {
    const auto u = static_cast<unsigned char>(message[i]);
    if (u == '\n') {
      out += "\\n";
    } else if (u == '\r') {
      out += "\\r";
    } else if (u == '\t') {
      out += ' ';
    } else if (u < 0x20 || u == 0x7f) {
      escape(u);
    } else if (u < 0x80) {
      out += static_cast<char>(u);
    } else {
      // A UTF-8 sequence: its length from the lead byte, then continuation bytes 10xxxxxx;
      // C1 controls (U+0080..U+009F, 0xc2 0x80..0x9f) are escaped like the C0 ones.
      const std::size_t n = u >= 0xf0 && u <= 0xf4 ? 4 : u >= 0xe0 ? 3 : u >= 0xc2 ? 2 : 0;
      bool valid = n > 0 && u < 0xf5 && i + n <= message.size();
      for (std::size_t k = 1; valid && k < n; ++k)
        valid = (static_cast<unsigned char>(message[i + k]) & 0xc0) == 0x80;
      if (valid && u == 0xc2 && static_cast<unsigned char>(message[i + 1]) < 0xa0) valid = false;
      if (!valid) {
        escape(u);
        ++i;
        continue;
      }
      out.append(message.substr(i, n));
      i += n;
      continue;
    }
    ++i;
  }
  if (out.size() > 2 * kKeep) {
    // Cut between characters: never inside a UTF-8 sequence (escapes are plain ASCII).
    std::size_t head = kKeep, tail = out.size() - kKeep;
    while (head > 0 && (static_cast<unsigned char>(out[head]) & 0xc0) == 0x80) --head;
    while (tail < out.size() && (static_cast<unsigned char>(out[tail]) & 0xc0) == 0x80) ++tail;
    std::string cut = out.substr(0, head);
    cut.append(" [... ").append(std::to_string(tail - head)).append(" bytes ...] ");
    cut.append(out, tail, std::string::npos);
    out = std::move(cut);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  auto logger = spdlog::stderr_color_mt("mimic");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  spdlog::cfg::load_env_levels();  // SPDLOG_LEVEL=debug

  CLI::App app{"mimic: learning gestures by imitation with HMM, GMR and dynamical systems"};
  app.set_version_flag("--version", std::string("mimic ") + MIMIC_VERSION + " (plugin ABI " +
                                        std::to_string(MIMIC_ABI_MAJOR) + "." +
                                        std::to_string(MIMIC_ABI_MINOR) + ")");
  app.require_subcommand(1);
  app.fallthrough();  // --plugin-dir and -q may follow the subcommand too
  mimic::host::PluginArgs plugin_args;
  bool quiet = false;
  app.add_option("--plugin-dir", plugin_args.plugin_dirs,
                 "Folder searched for plugins first (repeatable)");
  app.add_flag("--allow-unsafe-plugins", plugin_args.allow_unsafe_plugins,
               "Load plugins from files or folders writable by group or others, or owned by "
               "another user (refused by default: anyone who can write there can run code as you)");
  app.add_flag("--first-plugin-wins", plugin_args.first_plugin_wins,
               "Where two different files on the search path hold a plugin of the same kind and "
               "id, take the one found first (refused by default)");
  app.add_flag("-q,--quiet", quiet, "Only warnings and errors on stderr");

  mimic::host::RunArgs run_args;
  CLI::App* run =
      app.add_subcommand("run", "Run a pipeline (the embedded default when no file is given)");
  run->add_option("pipeline", run_args.pipeline, "Pipeline TOML file");
  run->add_option("--out", run_args.out, "Run folder (default: [output] dir, else runs/<name>)");
  run->add_option("--set", run_args.overrides, "Override a key: section.key=value (repeatable)");

  CLI::App* plugins =
      app.add_subcommand("plugins", "List every plugin found: kind, id, version, ABI, path");

  mimic::host::EvaluateArgs evaluate_args;
  CLI::App* evaluate = app.add_subcommand(
      "evaluate",
      "Run an experiment: methods x datasets x swept keys, one row per attempt (results.csv, "
      "summary.csv, results.md); a rerun resumes");
  evaluate->add_option("experiment", evaluate_args.experiment, "Experiment TOML file")->required();
  evaluate->add_option("--out", evaluate_args.out, "Output folder (default: evaluations/<name>)");
  evaluate->add_option("--jobs", evaluate_args.jobs, "Cells run at once (default: the cores)")
      ->check(CLI::Range(1, 1024));
  CLI::Option* list = evaluate->add_flag("--list", evaluate_args.list,
                                         "Print the cells (index, done or not, what each runs)");
  CLI::Option* cell =
      evaluate
          ->add_option("--cell", evaluate_args.cell,
                       "Run this cell alone, in this process (a scheduler's array task)")
          ->check(CLI::Range(0, 100000));
  CLI::Option* merge = evaluate->add_flag(
      "--merge", evaluate_args.merge,
      "Only combine the rows written so far into results.csv, summary.csv and results.md");
  CLI::Option* slurm = evaluate->add_flag(
      "--slurm", evaluate_args.slurm,
      "Write a Slurm job array of the cells not done (one cell per task) and a merge job after "
      "them, into <out>/slurm/");
  evaluate->add_flag("--submit", evaluate_args.submit, "With --slurm: submit both with sbatch")
      ->needs(slurm);
  evaluate
      ->add_option(
          "--sbatch", evaluate_args.sbatch,
          "With --slurm: one more #SBATCH option, e.g. --sbatch=--partition=short "
          "(repeatable; not --array, --export, --ntasks, --cpus-per-task, --wrap, --output, "
          "--error or --job-name, which mimic sets)")
      ->needs(slurm)
      ->allow_extra_args(false);
  list->excludes(cell)->excludes(merge)->excludes(slurm);
  cell->excludes(merge)->excludes(slurm);
  merge->excludes(slurm);

  std::vector<std::string> compare_runs;
  std::string compare_out;
  CLI::App* compare = app.add_subcommand(
      "compare",
      "Runs side by side: their metrics in a table and their trajectories in one figure");
  compare->add_option("runs", compare_runs, "Run folders (as mimic run writes them)")->required();
  compare->add_option("--out", compare_out, "Output folder (default: comparison)");

  std::string describe_id;
  CLI::App* describe =
      app.add_subcommand("describe", "Print a plugin's (or a pipeline section's) parameters");
  describe
      ->add_option("id", describe_id, "Plugin id, or data / reproduction / perturbation / output")
      ->required();
  bool describe_schema = false;
  describe->add_flag(
      "--schema", describe_schema,
      "Print the parameter schema as a TOML document, in the form of a plugin's params_toml");

  std::string analyze_dir;
  CLI::App* analyze = app.add_subcommand(
      "analyze", "Stability of a run's model: poles and equilibria (stability.json)");
  analyze->add_option("run_dir", analyze_dir, "Run folder written by `mimic run`")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success))
      return app.exit(e);  // --help
    // A command line mimic cannot read: one line, as every other error, and exit code 2.
    std::string what = e.what(), commands;
    bool known = false;
    for (const CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {
      commands += " " + c->get_name();
      known = known || (argc > 1 && c->get_name() == argv[1]);
    }
    if (argc > 1 && argv[1][0] != '-' && !known)
      what = std::string("unknown command '") + argv[1] + "'; the commands:" + commands;
    std::fprintf(stderr, "mimic: error: %s (mimic --help lists the commands and options)\n",
                 one_line(what).c_str());
    return 2;
  }
  if (quiet) spdlog::set_level(spdlog::level::warn);
  run_args.plugin = plugin_args;
  evaluate_args.plugin = plugin_args;
  mimic::install_interrupt_handler();  // Ctrl-C: plugins stop their long work cleanly
  try {
    if (*run) return mimic::host::run(run_args);
    if (*evaluate) return mimic::host::evaluate(evaluate_args);
    if (*compare) return mimic::host::compare(compare_runs, compare_out);
    if (*plugins) return mimic::host::plugins(plugin_args);
    if (*analyze) return mimic::host::analyze(analyze_dir);
    if (*describe) return mimic::host::describe(describe_id, describe_schema, plugin_args);
  } catch (const mimic::Error& e) {
    if (e.kind() == mimic::ErrorKind::cancelled) {
      std::fprintf(stderr, "mimic: stopped: %s\n", one_line(e.what()).c_str());
      return 130;  // as a shell reports SIGINT
    }
    std::fprintf(stderr, "mimic: error: %s\n", one_line(e.what()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "mimic: error: out of memory (the data, the model or the run is larger "
                 "than this machine can hold)\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mimic: error: %s\n", one_line(e.what()).c_str());
    return 1;
  }
  return 2;
}
