// Fuzz target: a pipeline's text through the host's parser and validator (TOML syntax, nesting
// depth, every host section against its table, the plugins' sections against their schemas),
// and one `--set` assignment applied to it. A pipeline that resolves must resolve again, to the
// same text, from the resolved form the run folder keeps.
#include "core/runtime/pipeline.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  // The input is the pipeline, then, after a NUL if there is one, an assignment.
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view text = input.substr(0, nul);
  mimic::fuzz::expect_only_mimic_errors([&] {
    toml::table doc = mimic::parse_pipeline_text(text, "fuzz.toml");
    if (nul != std::string_view::npos)
      (void)mimic::apply_overrides(doc, {std::string(input.substr(nul + 1))});
    const mimic::Pipeline p = mimic::resolve_pipeline(doc, "fuzz.toml", "/nonexistent", "fuzz",
                                                      mimic::fuzz::build_registry());
    // The run folder keeps the resolved pipeline to be run again: it must resolve to itself.
    const std::string resolved = p.to_toml();
    MIMIC_FUZZ_ASSERT_NO_ERROR(
        [&] {
          const mimic::Pipeline again = mimic::resolve_pipeline(
              mimic::parse_pipeline_text(resolved, "resolved.toml"), "resolved.toml",
              "/nonexistent", "fuzz", mimic::fuzz::build_registry());
          MIMIC_FUZZ_ASSERT_TRUE(again.to_toml() == resolved,
                                 "a resolved pipeline resolves to another one");
        },
        "a resolved pipeline does not resolve again");
  });
  return 0;
}
