// A parameter table is the one declaration of a set of parameters: the schema it gives must
// say what the reader does (defaults, bounds, choices), survive the trip through TOML that a
// plugin's params_toml makes, and refuse what it does not accept with the key's name.
#include "core/params/param_table.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace {

using mimic::Error;
using mimic::ParamSchema;
using mimic::ParamTable;

enum class Mode { slow, fast };

struct Group {
  double lo{}, hi{};
};

struct Settings {
  int count{};
  uint64_t seed{};
  double rate{};
  std::optional<double> scale;  // "auto" = empty
  int states{};                 // "bic" = 0
  bool verbose{};
  std::string label;
  Mode mode{};
  std::vector<double> corner;
  Group group;
};

ParamTable<Group> group_table() {
  ParamTable<Group> g;
  g.number("lo", &Group::lo, 0.0).doc("lower");
  g.number("hi", &Group::hi, 1.0).doc("upper");
  g.check([](const Group& x, const std::string& section) {
    if (!(x.lo < x.hi)) throw Error(section + ".lo must be below " + section + ".hi");
  });
  return g;
}

const ParamTable<Settings>& table() {
  static const ParamTable<Settings> t = [] {
    ParamTable<Settings> t;
    t.number("count", &Settings::count, 3).min(1).max(10).doc("How many");
    t.number("seed", &Settings::seed, 7).min(0).doc("Seed");
    t.number("rate", &Settings::rate, 0.5).above(0).learning_and_reproduction().doc("A rate, > 0");
    t.number("scale", &Settings::scale, 1.0).min(0).default_keyword("auto").doc("Or auto");
    t.number("states", &Settings::states, 4)
        .min(1)
        .keyword("bic", 0)
        .learning_only()
        .doc("K or bic");
    t.flag("verbose", &Settings::verbose, false).doc("Talk");
    t.text("label", &Settings::label, "none").doc("A name");
    t.choice("mode", &Settings::mode, "fast", {{"slow", Mode::slow}, {"fast", Mode::fast}})
        .doc("Speed \"quoted\"");
    t.numbers("corner", &Settings::corner).per_dimension().doc("A point");
    t.include(&Settings::group, group_table());
    return t;
  }();
  return t;
}

toml::table parse(const std::string& text) {
  return toml::parse(std::string_view(text), std::string_view("test.toml"));
}

Settings read(const std::string& text) {
  const toml::table doc = parse(text);
  return table().read(&doc, "section", "test.toml");
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ParamTable, AnEmptySectionReadsEveryDefault) {
  const Settings s = read("");
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(s.rate, 0.5);
  EXPECT_FALSE(s.scale.has_value());  // the default is the keyword
  EXPECT_EQ(s.states, 4);
  EXPECT_FALSE(s.verbose);
  EXPECT_EQ(s.label, "none");
  EXPECT_EQ(s.mode, Mode::fast);
  EXPECT_TRUE(s.corner.empty());
  EXPECT_DOUBLE_EQ(s.group.hi, 1.0);
}

TEST(ParamTable, GivenValuesKeywordsAndChoicesAreRead) {
  const Settings s = read(
      "count = 10\nseed = 0\nrate = 2\nscale = 0.25\nstates = 'bic'\nverbose = true\n"
      "label = 'x'\nmode = 'slow'\ncorner = [1, 2.5]\nlo = -1.0\nhi = 0\n");
  EXPECT_EQ(s.count, 10);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_DOUBLE_EQ(s.rate, 2.0);  // an integer is a fine float
  ASSERT_TRUE(s.scale.has_value());
  EXPECT_DOUBLE_EQ(*s.scale, 0.25);
  EXPECT_EQ(s.states, 0);  // "bic"
  EXPECT_TRUE(s.verbose);
  EXPECT_EQ(s.label, "x");
  EXPECT_EQ(s.mode, Mode::slow);
  EXPECT_EQ(s.corner, (std::vector<double>{1.0, 2.5}));
  EXPECT_DOUBLE_EQ(s.group.lo, -1.0);
}

TEST(ParamTable, BadValuesAreOneMessageNamingFileLineAndKey) {
  auto has = [](const std::string& m, const std::string& part) {
    return m.find(part) != std::string::npos;
  };
  std::string m = error_of("\ncount = 11\n");
  EXPECT_TRUE(has(m, "test.toml:2:1: [section] count") && has(m, "above the maximum 10")) << m;
  m = error_of("count = 2.5\n");
  EXPECT_TRUE(has(m, "[section] count: expected integer, got float")) << m;
  m = error_of("rate = 0\n");
  EXPECT_TRUE(has(m, "[section] rate: expected a number above 0")) << m;
  m = error_of("states = 'many'\n");
  EXPECT_TRUE(has(m, "[section] states: \"many\" is not one of: bic")) << m;
  m = error_of("mode = 'medium'\n");
  EXPECT_TRUE(has(m, "\"medium\" is not one of: slow, fast")) << m;
  m = error_of("colour = 1\n");
  EXPECT_TRUE(has(m, "[section] colour: unknown key (known keys: count, seed")) << m;
  m = error_of("corner = [1, 'a']\n");
  EXPECT_TRUE(has(m, "section.corner: expected an array of finite numbers")) << m;
  m = error_of("seed = -1\n");
  EXPECT_TRUE(has(m, "[section] seed: -1 is below the minimum 0")) << m;
  m = error_of("lo = 2.0\n");  // the group's own check, with the section's name
  EXPECT_TRUE(has(m, "section.lo must be below section.hi")) << m;
  m = error_of("scale = nan\n");
  EXPECT_TRUE(has(m, "expected a finite number")) << m;
}

// A per-dimension array is checked by a host against the data's dimension once it is known,
// naming where it was given.
TEST(ParamTable, APerDimensionArrayOfAnotherLengthThanTheDataIsRefused) {
  const ParamSchema schema = ParamSchema::parse(table().schema().to_toml(), "params_toml");
  const toml::table doc = parse("\ncorner = [1, 2]\n");
  const toml::table resolved = schema.resolve(&doc, "section", "test.toml");
  EXPECT_NO_THROW(schema.check_dimension(resolved, "section", "test.toml", 2));
  const toml::table empty = schema.resolve(nullptr, "section", "test.toml");
  EXPECT_NO_THROW(schema.check_dimension(empty, "section", "test.toml", 7));  // empty: unset
  try {
    schema.check_dimension(resolved, "section", "test.toml", 3,
                           {{"section.corner", "test.toml:2:1"}});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "test.toml:2:1: [section] corner has 2 values but the data has D = 3");
  }
}

TEST(ParamTable, AnIntegerOutsideTheMembersTypeIsRefused) {
  struct Small {
    int v{};
  };
  ParamTable<Small> t;
  t.number("v", &Small::v, 0);  // no bound declared: the member's range still holds
  const toml::table doc = parse("v = 3000000000\n");
  try {
    t.read(&doc, "s", "test.toml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("s.v: 3000000000 is out of range"), std::string::npos)
        << e.what();
  }
}

TEST(ParamTable, TheSchemaSurvivesTheTripThroughTomlThatParamsTomlMakes) {
  const ParamSchema direct = table().schema();
  const ParamSchema parsed = ParamSchema::parse(direct.to_toml(), "params_toml");
  ASSERT_EQ(parsed.params().size(), direct.params().size());
  for (const auto& p : direct.params()) {
    const auto* q = parsed.find(p.name);
    ASSERT_NE(q, nullptr) << p.name;
    EXPECT_EQ(q->types, p.types) << p.name;
    EXPECT_EQ(q->min, p.min) << p.name;
    EXPECT_EQ(q->max, p.max) << p.name;
    EXPECT_EQ(q->above, p.above) << p.name;
    EXPECT_EQ(q->choices, p.choices) << p.name;
    EXPECT_EQ(q->doc, p.doc) << p.name;
    EXPECT_EQ(q->per_dimension, p.per_dimension) << p.name;
    EXPECT_EQ(q->stage, p.stage) << p.name;
    EXPECT_EQ(mimic::format_value(*parsed.default_of(p.name)),
              mimic::format_value(*direct.default_of(p.name)))
        << p.name;
  }
  EXPECT_EQ(parsed.find("states")->stage, mimic::ParamStage::learning);
  EXPECT_EQ(parsed.find("rate")->stage, mimic::ParamStage::both);
  EXPECT_EQ(parsed.find("count")->stage, mimic::ParamStage::reproduction);
  // What the schema says is what the reader does: resolving an empty section against the
  // parsed schema and reading it gives the same settings as the defaults.
  const Settings s = table().read_resolved(parsed.resolve(nullptr, "section", "x"), "section");
  EXPECT_EQ(s.count, 3);
  EXPECT_FALSE(s.scale.has_value());
  EXPECT_EQ(s.mode, Mode::fast);
  // The exclusive bound is enforced by a host that only has the text.
  const toml::table zero = parse("rate = 0.0\n");
  EXPECT_THROW(parsed.resolve(&zero, "section", "x"), Error);
}

TEST(ParamTable, AllLearningOnlyMarksTheEntriesDeclaredSoFarAndAnUnknownStageIsRefused) {
  ParamTable<Group> g = group_table();
  g.all_learning_only();
  g.number("later", &Group::lo, 0.0);
  const ParamSchema s = g.schema();
  EXPECT_EQ(s.find("lo")->stage, mimic::ParamStage::learning);
  EXPECT_EQ(s.find("hi")->stage, mimic::ParamStage::learning);
  EXPECT_EQ(s.find("later")->stage, mimic::ParamStage::reproduction);
  try {
    ParamSchema::parse("[k]\ntype = \"integer\"\ndefault = 1\nstage = \"replay\"\n", "p.so");
    FAIL() << "an unknown stage was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p.so: parameter 'k' has stage = \"replay\""),
              std::string::npos)
        << e.what();
  }
}

TEST(ParamTable, ADefaultThatIsNotOfItsTypeIsAnInternalError) {
  struct One {
    std::vector<double> v;
  };
  ParamTable<One> t;
  t.custom("v", {"array"}, toml::value<int64_t>(3),
           [](One&, const toml::node&, const std::string&) {});
  try {
    (void)t.schema();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), mimic::ErrorKind::internal);
  }
}

}  // namespace
