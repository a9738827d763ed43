// Pipelines: every shipped file resolves; bad files give file:line:col messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/error.hpp"
#include "core/runtime/data_source.hpp"
#include "core/runtime/pipeline.hpp"
#include "plugins.hpp"

namespace fs = std::filesystem;
using mimic::Error;

namespace {

mimic::Pipeline resolve_text(const std::string& text,
                             const std::vector<std::string>& overrides = {}) {
  toml::table doc = mimic::parse_pipeline_text(text, "test.toml");
  for (const auto& o : overrides) mimic::apply_override(doc, o);
  return mimic::resolve_pipeline(doc, "test.toml", {}, "test", mimic::test::build_registry());
}

std::string pipeline_error(const std::string& text,
                           const std::vector<std::string>& overrides = {}) {
  try {
    resolve_text(text, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kHostOnly = "name = \"x\"\n[controller]\nplugin = \"adaptive_pd\"\n";

}  // namespace

TEST(Pipeline, EveryShippedPipelineParsesAndResolves) {
  const fs::path dir = fs::path(MIMIC_SOURCE_DIR) / "configs" / "pipelines";
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const toml::table doc = mimic::read_pipeline_file(entry.path());
    const auto p =
        mimic::resolve_pipeline(doc, entry.path().string(), dir, entry.path().stem().string(),
                                mimic::test::build_registry());
    EXPECT_FALSE(p.name.empty());
    // The resolved pipeline is itself a valid pipeline that resolves to the same text.
    const auto again = mimic::resolve_pipeline(mimic::parse_pipeline_text(p.to_toml(), "resolved"),
                                               "resolved", dir, "x", mimic::test::build_registry());
    EXPECT_EQ(again.to_toml(), p.to_toml());
    ++count;
  }
  EXPECT_GE(count, 1);
}

TEST(Pipeline, MalformedTomlNamesFileLineAndColumn) {
  try {
    mimic::parse_pipeline_text("[data]\nsource = \"vite\"\ndims = = 3\n", "bad.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("bad.toml:3:", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("invalid TOML"), std::string::npos) << e.what();
  }
}

TEST(Pipeline, MissingFileIsAnErrorNamingIt) {
  try {
    mimic::read_pipeline_file("/nonexistent/pipeline.toml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/pipeline.toml"), std::string::npos);
  }
}

TEST(Pipeline, UnknownKeyNamesFileLineSectionAndKey) {
  const std::string m =
      pipeline_error(std::string(kHostOnly) + "[data]\nsource = \"vite\"\nsorce = 2\n");
  EXPECT_NE(m.find("test.toml:6:1: [data] sorce: unknown key"), std::string::npos) << m;
}

TEST(Pipeline, UnknownKeyInAPluginSectionIsCheckedAgainstThePluginSchema) {
  const std::string m =
      pipeline_error("[controller]\nplugin = \"adaptive_pd\"\nkp_maximum = 3.0\n");
  EXPECT_NE(m.find("test.toml:3:1: [controller] kp_maximum: unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("kp_max"), std::string::npos) << m;  // lists the known keys
}

TEST(Pipeline, WrongTypeNamesTheExpectedType) {
  const std::string m =
      pipeline_error("[controller]\nplugin = \"adaptive_pd\"\nkp_max = \"high\"\n");
  EXPECT_NE(m.find("test.toml:3:1: [controller] kp_max: \"high\" is not one of: auto"),
            std::string::npos)
      << m;
}

TEST(Pipeline, OutOfRangeAndBadChoiceAreErrors) {
  EXPECT_NE(pipeline_error("[controller]\nplugin = \"adaptive_pd\"\nkp_max = -1\n")
                .find("below the minimum"),
            std::string::npos);
  EXPECT_NE(
      pipeline_error("[data]\nsource = \"wav\"\n").find("is not one of: vite, csv, lasa, letters"),
      std::string::npos);
}

TEST(Pipeline, UnknownSectionIsAnError) {
  EXPECT_NE(pipeline_error("[encodr]\nplugin = \"hmm\"\n").find("unknown section [encodr]"),
            std::string::npos);
}

TEST(Pipeline, UnknownPluginIsAnErrorNamingTheAvailableOnes) {
  const std::string m = pipeline_error("[controller]\nplugin = \"pid\"\n");
  EXPECT_NE(m.find("no controller plugin 'pid'"), std::string::npos) << m;
}

TEST(Pipeline, SetOverridesAnyKeyAndIsNamedInErrors) {
  const auto p =
      resolve_text(kHostOnly, {"controller.kp_max=150", "data.dims=5", "data.source=csv"});
  EXPECT_DOUBLE_EQ(*p.controller["kp_max"].value<double>(), 150.0);
  EXPECT_EQ(p.data.dims, 5);
  EXPECT_EQ(p.data.source,
            mimic::DataSettings::Source::csv);  // unquoted strings are taken as strings
  const std::string m = pipeline_error(kHostOnly, {"data.dimz=5"});
  EXPECT_NE(m.find("--set data.dimz: [data] dimz: unknown key"), std::string::npos) << m;
  EXPECT_THROW(resolve_text(kHostOnly, {"nonsense"}), Error);
}

TEST(Pipeline, DefaultsAreFilledIn) {
  const auto p = resolve_text(kHostOnly);
  EXPECT_EQ(p.data.source, mimic::DataSettings::Source::vite);
  EXPECT_FALSE(p.reproduction.steps.has_value());   // "demos"
  EXPECT_FALSE(p.reproduction.starts.has_value());  // "demos"
  EXPECT_TRUE(p.output.plots);
  EXPECT_EQ(*p.controller["kp_max"].value<std::string>(), "auto");
  EXPECT_EQ(p.robot_plugin, "point_mass");
  EXPECT_EQ(p.name, "x");
}

// The pipeline's name is one folder under runs/, never a way out of it; a pipeline "file" that
// is a directory or a device is refused instead of read as empty (or for ever).
TEST(Pipeline, ANameWithAPathAndAPipelineThatIsNotAFileAreRefused) {
  for (const char* name : {"../up", "/tmp/abs", "a/b", "..", "."}) {
    const std::string m = pipeline_error(std::string("name = \"") + name + "\"\n");
    EXPECT_NE(m.find("expected a plain name (no '/', not '.' or '..')"), std::string::npos)
        << name << ": " << m;
  }
  EXPECT_EQ(pipeline_error("name = \"fig-2_extended\"\n"), "");
  for (const char* path : {"/tmp", "/dev/zero"}) {
    try {
      mimic::read_pipeline_file(path);
      FAIL() << path;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string(path) + ": not a pipeline file"),
                std::string::npos)
          << e.what();
    }
  }
}

// Issue 14: a pipeline file puts its run folder under the working directory only; elsewhere is
// for --out on the command line.
TEST(Pipeline, AnOutputDirOutsideTheWorkingDirectoryIsRefused) {
  for (const char* dir : {"../../x", "/tmp/x", "runs/../../x"}) {
    const std::string m = pipeline_error(std::string("[output]\ndir = \"") + dir + "\"\n");
    EXPECT_NE(m.find("[output] dir = \"" + std::string(dir) +
                     "\": expected a relative path "
                     "without '..'"),
              std::string::npos)
        << dir << ": " << m;
    EXPECT_NE(m.find("--out"), std::string::npos) << m;
  }
  EXPECT_EQ(pipeline_error("[output]\ndir = \"runs/mine/today\"\n"), "");
}

// Integers beyond what a double holds exactly (2^63 - 1) are compared as integers: above a
// maximum, never "below the minimum".
TEST(Pipeline, HugeIntegersAreComparedExactly) {
  const std::string m = pipeline_error(kHostOnly, {"encoder.num_states=9223372036854775807"});
  EXPECT_NE(m.find("num_states: 9223372036854775807 is above the maximum"), std::string::npos) << m;
  EXPECT_EQ(pipeline_error(kHostOnly, {"encoder.seed=9223372036854775807"}), "");
  EXPECT_NE(
      pipeline_error(kHostOnly, {"encoder.seed=-9223372036854775808"}).find("below the minimum"),
      std::string::npos);
}

// [data] space and frame (data in robot terms) are checked where they cannot apply.
TEST(Pipeline, DataSpaceIsCheckedAgainstTheSourceAndFrame) {
  const std::string base =
      "[data]\nsource = \"vite\"\ndims = 2\n[encoder]\nplugin = \"hmm\"\n"
      "[controller]\nplugin = \"velocity\"\n[robot]\nplugin = \"point_mass\"\n";
  EXPECT_NE(pipeline_error(base, {"data.space=\"task\""}).find("dims must be 3, not 2"),
            std::string::npos);
  EXPECT_NE(
      pipeline_error(base, {"data.frame=\"r_hand\""}).find("frame applies to space = \"task\""),
      std::string::npos);
  EXPECT_NE(
      pipeline_error(base, {"data.source=\"lasa\"", "data.path=\"x.mat\"", "data.space=\"joint\""})
          .find("plain 2-D handwriting"),
      std::string::npos);
  EXPECT_NE(pipeline_error(base, {"data.space=\"hand\""}).find("plain"), std::string::npos);
  EXPECT_EQ(pipeline_error(base, {"data.space=\"joint\""}), "");
}

// [data] lower/upper map the VITE unit box onto a box (a robot's joint ranges, or the space its
// hand reaches): positions x -> lower + (upper - lower) x, velocities scaled alike.
TEST(Pipeline, ViteDataAreMappedOntoTheGivenBox) {
  const std::string base =
      "[data]\nsource = \"vite\"\ndims = 2\nseed = 3\n[encoder]\nplugin = \"hmm\"\n"
      "[controller]\nplugin = \"velocity\"\n[robot]\nplugin = \"point_mass\"\n";
  const auto unit = mimic::load_demonstrations(resolve_text(base));
  const auto boxed = mimic::load_demonstrations(
      resolve_text(base, {"data.lower=[1.0, -2.0]", "data.upper=[3.0, -1.5]"}));
  ASSERT_EQ(unit.size(), boxed.size());
  const Eigen::Vector2d lower(1.0, -2.0), scale(2.0, 0.5);
  for (std::size_t m = 0; m < unit.size(); ++m) {
    const auto& u = unit.demos[m];
    const auto& b = boxed.demos[m];
    EXPECT_LT(((scale.asDiagonal() * u.position).colwise() + lower - b.position).norm(), 1e-12);
    EXPECT_LT((scale.asDiagonal() * u.velocity - b.velocity).norm(), 1e-12);
  }
  EXPECT_NE(pipeline_error(base, {"data.lower=[1.0]", "data.upper=[3.0]"}).find("dims = 2"),
            std::string::npos);
  EXPECT_NE(pipeline_error(base, {"data.lower=[1.0, 0.0]"}).find("upper"), std::string::npos);
  EXPECT_NE(pipeline_error(base, {"data.lower=[1.0, 0.0]", "data.upper=[0.5, 1.0]"}).find("below"),
            std::string::npos);
}

// Issue 14: a pipeline, or a --set override, nested deep enough to overflow toml++'s stack is
// refused before parsing, naming the file (or the override) and the line.
TEST(Pipeline, DeeplyNestedTomlIsRefusedBeforeParsing) {
  std::string deep = "a";
  for (int i = 0; i < 40000; ++i) deep += ".a";
  EXPECT_NE(pipeline_error(std::string(kHostOnly) + deep + " = 1\n")
                .find("test.toml:4: TOML nests deeper than 64 levels"),
            std::string::npos);
  EXPECT_NE(pipeline_error(kHostOnly, {"controller.kp_max=" + std::string(10000, '[')})
                .find("--set controller.kp_max:1: TOML nests deeper"),
            std::string::npos);
  EXPECT_NE(pipeline_error(kHostOnly, {deep + "=1"}).find("a key path of more than 64 parts"),
            std::string::npos);
}

// Issue 14: /dev/zero as a pipeline file was read until memory ran out.
TEST(Pipeline, ADeviceIsNotReadAsAPipeline) {
  try {
    mimic::read_pipeline_file("/dev/zero");
    ADD_FAILURE() << "/dev/zero was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/zero: not a"), std::string::npos) << e.what();
  }
}

// Found by fuzz_pipeline: a --set value that is not TOML and that toml++ cannot write back as a
// string either (a line end and three quotes: it writes a multi-line literal string, which the
// quotes end early) let toml++'s exception out of the quoting fallback. Now one error naming
// the key.
TEST(Pipeline, ASetValueTomlCannotHoldIsAnErrorNamingTheKey) {
  toml::table doc;
  try {
    mimic::apply_override(doc, "encoder.kp=x\n'''y");
    FAIL() << "the value was accepted";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "--set encoder.kp: the value is neither TOML nor a string toml++ can quote"),
              std::string::npos)
        << e.what();
  }
}

// A loaded model keeps its own learning: the learning options given with it (max_iterations,
// init, num_states, tolerance) are said to be ignored, in one line naming where each was given
// (the file's in their order, then the overrides by name), and the resolved pipeline leaves
// every learning option out; one read at both stages (max_state_expansion, here an integer
// beyond a double's exact range) is said to apply to the reproduction only. An option at its
// default (seed, convergence: what a run folder's pipeline.toml holds of every key) is not
// said; the reproduction's options (duration) stay, without a word. Without a model nothing is
// said.
TEST(Pipeline, ALearningOptionGivenWithASavedModelIsSaidToBeIgnored) {
  const std::string text =
      "name = \"x\"\n[encoder]\nplugin = \"hmm\"\nmodel = \"m.json\"\nmax_iterations = 9\n";
  const auto p = resolve_text(
      text, {"encoder.tolerance=0.01", "encoder.num_states=7", "encoder.init = \"kbins\"",
             "encoder.seed=1", "encoder.duration=\"geometric\"",
             "encoder.max_state_expansion=9007199254740993", "encoder.convergence=\"terminal\""});
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_EQ(p.warnings[0],
            "[encoder] max_iterations (test.toml:5:1), init (--set encoder.init), num_states "
            "(--set encoder.num_states), tolerance (--set encoder.tolerance): ignored, read when "
            "learning; the model is loaded from m.json ([encoder] model)");
  EXPECT_EQ(p.warnings[1],
            "[encoder] max_state_expansion (--set encoder.max_state_expansion): applied to the "
            "reproduction only; the model loaded from m.json ([encoder] model) was learned with "
            "its own value");
  EXPECT_GT(p.encoder["max_state_expansion"].value<double>().value_or(0), 9e15);
  for (const char* learning : {"num_states", "bic_range", "max_iterations", "workspace_margin"})
    EXPECT_FALSE(p.encoder.contains(learning)) << learning;
  EXPECT_EQ(p.encoder["duration"].value<std::string>(), "geometric");
  EXPECT_NE(p.to_toml().find("duration = 'geometric'"), std::string::npos) << p.to_toml();

  const auto fitted =
      resolve_text("name = \"x\"\n[encoder]\nplugin = \"hmm\"\n", {"encoder.num_states=7"});
  EXPECT_TRUE(fitted.warnings.empty());
  EXPECT_EQ(fitted.encoder["num_states"].value<int64_t>(), 7);
}

// `--set` takes an assignment as an experiment's set arrays write it, blanks around '='.
TEST(Pipeline, AnOverrideMayHaveBlanksAroundItsEqualsSign) {
  const auto p = resolve_text("name = \"x\"\n[encoder]\nplugin = \"hmm\"\n",
                              {"encoder.num_states = 3", "\tencoder.init =\t\"kbins\" "});
  EXPECT_EQ(p.encoder["num_states"].value<int64_t>(), 3);
  EXPECT_EQ(p.encoder["init"].value<std::string>(), "kbins");
  EXPECT_NE(pipeline_error(kHostOnly, {" = 3"}).find("expected section.key=value"),
            std::string::npos);
}

// A plugin swap with blanks around '=' or a quoted name drops the old plugin's keys as a bare
// one does; naming the same plugin, quoted, drops nothing.
TEST(Pipeline, APluginSwapReadsTheOverrideAsTheAssignmentDoes) {
  for (const char* swap : {"encoder.plugin = dmp", " encoder.plugin=\"dmp\""}) {
    toml::table doc = mimic::parse_pipeline_text(
        "name = \"x\"\n[encoder]\nplugin = \"hmm\"\nnum_states = 5\n", "test.toml");
    const auto notices = mimic::apply_overrides(doc, {swap});
    ASSERT_EQ(notices.size(), 1u) << swap;
    EXPECT_NE(notices[0].find("dropped hmm's keys (num_states)"), std::string::npos) << swap;
    EXPECT_EQ(doc["encoder"]["plugin"].value<std::string>(), "dmp") << swap;
    EXPECT_FALSE(doc["encoder"]["num_states"]) << swap;
  }
  toml::table doc = mimic::parse_pipeline_text(
      "name = \"x\"\n[encoder]\nplugin = \"hmm\"\nnum_states = 5\n", "test.toml");
  EXPECT_TRUE(mimic::apply_overrides(doc, {"encoder.plugin=\"hmm\""}).empty());
  EXPECT_EQ(doc["encoder"]["num_states"].value<int64_t>(), 5);
}
