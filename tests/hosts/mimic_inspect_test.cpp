// End-to-end: the commands that inspect the installation: `mimic plugins`, `describe`,
// `--version`.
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

TEST(MimicPlugins, ListsTheSpinePluginsAndSurvivesBrokenOnes) {
  const Result r = host(std::string("plugins --plugin-dir ") + MIMIC_FIXTURE_DIR);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* id : {"point_mass", "velocity", "adaptive_pd", "hmm"})
    EXPECT_NE(r.output.find(id), std::string::npos) << id;
  EXPECT_NE(r.output.find("broken:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ABI 99.3"), std::string::npos) << r.output;
}

// Issue 4: the five encoders of Sec. III, each listed once as an encoder.
TEST(MimicPlugins, ListsTheFiveEncoders) {
  const Result r = host("plugins");
  ASSERT_EQ(r.code, 0) << r.output;
  int encoders = 0;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("encoder ", 0) == 0) ++encoders;
  EXPECT_EQ(encoders, 5) << r.output;
  for (const char* id : {" hmm ", " tgmr ", " lwr ", " lwpr ", " dmp "})
    EXPECT_NE(r.output.find(id), std::string::npos) << id;
}

TEST(MimicDescribe, PrintsParametersDefaultsAndMeaning) {
  const Result r = host("describe hmm");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("num_states = 4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("forward variable"), std::string::npos) << r.output;
  EXPECT_EQ(host("describe reproduction").code, 0);
}

// Issue 4: every fig3_<encoder>.toml runs on its own 3-D VITE data and, unchanged, on a 2-D CSV
// file of two demonstrations (from another run), adapting to the data's dimension and count.
TEST(MimicVersion, PrintsTheHostAndAbiVersions) {
  const Result r = host("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("plugin ABI " + std::to_string(MIMIC_ABI_MAJOR) + "." +
                          std::to_string(MIMIC_ABI_MINOR)),
            std::string::npos)
      << r.output;
}

// Checks before work: a start of another dimension than the data's is refused before the fit.
