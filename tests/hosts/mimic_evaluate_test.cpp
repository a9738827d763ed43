// End-to-end: `mimic evaluate` on a tiny experiment (issue 11's first tests): every cell's rows,
// a failing cell recorded while the others complete, a resumed sweep that skips finished cells,
// `--cell` rows merged equal to the whole run, and bad experiment files refused by name.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include "evaluate_support.hpp"
#include "host_support.hpp"
#include "plugins.hpp"

using namespace mimic::test;

TEST(MimicEvaluate, ATinyExperimentRunsEveryCellAndASecondRunResumesWithoutRedoingAny) {
  const fs::path dir = scratch("evaluate_tiny");
  const fs::path file = write_experiment(dir, kTiny), out = dir / "out";

  const Result list = host("evaluate " + file.string() + " --list --out " + out.string());
  ASSERT_EQ(list.code, 0) << list.output;
  EXPECT_NE(list.output.find("hmm on base, data.seed = 3"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("dmp on base, data.seed = 5"), std::string::npos) << list.output;

  const Result r = host("evaluate " + file.string() + " --jobs 2 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("[4/4]"), std::string::npos) << r.output;  // progress, all four cells
  EXPECT_NE(r.output.find("left"), std::string::npos) << r.output;   // and a time-left estimate
  const auto rows = read_results(out / "results.csv");
  ASSERT_EQ(rows.size(), 16u) << r.output;  // 4 cells x 4 attempts (3 demonstrations + 1 start)
  std::map<std::string, int> per_cell;
  for (const auto& row : rows) {
    ++per_cell[row.at("cell")];
    EXPECT_EQ(row.at("status"), "completed") << row.at("error");
    for (const char* m :
         {"M1", "M2", "M3", "M5", "M4", "seconds", "final_distance", "final_speed", "reached"})
      EXPECT_FALSE(row.at(m).empty()) << m << " of cell " << row.at("cell");
    // Attempts from a demonstration's start are scored against it; the extra start is not.
    const bool from_demo = !row.at("demo").empty();
    EXPECT_EQ(row.at("split"), from_demo ? "train" : "");
    for (const char* m : {"demo_M1", "demo_M2", "DTWD", "SEA"})
      EXPECT_EQ(row.at(m).empty(), !from_demo) << m << " of cell " << row.at("cell");
    // The dmp encoder's ẋ̂ = 0 is no velocity field (split_metrics.hpp): no velocity RMSE.
    EXPECT_EQ(row.at("velocity_rmse").empty(), !from_demo || row.at("method") == "dmp")
        << "cell " << row.at("cell");
  }
  EXPECT_EQ(per_cell, (std::map<std::string, int>{{"0", 4}, {"1", 4}, {"2", 4}, {"3", 4}}));
  EXPECT_EQ(rows[0].at("method"), "hmm");
  EXPECT_EQ(rows[0].at("data.seed"), "3");
  EXPECT_EQ(rows[15].at("method"), "dmp");
  EXPECT_EQ(rows[15].at("data.seed"), "5");
  // The summary: one line per method and seed, over the 4 attempts.
  std::ifstream summary(out / "summary.csv");
  std::string header, line;
  std::getline(summary, header);
  EXPECT_EQ(
      header.rfind("method,split,data.seed,attempts,failed_cells,M1_median,M1_mean,M1_spread", 0),
      0u)
      << header;
  int groups = 0;  // per method, split (the demonstrations' starts, the extra start) and seed
  while (std::getline(summary, line)) groups += line.empty() ? 0 : 1;
  EXPECT_EQ(groups, 8);
  const std::string table = slurp(out / "results.md");
  EXPECT_NE(table.find("| hmm | train | 3 | 3 | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| hmm | - | 3 | 1 | 0 |"), std::string::npos) << table;
  EXPECT_TRUE(fs::exists(out / "cells" / "0000" / "metrics.json"));
  // The figures: each metric against the swept key, a line per method with error bars, as PNG
  // and SVG beside their data and script.
  const bool gnuplot = std::system("command -v gnuplot >/dev/null 2>&1") == 0;
  if (!gnuplot) std::printf("gnuplot absent: the figures' data and scripts only are checked\n");
  for (const std::string m : {"M1", "M2", "M3", "M4", "M5"}) {
    const fs::path figures = out / "figures";
    const std::string gp = slurp(figures / (m + ".gp"));
    EXPECT_NE(gp.find("set title 'experiment tiny: " + m + " against data.seed'"),
              std::string::npos)
        << gp;
    EXPECT_NE(gp.find("set xtics ('3' 0, '5' 1)"), std::string::npos) << gp;
    // A colour per method, a point type per split, the quartiles as error bars.
    EXPECT_NE(gp.find("using 1:2:3:4 with yerrorlines lw 2 lc rgb '#0072b2' pt 7 dt 1 title "
                      "'hmm (train)'"),
              std::string::npos)
        << gp;
    EXPECT_NE(gp.find("lc rgb '#d55e00' pt 5 dt 1 title 'dmp (other starts)'"), std::string::npos)
        << gp;
    EXPECT_NE(gp.find("title 'dmp (other starts)'"), std::string::npos) << gp;
    EXPECT_NE(gp.find("set ylabel '" + m + ": "), std::string::npos) << gp;
    if (gnuplot) {
      EXPECT_EQ(slurp(figures / (m + ".png")).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8))
          << m << ".png is not a PNG";
      EXPECT_NE(slurp(figures / (m + ".svg")).find("<svg"), std::string::npos) << m << ".svg";
    }
    // Four lines (hmm, dmp; from the demonstrations' starts and from the extra start) of two
    // points each (seeds 3 and 5), in the data file; M1-M3 also have the demonstrations' own
    // value at both seeds, dashed (the paper's Fig. 4 reference for M3).
    std::istringstream data(slurp(figures / (m + ".dat")));
    std::string line;
    int points = 0;
    while (std::getline(data, line)) points += !line.empty() && line[0] != '#' ? 1 : 0;
    const bool reference = m == "M1" || m == "M2" || m == "M3";
    EXPECT_EQ(points, reference ? 10 : 8) << m;
    EXPECT_EQ(gp.find("dt 2 lc rgb '#000000' title 'demonstrations'") != std::string::npos,
              reference)
        << gp;
  }

  // Resumed: nothing left to run, and no row file is rewritten.
  const auto written = fs::last_write_time(out / "rows" / "0002.csv");
  const Result again = host("evaluate " + file.string() + " --out " + out.string());
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(out / "rows" / "0002.csv"), written);
  // One cell's rows removed (as after an interrupted sweep): only that cell runs again, and
  // its results are the same (fixed seeds).
  // An earlier run of it that was killed left its half-written folder (a SIGTERM, a SIGKILL):
  // the cell that runs again removes it; another cell's is left alone.
  fs::remove(out / "rows" / "0001.csv");
  for (const char* killed : {".0001.incomplete-AbC123", ".0000.incomplete-XyZ789"}) {
    fs::create_directories(out / "cells" / killed);
    std::ofstream(out / "cells" / killed / "reproductions.csv") << "attempt,step\n1,";
  }
  const Result resumed = host("evaluate " + file.string() + " --out " + out.string());
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_FALSE(fs::exists(out / "cells" / ".0001.incomplete-AbC123"));
  EXPECT_TRUE(fs::exists(out / "cells" / ".0000.incomplete-XyZ789"));
  EXPECT_NE(resumed.output.find("1 to run"), std::string::npos) << resumed.output;
  EXPECT_NE(resumed.output.find("[1/1] cell 1 "), std::string::npos) << resumed.output;
  EXPECT_EQ(fs::last_write_time(out / "rows" / "0002.csv"), written);
  const auto rows_again = read_results(out / "results.csv");
  ASSERT_EQ(rows_again.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(without_times(rows_again[i]), without_times(rows[i])) << "row " << i;

  // The cells run one by one with --cell (as a scheduler's array tasks), then merged: the same
  // rows as the whole run.
  const fs::path cells_out = dir / "by_cell";
  for (int c = 0; c < 4; ++c) {
    const Result one = host("evaluate " + file.string() + " --cell " + std::to_string(c) +
                            " --out " + cells_out.string());
    ASSERT_EQ(one.code, 0) << one.output;
  }
  const Result partial = host("evaluate " + file.string() + " --merge --out " + cells_out.string());
  ASSERT_EQ(partial.code, 0) << partial.output;
  const auto merged = read_results(cells_out / "results.csv");
  ASSERT_EQ(merged.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(without_times(merged[i]), without_times(rows[i])) << "row " << i;

  // A damaged row file is named with what is wrong in it: its header, or a metric that is not a
  // number; restored, the merge passes again.
  {
    const fs::path row_file = cells_out / "rows" / "0000.csv";
    const std::string good = slurp(row_file);
    const auto merge_fails_with = [&](const std::string& text, const std::string& expected) {
      std::ofstream(row_file, std::ios::binary | std::ios::trunc) << text;
      const Result r = host("evaluate " + file.string() + " --merge --out " + cells_out.string());
      EXPECT_EQ(r.code, 1) << r.output;
      EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
    };
    merge_fails_with("x" + good, row_file.string() + ": its header is not this experiment's");
    const std::size_t second_line = good.find('\n') + 1;
    const auto first_rows = read_results(row_file);
    std::string with_nan = good;
    const std::string m1 = first_rows.front().at("M1");
    with_nan.replace(with_nan.find("," + m1 + ",", second_line), m1.size() + 2, ",nan,");
    merge_fails_with(with_nan, row_file.string() + ": M1: 'nan' is not a metric value");
    std::ofstream(row_file, std::ios::binary | std::ios::trunc) << good;
    EXPECT_EQ(host("evaluate " + file.string() + " --merge --out " + cells_out.string()).code, 0);
  }

  // The experiment edited (seed 5 -> 7): cells 1 and 3 now hold another cell's rows. A merge
  // refuses them by name; a run redoes exactly those two.
  std::string edited = kTiny;
  edited.replace(edited.find("values = [3, 5]"), 15, "values = [3, 7]");
  write_experiment(dir, edited);
  const Result stale = host("evaluate " + file.string() + " --merge --out " + out.string());
  EXPECT_EQ(stale.code, 1) << stale.output;
  EXPECT_NE(stale.output.find("0001.csv: rows of another cell than 1 (hmm on base, data.seed = 7)"),
            std::string::npos)
      << stale.output;
  const Result redo = host("evaluate " + file.string() + " --out " + out.string());
  ASSERT_EQ(redo.code, 0) << redo.output;
  EXPECT_NE(redo.output.find("2 cells have rows of another cell"), std::string::npos)
      << redo.output;
  EXPECT_NE(redo.output.find("2 to run"), std::string::npos) << redo.output;
  EXPECT_EQ(fs::last_write_time(out / "rows" / "0002.csv"), written);
  for (const auto& row : read_results(out / "results.csv")) EXPECT_NE(row.at("data.seed"), "5");
  fs::remove_all(dir);
}

TEST(MimicEvaluate, AFailingCellIsRecordedWithItsErrorAndTheOthersComplete) {
  const fs::path dir = scratch("evaluate_failing");
  // The swept key is one dmp does not have: its cells fail at resolution, hmm's run.
  const fs::path file = write_experiment(dir, R"(
[experiment]
set = ["output.plots = false"]
[[method]]
name = "hmm"
set = ["encoder.plugin = \"hmm\""]
[[method]]
name = "dmp"
set = ["encoder.plugin = \"dmp\""]
[[sweep]]
key = "encoder.num_states"
values = [2, 3]
)");
  const fs::path out = dir / "out";
  const Result r = host("evaluate " + file.string() + " --out " + out.string());
  EXPECT_EQ(r.code, 3) << r.output;  // some cells failed
  EXPECT_NE(r.output.find("2 of 4 cells failed"), std::string::npos) << r.output;
  const auto rows = read_results(out / "results.csv");
  int completed = 0, failed = 0;
  for (const auto& row : rows) {
    if (row.at("method") == "hmm") {
      EXPECT_EQ(row.at("status"), "completed");
      ++completed;
    } else {
      EXPECT_EQ(row.at("status"), "failed");
      EXPECT_NE(row.at("error").find("num_states"), std::string::npos) << row.at("error");
      ++failed;
    }
  }
  EXPECT_EQ(completed, 8);  // 2 cells x 4 attempts
  EXPECT_EQ(failed, 2);     // one row per failed cell
  // A failed cell is done: a rerun does not retry it (remove its row to run it again).
  const Result again = host("evaluate " + file.string() + " --out " + out.string());
  EXPECT_NE(again.output.find("0 to run"), std::string::npos) << again.output;
  fs::remove_all(dir);
}

// A cell's log says what mimic run says of the same overrides: the keys a plugin swap dropped
// and the keys the pipeline does not read (the cell used to drop both silently).
TEST(MimicEvaluate, ACellsLogSaysWhatItsOverridesDroppedAndWhatIsIgnored) {
  const fs::path dir = scratch("evaluate_notices");
  const fs::path file = write_experiment(dir, R"(
[experiment]
set = ["output.plots = false", "output.save_model = false", "data.path = \"x.csv\""]
[[method]]
name = "dmp"
set = ["encoder.plugin = \"dmp\"", "controller.gain = \"fixed\"", "controller.kp = 156.25"]
[[sweep]]
key = "data.seed"
values = [1]
)");
  const fs::path out = dir / "out";
  const Result r = host("evaluate " + file.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string log = slurp(out / "logs" / "0000.log");
  EXPECT_NE(log.find("encoder.plugin=\"dmp\": dropped hmm's keys (num_states)"), std::string::npos)
      << log;
  EXPECT_NE(log.find("[warning] --set data.path: [data] path is ignored with source = \"vite\""),
            std::string::npos)
      << log;
  fs::remove_all(dir);
}

// A Ctrl-C at the terminal signals its foreground process group, the sweep and its cells, and
// the sweep passes it on to its cells too (for a Ctrl-C that reached it alone). A cell takes
// that copy for the same Ctrl-C and stops cleanly ("mimic: stopped: ...", no half-written run
// folder left); it used to take it for a second one and stop at once, leaving its
// .NNNN.incomplete-* folder, whenever the copy came before it had stopped (a race: this test
// passes either way when the cells stop first; Cancellation.* decides).
TEST(MimicEvaluate, ACtrlCAtTheTerminalStopsEveryRunningCellCleanly) {
  const fs::path dir = scratch("evaluate_ctrl_c");
  const fs::path file = write_experiment(dir, R"(
[experiment]
set = ["output.plots = false", "output.save_model = false", "reproduction.demo_durations = 2000"]
[[method]]
name = "hmm"
set = ["encoder.plugin = \"hmm\""]
[[sweep]]
key = "data.seed"
values = [1, 2, 3]
)");
  const fs::path out = dir / "out";
  std::vector<std::string> words = {MIMIC_HOST_BINARY, "evaluate",  file.string(), "--jobs", "2",
                                    "--out",           out.string()};
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, (dir / "sweep.log").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&io, 1, 2);
  posix_spawnattr_t group;  // the sweep leads a group, as a shell's foreground job does
  posix_spawnattr_init(&group);
  posix_spawnattr_setflags(&group, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&group, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &io, &group, argv.data(), environ), 0);
  posix_spawnattr_destroy(&group);
  posix_spawn_file_actions_destroy(&io);
  // Wait until both running cells are in their reproductions (at most 60 s).
  auto reproducing = [&](const char* cell) {
    return slurp(out / "logs" / cell).find("reproduction:") != std::string::npos;
  };
  for (int i = 0; i < 600 && !(reproducing("0000.log") && reproducing("0001.log")); ++i)
    usleep(100000);
  ASSERT_TRUE(reproducing("0000.log") && reproducing("0001.log")) << slurp(dir / "sweep.log");
  kill(-pid, SIGINT);  // the terminal's Ctrl-C: the whole foreground group
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << slurp(dir / "sweep.log");
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(dir / "sweep.log");
  for (const char* cell : {"0000.log", "0001.log"})
    EXPECT_NE(slurp(out / "logs" / cell).find("mimic: stopped: "), std::string::npos)
        << cell << ":\n"
        << slurp(out / "logs" / cell);
  for (const auto& e : fs::directory_iterator(out / "cells"))
    EXPECT_EQ(e.path().filename().string().find(".incomplete-"), std::string::npos) << e.path();
  EXPECT_FALSE(fs::exists(out / "rows" / "0000.csv"));  // an interrupted cell runs again
  fs::remove_all(dir);
}

// A swept name each method maps onto its own key (K: hmm's states, dmp's kernels), and one
// dataset per file of a glob, named by its stem, its path given to the cell.
TEST(MimicEvaluate, NamedSweepsMapOntoEachMethodsKeyAndFileGlobsGiveOneDatasetPerFile) {
  const fs::path dir = scratch("evaluate_named");
  const fs::path source = dir / "source";
  ASSERT_EQ(host("run -q --set output.plots=false --out " + source.string()).code, 0);
  fs::create_directories(dir / "data");
  for (const char* name : {"first.csv", "second.csv", "skipped.csv"})
    fs::copy_file(source / "demos.csv", dir / "data" / name);
  const fs::path file = write_experiment(dir, R"(
[experiment]
name = "named"
set = ["output.plots = false", "output.save_model = false", "data.source = \"csv\""]
[[method]]
name = "hmm"
set = ["encoder.plugin = \"hmm\""]
keys = { K = "encoder.num_states" }
[[method]]
name = "dmp"
set = ["encoder.plugin = \"dmp\"", "controller.gain = \"fixed\"", "controller.kp = 156.25"]
keys = { K = "encoder.num_basis" }
[[method]]
name = "lwr"
set = ["encoder.plugin = \"lwr\""]
keys = { K = "" }
[[dataset]]
files = "data/*.csv"
exclude = ["skip*"]
[[sweep]]
key = "K"
values = [2, 5]
)");
  const Result list = host("evaluate " + file.string() + " --list");
  ASSERT_EQ(list.code, 0) << list.output;
  EXPECT_NE(list.output.find("hmm on first, K = 2"), std::string::npos) << list.output;
  EXPECT_NE(list.output.find("dmp on second, K = 5"), std::string::npos) << list.output;
  EXPECT_EQ(list.output.find("skipped"), std::string::npos) << list.output;
  const fs::path out = dir / "out";
  // Cells 1 (hmm on first, K = 5), 7 (dmp on second, K = 5) and 9 (lwr on first, K = 5).
  for (const int cell : {1, 7, 9})
    ASSERT_EQ(host("evaluate " + file.string() + " --out " + out.string() + " --cell " +
                   std::to_string(cell))
                  .code,
              0)
        << cell;
  const std::string hmm = slurp(out / "cells" / "0001" / "pipeline.toml");
  EXPECT_NE(hmm.find("num_states = 5"), std::string::npos) << hmm;
  EXPECT_NE(hmm.find((dir / "data" / "first.csv").lexically_normal().string()), std::string::npos)
      << hmm;
  const std::string dmp = slurp(out / "cells" / "0007" / "pipeline.toml");
  EXPECT_NE(dmp.find("num_basis = 5"), std::string::npos) << dmp;
  EXPECT_NE(dmp.find("second.csv"), std::string::npos) << dmp;
  EXPECT_TRUE(fs::exists(out / "cells" / "0009" / "metrics.json"));  // lwr: K does not apply
  fs::remove_all(dir);
}

// The shipped experiments (the paper's studies, the real-data benchmarks) read and list their
// cells: 150, 195 and 105 for Figs. 4-6; the benchmarks one dataset per file of ../shared/data
// (skipped without it), five methods each.
TEST(MimicEvaluate, TheShippedExperimentsListTheirCells) {
  const fs::path dir = fs::path(MIMIC_SOURCE_DIR) / "configs" / "experiments";
  const std::pair<const char*, int> studies[] = {
      {"fig4_states", 150}, {"fig5_dims", 195}, {"fig6_perturbation", 105}};
  for (const auto& [name, cells] : studies) {
    const Result r = host("evaluate " + (dir / (std::string(name) + ".toml")).string() + " --list");
    ASSERT_EQ(r.code, 0) << name << "\n" << r.output;
    EXPECT_NE(r.output.find(std::to_string(cells - 1) + "  "), std::string::npos) << name;
    EXPECT_EQ(r.output.find(std::to_string(cells) + "  "), std::string::npos) << name;
  }
  const fs::path shared = mimic::test::shared_data_dir();
  if (shared.empty())
    GTEST_SKIP() << "../shared/data not found: lasa.toml and letters.toml not listed";
  for (const char* name : {"lasa", "letters"}) {
    const std::string folder = std::string(name) == "lasa" ? "lasa" : "letters";
    int files = 0;
    for (const auto& f : fs::directory_iterator(shared / folder))
      files +=
          f.path().extension() == ".mat" && f.path().stem().string().rfind("Multi_Models", 0) != 0
              ? 1
              : 0;
    const Result r = host("evaluate " + (dir / (std::string(name) + ".toml")).string() + " --list");
    ASSERT_EQ(r.code, 0) << name << "\n" << r.output;
    int lines = 0;
    std::istringstream out(r.output);
    std::string line;
    while (std::getline(out, line)) lines += line.find(" on ") != std::string::npos ? 1 : 0;
    EXPECT_EQ(lines, 5 * files) << name << "\n" << r.output;
  }
}

TEST(MimicEvaluate, BadExperimentFilesAreRefusedNamingTheFileTheTableAndTheKey) {
  const fs::path dir = scratch("evaluate_bad");
  const struct {
    const char* text;
    const char* expected;
  } cases[] = {
      {"[experiment]\nname = \"x\"\n", "no [[method]]"},
      {"[[method]]\nname = \"a\"\nsett = []\n", "[[method]] 1 key 'sett': unknown key"},
      {"[[method]]\nname = \"a\"\n[[method]]\nname = \"a\"\n", "'a' repeats"},
      {"[[method]]\nname = \"a\"\nset = [\"noequals\"]\n", "is not section.key=value"},
      {"[[method]]\nname = \"a\"\n[[sweep]]\nkey = \"encoder.k\"\nvalues = []\n",
       "[[sweep]] 1 key 'values'"},
      {"[[method]]\nname = \"a\"\n[[sweep]]\nkey = \"k\"\nvalues = [1]\n",
       "[[method]] 'a' does not map the swept name 'k'"},
      {"[[method]]\nname = \"a\"\n[[sweep]]\nkey = \"k = 1\"\nvalues = [1]\n",
       "is not section.key"},
      {"[[method]]\nname = \"a\"\nkeys = { K = \"encoder.num_states\" }\n",
       "'K' is not the key of a [[sweep]]"},
      {"[[method]]\nname = \"a\"\nkeys = { K = \"nodot\" }\n", "expected \"section.key\""},
      {"[[method]]\nname = \"a\"\n[[dataset]]\nfiles = \"nothing/*.mat\"\n", "no file matches"},
      {"[[method]]\nname = \"a\"\n[[dataset]]\nname = \"d\"\nexclude = [\"x\"]\n",
       "applies with files"},
      {"[[method]]\nname = \"a\"\n[experiment]\npipeline = \"nowhere.toml\"\n", "no pipeline file"},
      {"[[method]]\nname = \"a\"\n[[sweep]]\nkey = \"a.b\"\nvalues = [1]\n[[sweep]]\nkey = "
       "\"a.c\"\nvalues = [1]\n[[sweep]]\nkey = \"a.d\"\nvalues = [1]\n",
       "(at most 2)"},
      {"[[method]\nname = 1\n", "invalid TOML"},
      {"[[method]]\nname = \"a\"\n[[sweep]]\nkey = \"a.b\"\nvalues = [2, 2]\n", "'2' repeats"},
      {"[experiment]\nname = \"../up\"\n[[method]]\nname = \"a\"\n", "is not a folder name"},
      {"[[method]]\nname = \"a\\nb\"\n", "holds a line break or control character"},
      {"[[method]]\nname = \"a\"\n[[sweep]]\nkey = \"a.b\"\nvalues = [\"x\\ny\"]\n",
       "[[sweep]] 1 key 'values'"},
  };
  for (const auto& c : cases) {
    const fs::path file = write_experiment(dir, c.text);
    const Result r = host("evaluate " + file.string() + " --list");
    EXPECT_EQ(r.code, 1) << c.text << "\n" << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.expected << "\n" << r.output;
  }
  const Result missing = host("evaluate " + (dir / "none.toml").string());
  EXPECT_EQ(missing.code, 1) << missing.output;
  EXPECT_NE(missing.output.find("none.toml"), std::string::npos) << missing.output;
  const Result cell = host("evaluate " + write_experiment(dir, kTiny).string() + " --cell 9");
  EXPECT_EQ(cell.code, 1) << cell.output;
  EXPECT_NE(cell.output.find("no cell 9 (it has 4, 0 to 3)"), std::string::npos) << cell.output;
  fs::remove_all(dir);
}
