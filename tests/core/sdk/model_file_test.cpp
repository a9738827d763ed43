// Model files (core/sdk/model_file.hpp): the checksum is the standard FNV-1a 64, and a file
// written with the earlier, mistyped offset basis still loads.
#include "core/sdk/model_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "core/common/error.hpp"

namespace {

/// FNV-1a 64 of `s` from an offset basis, in hex, as a reference.
std::string fnv1a(const std::string& s, std::uint64_t basis) {
  std::uint64_t h = basis;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

}  // namespace

TEST(ModelFile, TheChecksumIsTheStandardFnv1a64AndAnEarlierFileStillLoads) {
  // The published test vectors: "" and "a" (Fowler, Noll, Vo).
  EXPECT_EQ(fnv1a("", 14695981039346656037ull), "cbf29ce484222325");
  EXPECT_EQ(fnv1a("a", 14695981039346656037ull), "af63dc4c8601ec8c");
  const nlohmann::json model = {{"weights", {1.5, -2.0}}, {"name", "x"}};
  EXPECT_EQ(mimic::sdk::model_checksum(model), fnv1a(model.dump(), 14695981039346656037ull));
  const std::string written = mimic::sdk::write_model_file("mimic.test", 1, model);
  EXPECT_EQ(mimic::sdk::read_model_file(written, "mimic.test", 1), model);
  // A file that carries the earlier basis's checksum (1469598103934665603) loads; any other
  // checksum does not.
  auto file = nlohmann::json::parse(written);
  file["checksum"] = fnv1a(model.dump(), 1469598103934665603ull);
  EXPECT_EQ(mimic::sdk::read_model_file(file.dump(), "mimic.test", 1), model);
  file["checksum"] = fnv1a(model.dump() + " ", 14695981039346656037ull);
  EXPECT_THROW(mimic::sdk::read_model_file(file.dump(), "mimic.test", 1), mimic::Error);
}
