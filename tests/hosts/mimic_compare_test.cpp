// End-to-end: `mimic compare` on real run folders.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "host_support.hpp"

using namespace mimic::test;

// Issue 11: `mimic compare` sets runs side by side: their metrics in a table, their
// trajectories in one figure on common axes, and says when they are not on the same data.
TEST(MimicCompare, RunsSideBySideWithTheirMetricsAndAWarningForOtherData) {
  const fs::path dir = scratch("compare");
  const fs::path hmm = dir / "hmm_run", dmp = dir / "dmp_run", other = dir / "other_seed",
                 out = dir / "out";
  ASSERT_EQ(host("run -q --set output.plots=false --out " + hmm.string()).code, 0);
  ASSERT_EQ(host("run -q --set output.plots=false --set encoder.plugin=dmp --set "
                 "controller.gain=fixed --set controller.kp=156.25 --out " +
                 dmp.string())
                .code,
            0);
  ASSERT_EQ(host("run -q --set output.plots=false --set data.seed=9 --out " + other.string()).code,
            0);
  Result r = host("compare " + hmm.string() + " " + dmp.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::istringstream csv(slurp(out / "comparison.csv"));
  std::string header, first, second, extra;
  std::getline(csv, header);
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_FALSE(std::getline(csv, extra) && !extra.empty());
  EXPECT_EQ(header.rfind("run,encoder,controller,M4,M1 (mean)", 0), 0u) << header;
  EXPECT_EQ(first.rfind("hmm_run,hmm,adaptive_pd,", 0), 0u) << first;
  EXPECT_EQ(second.rfind("dmp_run,dmp,adaptive_pd,", 0), 0u) << second;
  // The CSV holds the run's own mean M1 to the last digit, and the reached and completed counts
  // as numbers; the table shows four digits and "reached/completed".
  const auto m = nlohmann::json::parse(slurp(hmm / "metrics.json"));
  const std::string m1 = m["mean"]["M1"].dump();  // reads back as the same double
  ASSERT_EQ(std::strtod(m1.c_str(), nullptr), m["mean"]["M1"].get<double>());
  char shown_m1[32];
  std::snprintf(shown_m1, sizeof shown_m1, "%.4g", m["mean"]["M1"].get<double>());
  EXPECT_NE(first.find("," + m1 + ","), std::string::npos) << first << " " << m1;
  EXPECT_NE(header.find(",train reached,train completed"), std::string::npos) << header;
  const std::string reached = std::to_string(m["train"]["reached"].get<int>()) + "," +
                              std::to_string(m["train"]["completed"].get<int>());
  EXPECT_NE(first.find("," + reached), std::string::npos) << first;
  const std::string md = slurp(out / "comparison.md");
  EXPECT_NE(md.find(std::string("| ") + shown_m1 + " |"), std::string::npos) << md;
  EXPECT_NE(md.find(" | " + std::to_string(m["train"]["reached"].get<int>()) + "/" +
                    std::to_string(m["train"]["completed"].get<int>()) + " |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("train completed"), std::string::npos) << md;
  EXPECT_EQ(md.find("Not the same demonstrations"), std::string::npos) << md;
  const std::string gp = slurp(out / "comparison.gp");
  EXPECT_NE(gp.find("set multiplot layout 1,2"), std::string::npos) << gp;
  EXPECT_NE(gp.find("set title 'hmm_run: hmm + adaptive_pd, M1 = "), std::string::npos) << gp;
  EXPECT_NE(gp.find("title 'reproductions'"), std::string::npos) << gp;
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) {
    EXPECT_EQ(slurp(out / "comparison.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_NE(slurp(out / "comparison.svg").find("<svg"), std::string::npos);
  }
  // Another dataset: compared, but said.
  r = host("compare " + hmm.string() + " " + other.string() + " --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("not run on the same demonstrations"), std::string::npos) << r.output;
  EXPECT_NE(slurp(out / "comparison.md").find("**Not the same demonstrations**"),
            std::string::npos);
  // Two run folders of one name are told apart by their paths.
  fs::create_directories(dir / "b");
  fs::rename(dmp, dir / "b" / "hmm_run");
  r = host("compare " + hmm.string() + " " + (dir / "b" / "hmm_run").string() + " --out " +
           out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string both = slurp(out / "comparison.csv");
  EXPECT_NE(both.find("\n" + hmm.string() + ",hmm,"), std::string::npos) << both;
  EXPECT_NE(both.find("\n" + (dir / "b" / "hmm_run").string() + ",dmp,"), std::string::npos)
      << both;
  // One folder twice is said; a trailing slash does not change its name.
  r = host("compare " + hmm.string() + " " + hmm.string() + "/ --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("are the same run folder"), std::string::npos) << r.output;
  const std::string twice = slurp(out / "comparison.csv");
  EXPECT_NE(twice.find("\n" + hmm.string() + ",hmm,"), std::string::npos) << twice;
  EXPECT_EQ(twice.find(hmm.string() + "/,"), std::string::npos) << twice;
  // A folder that is not a run is refused by name.
  r = host("compare " + (dir / "nothing").string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find((dir / "nothing").string() + ": not a run folder"), std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

// A run folder whose files do not hold together is refused, naming the file and what is wrong:
// a reproductions.csv cut at a line boundary (fewer rows than its attempts' steps make), one
// with the rows of another run's extra attempt, and a metrics.json whose fields have other
// types than mimic run writes.
TEST(MimicCompare, ACutOrMixedRunFolderIsRefusedNamingTheFile) {
  const fs::path dir = scratch("compare_cut");
  const fs::path run = dir / "run", out = dir / "out";
  ASSERT_EQ(host("run -q --set output.plots=false --out " + run.string()).code, 0);
  const std::string rows = slurp(run / "reproductions.csv"), metrics = slurp(run / "metrics.json");
  const auto write = [](const fs::path& f, const std::string& text) {
    std::ofstream(f, std::ios::binary | std::ios::trunc) << text;
  };
  const auto refused = [&](const std::string& expected) {
    const Result r = host("compare " + run.string() + " --out " + out.string());
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << r.output;
  };
  // Cut after the last complete line of the first half.
  write(run / "reproductions.csv", rows.substr(0, rows.rfind('\n', rows.size() / 2) + 1));
  refused((run / "reproductions.csv").string() + ": attempt ");
  const std::string steps =
      std::to_string(nlohmann::json::parse(metrics)["steps"].get<int64_t>());  // each attempt's
  refused("rows where its " + steps + " steps in metrics.json make " + steps);
  // One attempt more than metrics.json lists.
  std::string extra = rows;
  extra += "5" + rows.substr(rows.rfind('\n', rows.size() - 2) + 2);
  write(run / "reproductions.csv", extra);
  refused("5 attempts, " + (run / "metrics.json").string() + " lists 4");
  write(run / "reproductions.csv", rows);
  // Fields of the wrong type.
  auto m = nlohmann::json::parse(metrics);
  m["mean"] = 3;
  write(run / "metrics.json", m.dump());
  refused((run / "metrics.json").string() + ": mean is not an object");
  m = nlohmann::json::parse(metrics);
  m["attempts"][2]["steps"] = "many";
  write(run / "metrics.json", m.dump());
  refused("attempts[2].steps is not an integer >= 0");
  m = nlohmann::json::parse(metrics);
  m["encoder"] = 7;
  write(run / "metrics.json", m.dump());
  refused("encoder is not a string");
  write(run / "metrics.json", metrics);
  EXPECT_EQ(host("compare " + run.string() + " --out " + out.string()).code, 0);
  fs::remove_all(dir);
}
