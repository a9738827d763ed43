// [data] train and test: held-out demonstrations from the same source, never learned from, and
// every way of naming them refused with a message when it cannot be met.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/error.hpp"
#include "core/runtime/data_source.hpp"
#include "core/runtime/pipeline.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;

namespace {

mimic::Pipeline resolve_split(const std::string& text,
                              const std::vector<std::string>& overrides = {}) {
  toml::table doc = mimic::parse_pipeline_text(text, "split.toml");
  for (const auto& o : overrides) mimic::apply_override(doc, o);
  return mimic::resolve_pipeline(doc, "split.toml", {}, "split", mimic::test::build_registry());
}

/// The error of loading the pipeline's demonstrations ("" when none).
std::string split_error(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    mimic::load_demonstration_split(resolve_split(text, overrides));
  } catch (const mimic::Error& e) {
    return e.what();
  }
  return "";
}

const char* kVite =
    "[data]\nsource = \"vite\"\ndims = 2\nseed = 4\n[encoder]\nplugin = \"hmm\"\n"
    "[controller]\nplugin = \"velocity\"\n[robot]\nplugin = \"point_mass\"\n";

std::string lasa_pipeline() {
  const fs::path file = mimic::test::shared_data_dir() / "lasa" / "Angle.mat";
  return "[data]\nsource = \"lasa\"\npath = \"" + file.string() +
         "\"\n[encoder]\nplugin = \"hmm\"\n[controller]\nplugin = \"velocity\"\n[robot]\n"
         "plugin = \"point_mass\"\n";
}

bool same(const mimic::Demonstration& a, const mimic::Demonstration& b) {
  return a.position == b.position && a.velocity == b.velocity && a.t == b.t;
}

}  // namespace

TEST(DemoSplit, ViteHeldOutDemonstrationsFollowTheTrainingOnesWithTheSameSeed) {
  const auto plain = mimic::load_demonstration_split(resolve_split(kVite, {"data.demos=3"}));
  EXPECT_TRUE(plain.test.empty());
  EXPECT_EQ(plain.train_numbers, (std::vector<int>{1, 2, 3}));
  const auto split =
      mimic::load_demonstration_split(resolve_split(kVite, {"data.demos=3", "data.test=2"}));
  ASSERT_EQ(split.train.size(), 3u);
  ASSERT_EQ(split.test.size(), 2u);
  EXPECT_EQ(split.test_numbers, (std::vector<int>{4, 5}));
  // The training demonstrations are those of the run without held-out ones, and the held-out
  // ones are other demonstrations.
  for (std::size_t m = 0; m < 3; ++m) EXPECT_TRUE(same(split.train.demos[m], plain.train.demos[m]));
  for (const auto& held : split.test.demos)
    for (const auto& trained : split.train.demos) EXPECT_FALSE(same(held, trained));
  // train is demos under another name.
  const auto named =
      mimic::load_demonstration_split(resolve_split(kVite, {"data.train=3", "data.test=2"}));
  for (std::size_t m = 0; m < 3; ++m) EXPECT_TRUE(same(named.train.demos[m], split.train.demos[m]));
  EXPECT_NE(split_error(kVite, {"data.test=[4, 5]"}).find("give a number of held-out"),
            std::string::npos);
}

TEST(DemoSplit, NamingBothDemosAndTrainOrAnEmptyTestIsRefused) {
  try {
    resolve_split(kVite, {"data.demos=3", "data.train=3"});
    ADD_FAILURE() << "demos and train both given";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("give one of them"), std::string::npos) << e.what();
  }
  EXPECT_THROW(resolve_split(kVite, {"data.test=[]"}), mimic::Error);
  EXPECT_THROW(resolve_split(kVite, {"data.train=[]"}), mimic::Error);
  EXPECT_THROW(resolve_split(kVite, {"data.demos=[]"}), mimic::Error);
  EXPECT_THROW(resolve_split(kVite, {"data.test=0"}), mimic::Error);
  EXPECT_THROW(resolve_split(kVite, {"data.test=\"some\""}), mimic::Error);
}

TEST(DemoSplit, LasaFilesSplitByNumberAsTheProtocolSays) {
  if (mimic::test::shared_data_dir().empty()) GTEST_SKIP() << "../shared/data not found";
  const std::string base = lasa_pipeline();
  const auto split = mimic::load_demonstration_split(
      resolve_split(base, {"data.train=[1, 2, 3, 4]", "data.test=[5, 6, 7]"}));
  ASSERT_EQ(split.train.size(), 4u);
  ASSERT_EQ(split.test.size(), 3u);
  EXPECT_EQ(split.train_numbers, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(split.test_numbers, (std::vector<int>{5, 6, 7}));
  const auto all = mimic::load_demonstration_split(resolve_split(base));
  ASSERT_EQ(all.train.size(), 7u);
  for (std::size_t m = 0; m < 3; ++m)
    EXPECT_TRUE(same(split.test.demos[m], all.train.demos[m + 4]));
  // test = N: the N after the last training one.
  const auto counted =
      mimic::load_demonstration_split(resolve_split(base, {"data.demos=4", "data.test=3"}));
  EXPECT_EQ(counted.test_numbers, (std::vector<int>{5, 6, 7}));
  for (std::size_t m = 0; m < 3; ++m) EXPECT_TRUE(same(counted.test.demos[m], split.test.demos[m]));
  // demos = "all" and a list: every other demonstration trains.
  const auto rest = mimic::load_demonstration_split(resolve_split(base, {"data.test=[2, 6]"}));
  EXPECT_EQ(rest.train_numbers, (std::vector<int>{1, 3, 4, 5, 7}));
  EXPECT_TRUE(same(rest.test.demos[0], all.train.demos[1]));
  EXPECT_TRUE(same(rest.test.demos[1], all.train.demos[5]));
  // Sub-sampling applies to both.
  const auto halved = mimic::load_demonstration_split(
      resolve_split(base, {"data.demos=4", "data.test=3", "data.subsample=2"}));
  EXPECT_EQ(halved.test.demos[0].length(), (split.test.demos[0].length() + 1) / 2);
}

TEST(DemoSplit, HeldOutSelectionsThatCannotBeMetAreRefusedByName) {
  if (mimic::test::shared_data_dir().empty()) GTEST_SKIP() << "../shared/data not found";
  const std::string base = lasa_pipeline();
  const std::string overlap = split_error(base, {"data.train=[1, 2, 3]", "data.test=[3, 4]"});
  EXPECT_NE(overlap.find("demonstration 3 is also a training one"), std::string::npos) << overlap;
  EXPECT_NE(overlap.find("[data] test"), std::string::npos) << overlap;
  const std::string beyond = split_error(base, {"data.demos=4", "data.test=[9]"});
  EXPECT_NE(beyond.find("demo 9 requested but Angle.mat has 7"), std::string::npos) << beyond;
  EXPECT_NE(beyond.find("[data] test asks for [9]"), std::string::npos) << beyond;
  const std::string after_all = split_error(base, {"data.test=2"});
  EXPECT_NE(after_all.find("demos = \"all\""), std::string::npos) << after_all;
  const std::string none_left = split_error(base, {"data.test=[1, 2, 3, 4, 5, 6, 7]"});
  EXPECT_NE(none_left.find("none is left to learn from"), std::string::npos) << none_left;
  const std::string beyond_all = split_error(base, {"data.test=[8]"});
  EXPECT_NE(beyond_all.find("held-out demonstration 8"), std::string::npos) << beyond_all;
}
