// The ranking of mimic evaluate on hand-made attempts: medians per case, lower is better but for
// `reached`, ties share their mean rank, a method without a value is not ranked there.
#include "core/runtime/ranking.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

mimic::AttemptScores scored(const std::string& method, const std::string& dataset, double dtwd,
                            double reached) {
  return {method, "test", dataset, {}, {{"DTWD", dtwd}, {"reached", reached}}};
}

}  // namespace

TEST(Ranking, MediansRankTheMethodsPerCaseAndTheMeanRankOverCases) {
  const fs::path out = fs::temp_directory_path() / "mimic_ranking_test";
  fs::remove_all(out);
  fs::create_directories(out);
  mimic::Experiment e;
  e.name = "ranked";
  e.methods = {{"a", {}, {}}, {"b", {}, {}}, {"c", {}, {}}};
  // Shape 1: a's median DTWD 2 (of 1, 2, 9), b's 5, c's 5 (tied: 2.5 each); c reached most.
  // Shape 2: b 1, a 3; c has no attempt (its cell failed): not ranked there.
  const std::vector<mimic::AttemptScores> attempts = {
      scored("a", "shape 1", 1, 0), scored("a", "shape 1", 2, 0), scored("a", "shape 1", 9, 1),
      scored("b", "shape 1", 5, 0), scored("c", "shape 1", 5, 1), scored("b", "shape 2", 1, 1),
      scored("a", "shape 2", 3, 1)};
  const mimic::RankingFiles files = mimic::write_ranking(e, attempts, out);
  const std::string csv = read_text(files.csv);
  EXPECT_NE(csv.find("test,shape 1,DTWD,a,2,1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("test,shape 1,DTWD,b,5,2.5\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("test,shape 1,DTWD,c,5,2.5\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("test,shape 2,DTWD,b,1,1\n"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("test,shape 2,DTWD,c"), std::string::npos) << csv;
  // reached: higher is better (c's 1 against a's median 0 and b's 0 on shape 1).
  EXPECT_NE(csv.find("test,shape 1,reached,c,1,1\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("test,shape 1,reached,a,0,2.5\n"), std::string::npos) << csv;
  const std::string md = read_text(files.markdown);
  // DTWD: a's ranks 1 and 2 -> 1.5, one first place; b's 2.5 and 1 -> 1.75, one; c's 2.5 over
  // one case. reached: a's 2.5 and 1.5 (shared first on shape 2), b's 2.5 and 1.5, c's 1.
  EXPECT_NE(md.find("| a | 1.5 (1) | 2 (1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 1.75 (1) | 2 (1) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| c | 2.5 (0) | 1 (1) |"), std::string::npos) << md;
  // The per-dataset table marks the best median.
  EXPECT_NE(md.find("| shape 1 | **2** | 5 | 5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| shape 2 | 3 | **1** | - |"), std::string::npos) << md;
  fs::remove_all(out);
}

TEST(Ranking, ASingleMethodIsNotRanked) {
  mimic::Experiment e;
  e.methods = {{"only", {}, {}}};
  const auto files =
      mimic::write_ranking(e, {scored("only", "x", 1, 1)}, fs::temp_directory_path());
  EXPECT_TRUE(files.csv.empty());
  EXPECT_TRUE(files.markdown.empty());
}
