// The Slurm job array of mimic evaluate: index ranges, chunks below Slurm's MaxArraySize, the
// scripts' lines and quoting (the cluster itself: tests/hosts/mimic_evaluate_test.cpp).
#include "core/runtime/slurm_job.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"

namespace fs = std::filesystem;

namespace {

std::string text_of(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(SlurmJob, IndicesBecomeRangesSortedAndDistinct) {
  EXPECT_EQ(mimic::array_ranges({0, 1, 2, 3, 7, 9, 10, 11, 12}), "0-3,7,9-12");
  EXPECT_EQ(mimic::array_ranges({5, 3, 4, 4, 1}), "1,3-5");
  EXPECT_EQ(mimic::array_ranges({42}), "42");
}

TEST(SlurmJob, ScriptsRunOneCellPerTaskAndTheMergeWithQuotedAbsolutePaths) {
  const fs::path out = fs::temp_directory_path() / "mimic_slurm_job_test" / "it's here";
  fs::remove_all(out.parent_path());
  mimic::Experiment e;
  e.name = "sweep";
  mimic::SlurmSettings s;
  s.mimic = "/opt/mimic/bin/mimic";
  s.experiment = "/data/exp.toml";
  s.out = out;
  s.host_arguments = {"--plugin-dir", "/opt/plugins"};
  s.sbatch_options = {"--partition=short", "--time=00:10:00"};
  const mimic::SlurmJob job = mimic::write_slurm_job(e, s, {3, 0, 1, 2, 7});
  ASSERT_EQ(job.arrays.size(), 1u);
  EXPECT_EQ(job.arrays[0].array, "0-3,7");
  const std::string cells = text_of(job.cells_script);
  for (const char* line : {"#SBATCH --job-name=mimic-sweep\n", "#SBATCH --array=0-3,7\n",
                           "#SBATCH --partition=short\n", "#SBATCH --time=00:10:00\n",
                           "cell=$(( SLURM_ARRAY_TASK_ID + ${MIMIC_CELL_OFFSET:-0} ))\n",
                           "exec '/opt/mimic/bin/mimic' 'evaluate' '/data/exp.toml' '--out' '"})
    EXPECT_NE(cells.find(line), std::string::npos) << line << "\n" << cells;
  // The quote in the folder's name is closed, escaped and reopened for the shell.
  EXPECT_NE(cells.find("it'\\''s here' '--plugin-dir' '/opt/plugins' --cell \"$cell\"\n"),
            std::string::npos)
      << cells;
  EXPECT_NE(cells.find("#SBATCH --output=" + (out / "slurm" / "logs" / "%A_%a.out").string()),
            std::string::npos)
      << cells;
  const std::string merge = text_of(job.merge_script);
  EXPECT_NE(merge.find("#SBATCH --job-name=mimic-sweep-merge\n"), std::string::npos) << merge;
  EXPECT_NE(merge.find("' --merge\n"), std::string::npos) << merge;
  EXPECT_EQ(merge.find("--array"), std::string::npos) << merge;
  fs::remove_all(out.parent_path());
}

TEST(SlurmJob, CellsBeyondMaxArraySizeGoInChunksWithAnOffset) {
  const fs::path out = fs::temp_directory_path() / "mimic_slurm_chunks_test";
  mimic::Experiment e;
  e.name = "big";
  mimic::SlurmSettings s;
  s.mimic = "/bin/mimic";
  s.experiment = "/e.toml";
  s.out = out;
  std::vector<int> todo;
  for (int i = 990; i < 2010; ++i) todo.push_back(i);
  const mimic::SlurmJob job = mimic::write_slurm_job(e, s, todo);
  ASSERT_EQ(job.arrays.size(), 3u);
  EXPECT_EQ(job.arrays[0].offset, 0);
  EXPECT_EQ(job.arrays[0].array, "990-999");
  EXPECT_EQ(job.arrays[1].offset, 1000);
  EXPECT_EQ(job.arrays[1].array, "0-999");
  EXPECT_EQ(job.arrays[2].offset, 2000);
  EXPECT_EQ(job.arrays[2].array, "0-9");
  fs::remove_all(out);
}

TEST(SlurmJob, RefusesNoCellsAndOptionsThatAreNoneOrBreakTheCellMapping) {
  mimic::Experiment e;
  mimic::SlurmSettings s;
  s.out = fs::temp_directory_path() / "mimic_slurm_refused_test";
  EXPECT_THROW(mimic::write_slurm_job(e, s, {}), mimic::Error);
  s.sbatch_options = {"--time=1\n#SBATCH --wrap=rm"};
  EXPECT_THROW(mimic::write_slurm_job(e, s, {0}), mimic::Error);
  // Not an option, or one that would break the mapping from array task to cell.
  for (const std::string bad :
       {"partition=short", "--array=0-3", "-a 0-3", "-a0-3", "--arr=0-3", "--export=NONE",
        "--ntasks 4", "--ntasks\t4", "-n4", "--wrap=rm", "--wra=rm", "--output=x.log", "-o x.log",
        "--error=e.log", "-J name", "--job-name=x", "--cpus-per-task=4", "-c 4",
        "--partition=short # --array=5"}) {
    s.sbatch_options = {bad};
    try {
      mimic::write_slurm_job(e, s, {0});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const mimic::Error& error) {
      EXPECT_NE(std::string(error.what()).find("--sbatch '" + bad + "'"), std::string::npos)
          << error.what();
    }
  }
  // Options that merely look alike are kept.
  e.name = "sweep";
  s.mimic = "/opt/mimic/bin/mimic";
  s.experiment = "/data/exp.toml";
  s.sbatch_options = {"--account=lab",       "-p short",         "--nodes=1", "--exclusive",
                      "--ntasks-per-node=1", "--export-file=env"};
  const mimic::SlurmJob job = mimic::write_slurm_job(e, s, {0});
  for (const auto& o : s.sbatch_options)
    EXPECT_NE(text_of(job.cells_script).find("#SBATCH " + o + "\n"), std::string::npos) << o;
  fs::remove_all(s.out);
}

// An sbatch that fails, or answers without a job id, is an error naming it and what it printed.
TEST(SlurmJob, SubmissionRefusesAnSbatchThatFailsOrPrintsNoJobId) {
  const fs::path dir = fs::temp_directory_path() / "mimic_fake_sbatch_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  mimic::Experiment e;
  e.name = "fake";
  mimic::SlurmSettings s;
  s.mimic = "/bin/mimic";
  s.experiment = "/e.toml";
  s.out = dir / "out";
  const mimic::SlurmJob job = mimic::write_slurm_job(e, s, {0, 1});
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", ((dir / "bin").string() + ":" + path).c_str(), 1);
  const auto fake = [&](const std::string& body) {
    std::ofstream(dir / "bin" / "sbatch") << "#!/bin/sh\n" << body << "\n";
    fs::permissions(dir / "bin" / "sbatch", fs::perms::owner_all);
  };
  const auto error_of = [&] {
    try {
      mimic::submit_slurm_job(job);
    } catch (const mimic::Error& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  fake("echo 'sbatch: error: invalid partition' >&2; exit 1");
  std::string what = error_of();
  EXPECT_NE(what.find("failed (exit 1): sbatch: error: invalid partition"), std::string::npos)
      << what;
  fake("echo 'Submitted batch job 5'");
  what = error_of();
  EXPECT_NE(what.find("printed no job id"), std::string::npos) << what;
  fake("echo '42;cluster'");
  EXPECT_EQ(error_of(), "");  // --parsable's "id;cluster"
  setenv("PATH", path.c_str(), 1);
  fs::remove_all(dir);
}
