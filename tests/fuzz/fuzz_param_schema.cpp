// Fuzz target: a plugin's parameter schema (its params_toml, read by `mimic describe` and by
// every pipeline naming the plugin), then a configuration section checked against it. A schema
// that parses must read back from its own TOML as the same schema (`mimic describe --schema`
// prints it so).
#include <toml++/toml.h>

#include "core/params/param_schema.hpp"
#include "core/params/toml_nesting.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The input is the schema, then, after a NUL if there is one, the section.
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view schema_text = input.substr(0, nul);
  const std::string_view section_text =
      nul == std::string_view::npos ? std::string_view() : input.substr(nul + 1);
  mimic::fuzz::expect_only_mimic_errors([&] {
    const auto schema = mimic::ParamSchema::parse(schema_text, "fuzz schema");
    const std::string written = schema.to_toml();
    MIMIC_FUZZ_ASSERT_NO_ERROR(
        [&] {
          MIMIC_FUZZ_ASSERT_TRUE(
              mimic::ParamSchema::parse(written, "fuzz schema, written").to_toml() == written,
              "a schema read back from its TOML differs");
        },
        "a schema's own TOML does not parse");
    (void)schema.describe();
    mimic::check_toml_nesting(section_text, "fuzz section");
    toml::table section;
    try {
      section = toml::parse(section_text, std::string("fuzz section"));
    } catch (const toml::parse_error&) {
      return;  // the section's own syntax: toml++'s, not what this target is after
    }
    (void)schema.resolve(&section, "encoder", "fuzz section");
  });
  return 0;
}
