// The nesting bound checked before toml++ parses (issue 14): the reproducers that overflowed
// the parser's stack are refused with a message naming the file and line; ordinary TOML with
// dots in its values and strings passes.
#include "core/params/toml_nesting.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/common/error.hpp"
#include "core/params/param_schema.hpp"

namespace {

std::string nesting_error(const std::string& text) {
  try {
    mimic::check_toml_nesting(text, "x.toml");
  } catch (const mimic::Error& e) {
    return e.what();
  }
  return "";
}

std::string repeated(const std::string& part, int n, const std::string& separator) {
  std::string s;
  for (int i = 0; i < n; ++i) s += (i ? separator : "") + part;
  return s;
}

}  // namespace

TEST(TomlNesting, TheStackOverflowReproducersAreRefusedBeforeParsing) {
  // A dotted key of 40 000 parts and a [a.a...] header 100 000 deep crashed inside toml++.
  const std::string key = repeated("a", 40000, ".") + " = 1\n";
  const std::string header = "[" + repeated("a", 100000, ".") + "]\n";
  const std::string arrays = "v = " + std::string(5000, '[') + std::string(5000, ']') + "\n";
  const std::string tables = "v = " + repeated("{ a = ", 5000, "") + "1" + std::string(5000, '}');
  for (const std::string* text : {&key, &header, &arrays, &tables}) {
    const std::string m = nesting_error("name = \"n\"\n" + *text);
    EXPECT_NE(m.find("x.toml:2: TOML nests deeper than 64 levels"), std::string::npos) << m;
  }
  // The parameter schemas a plugin sends (mimic describe) go through the same check.
  try {
    mimic::ParamSchema::parse(key, "plugin 'p' params_toml");
    ADD_FAILURE() << "a 40 000-part key was parsed";
  } catch (const mimic::Error& e) {
    EXPECT_NE(std::string(e.what()).find("plugin 'p' params_toml:1: TOML nests deeper"),
              std::string::npos)
        << e.what();
  }
}

TEST(TomlNesting, TheBoundIsExactAndCountsWhatNests) {
  const auto key = [](int parts) { return repeated("k", parts, ".") + " = 1\n"; };
  EXPECT_EQ(nesting_error(key(64)), "");
  EXPECT_NE(nesting_error(key(65)), "");
  const auto header = [](int parts) { return "[[" + repeated("t", parts, ".") + "]]\n"; };
  EXPECT_EQ(nesting_error(header(64)), "");
  EXPECT_NE(nesting_error(header(65)), "");
  // A dotted key and the arrays of its value nest together.
  EXPECT_EQ(nesting_error(key(32).substr(0, key(32).size() - 2) + std::string(32, '[') +
                          std::string(32, ']') + "\n"),
            "");
  EXPECT_NE(nesting_error(key(33).substr(0, key(33).size() - 2) + std::string(32, '[') +
                          std::string(32, ']') + "\n"),
            "");
}

TEST(TomlNesting, DotsInValuesStringsAndCommentsDoNotCount) {
  const std::string dots(200, '.');
  const std::string text = "[robot]\nplugin = \"" + dots + "\"\nkp = 1.5\nlimits = [1.5, 2.5, " +
                           "[3.5]]\npath = '" + dots + "'\ndoc = \"\"\"\n" + dots + "\n[" + dots +
                           "]\"\"\"\n# " + dots + "\nt = { a = 1.5, b = \"" + dots +
                           "\" }\n\"quoted.key\" = 1\n";
  EXPECT_EQ(nesting_error(text), "");
}

// From an attack on the build: an escaped quote inside a multi-line basic string ("""a\"""b""")
// made the scan end the string early and skip the text after it, where a deep key then crashed
// toml++; and the same misreading refused valid TOML whose strings held deep-looking text.
TEST(TomlNesting, EscapedQuotesInMultiLineStringsDoNotHideText) {
  const std::string deep = repeated("a", 40000, ".");
  for (const std::string& hiding :
       {std::string("x = \"\"\"\\\"\"\" \"\"\"\n"), std::string("x = \"\"\"a\\\"\"\"b\"\"\"\n")}) {
    EXPECT_NE(nesting_error(hiding + deep + " = 1\n").find("x.toml:2: TOML nests deeper"),
              std::string::npos);
    EXPECT_NE(nesting_error(hiding + "[" + deep + "]\n").find("x.toml:2: TOML nests deeper"),
              std::string::npos);
  }
  // Valid: the deep-looking text is inside the strings.
  EXPECT_EQ(nesting_error("doc = \"\"\"a \\\"\"\" b\n" + repeated("p", 70, ".") + "\n\"\"\"\n"),
            "");
  EXPECT_EQ(nesting_error("doc = \"\"\"He said \\\"\"\" and left\n" + repeated("x = {", 70, "\n") +
                          "\n\"\"\"\nafter = 1\n"),
            "");
}
