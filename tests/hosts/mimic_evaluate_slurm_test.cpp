// End-to-end: `mimic evaluate --slurm` on a one-node Slurm cluster started on this machine
// (issue 11): the job array's merged rows equal a local run's.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "evaluate_support.hpp"
#include "host_support.hpp"

using namespace mimic::test;

namespace {

/// Whether `name` is an executable on PATH.
bool on_path(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

/// A one-node Slurm cluster on this machine (issue 11's test): munged with a fresh key,
/// slurmctld and slurmd from a generated slurm.conf, all in a private folder on ports of their
/// own, stopped and removed when it goes. `reason` says why it did not start (empty: it runs).
class OneNodeSlurm {
 public:
  explicit OneNodeSlurm(const fs::path& dir) : dir_(dir) {
    if (geteuid() != 0) {
      reason_ = "not root (slurmd runs the test's jobs as root)";
      return;
    }
    for (const char* tool :
         {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo", "squeue", "scancel"})
      if (!on_path(tool)) {
        reason_ = std::string(tool) + " not found (Debian: slurmctld slurmd slurm-client munge)";
        return;
      }
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "state");
    fs::create_directories(dir_ / "spool");
    fs::permissions(dir_, fs::perms::owner_all | fs::perms::group_exec | fs::perms::others_exec);
    char host[256] = {0};
    gethostname(host, sizeof host - 1);
    const std::string node = std::string(host).substr(0, std::string(host).find('.'));
    const int port = 20000 + static_cast<int>(getpid() % 20000) / 2 * 2;  // and port + 1
    const std::string d = dir_.string();
    std::ofstream(dir_ / "slurm.conf")
        << "ClusterName=mimictest\nSlurmctldHost=" << node << "(127.0.0.1)\nSlurmctldPort=" << port
        << "\nSlurmdPort=" << port + 1
        << "\nAuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << d
        << "/munge.sock\nSlurmUser=root\nSlurmdUser=root\nStateSaveLocation=" << d
        << "/state\nSlurmdSpoolDir=" << d << "/spool\nSlurmctldPidFile=" << d
        << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\nSlurmctldLogFile=" << d
        << "/slurmctld.log\nSlurmdLogFile=" << d
        << "/slurmd.log\nProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\n"
           "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\nMpiDefault=none\n"
           "ReturnToService=2\nJobAcctGatherType=jobacct_gather/none\n"
           "AccountingStorageType=accounting_storage/none\nSchedulerType=sched/builtin\n"
           "NodeName="
        << node << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
        << "PartitionName=mimic Nodes=ALL Default=YES MaxTime=INFINITE State=UP\n";
    conf_ = (dir_ / "slurm.conf").string();
    setenv("SLURM_CONF", conf_.c_str(), 1);
    const std::string munge = "mungekey -c -k " + d + "/munge.key -b 1024 && chmod 400 " + d +
                              "/munge.key && munged -f --key-file=" + d +
                              "/munge.key --socket=" + d + "/munge.sock --pid-file=" + d +
                              "/munged.pid --log-file=" + d + "/munged.log --seed-file=" + d +
                              "/munged.seed";
    if (std::system(munge.c_str()) != 0) {
      reason_ = "munged did not start (" + d + "/munged.log)";
      return;
    }
    started_ = true;
    if (std::system(("slurmctld && slurmd 2>" + d + "/start.err").c_str()) != 0) {
      reason_ = "slurmctld or slurmd did not start (" + d + "/start.err, *.log)";
      return;
    }
    for (int i = 0; i < 60 && !idle(); ++i) usleep(500000);
    if (!idle()) reason_ = "the node did not become idle within 30 s (" + d + "/slurmd.log)";
  }
  ~OneNodeSlurm() {
    if (started_) {
      (void)std::system("scancel --user=root >/dev/null 2>&1");
      for (const char* pid : {"slurmd.pid", "slurmctld.pid", "munged.pid"}) {
        std::ifstream in(dir_ / pid);
        long p = 0;
        if (!(in >> p) || p <= 1) continue;
        kill(static_cast<pid_t>(p), SIGTERM);
        for (int i = 0; i < 100 && kill(static_cast<pid_t>(p), 0) == 0; ++i) usleep(100000);
      }
    }
    unsetenv("SLURM_CONF");
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  const std::string& reason() const { return reason_; }

 private:
  bool idle() const { return host_output("sinfo -h -o %t").find("idle") != std::string::npos; }
  static std::string host_output(const std::string& command) {
    std::string out;
    if (FILE* p = popen((command + " 2>/dev/null").c_str(), "r")) {
      char buffer[256];
      while (std::fgets(buffer, sizeof buffer, p)) out += buffer;
      pclose(p);
    }
    return out;
  }
  fs::path dir_;
  std::string conf_, reason_;
  bool started_ = false;
};

}  // namespace

// Issue 11: a sweep runs unchanged on a Slurm cluster. `--slurm` writes the job array (one cell
// per task) and the merge job; `--submit` submits both to a real one-node cluster started here,
// and the merged rows equal a local run's. Skipped, saying why, where Slurm cannot start.
TEST(MimicEvaluate, ASweepRunsAsASlurmJobArrayAndItsMergedRowsEqualALocalRun) {
  const fs::path dir = scratch("evaluate_slurm");
  const fs::path file = write_experiment(dir, kTiny), local = dir / "local", out = dir / "slurm";
  // The scripts alone, without a cluster.
  const Result written =
      host("evaluate " + file.string() + " --slurm --sbatch=--time=10 --out " + out.string());
  ASSERT_EQ(written.code, 0) << written.output;
  // The hint to submit keeps the #SBATCH options given.
  EXPECT_NE(written.output.find("--slurm '--sbatch=--time=10' --submit"), std::string::npos)
      << written.output;
  const std::string cells = slurp(out / "slurm" / "cells.sbatch");
  EXPECT_NE(cells.find("#SBATCH --array=0-3\n"), std::string::npos) << cells;
  EXPECT_NE(cells.find("#SBATCH --time=10\n"), std::string::npos) << cells;
  EXPECT_NE(cells.find("' --cell \"$cell\""), std::string::npos) << cells;
  EXPECT_NE(slurp(out / "slurm" / "merge.sbatch").find("' --merge"), std::string::npos);

  auto cluster = std::make_unique<OneNodeSlurm>(dir / "cluster");
  if (!cluster->reason().empty()) {
    const std::string why = cluster->reason();
    cluster.reset();
    fs::remove_all(dir);
    GTEST_SKIP() << "no Slurm cluster: " << why;
  }
  ASSERT_EQ(host("evaluate " + file.string() + " --jobs 2 --out " + local.string()).code, 0);
  const Result submitted =
      host("evaluate " + file.string() + " --slurm --submit --out " + out.string());
  ASSERT_EQ(submitted.code, 0) << submitted.output;
  EXPECT_NE(submitted.output.find("submitted: the cells as job"), std::string::npos)
      << submitted.output;
  // The merge job writes results.csv once every task has ended.
  for (int i = 0; i < 360 && !fs::exists(out / "results.csv"); ++i) usleep(500000);
  ASSERT_TRUE(fs::exists(out / "results.csv")) << "the merge job did not run within 3 minutes";
  usleep(500000);  // the merge writes the summary and figures after results.csv
  const auto on_cluster = read_results(out / "results.csv");
  const auto here = read_results(local / "results.csv");
  ASSERT_EQ(on_cluster.size(), here.size());
  ASSERT_EQ(on_cluster.size(), 16u);
  for (std::size_t i = 0; i < here.size(); ++i)
    EXPECT_EQ(without_times(on_cluster[i]), without_times(here[i])) << "row " << i;
  // Resubmitting a finished sweep submits nothing.
  const Result again =
      host("evaluate " + file.string() + " --slurm --submit --out " + out.string());
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("nothing to submit"), std::string::npos) << again.output;
  cluster.reset();  // the daemons stopped before their folder goes
  fs::remove_all(dir);
}
