// What the libFuzzer targets share. Each target feeds one input to one of mimic's readers and
// lets only mimic::Error pass: any other exception escaping (a library's own, std::bad_alloc),
// a crash, a sanitizer report or a hang is a finding. Readers that take a path get the input
// through one scratch file per process, rewritten for every input.
#pragma once

#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "build_registry.hpp"
#include "core/common/error.hpp"

namespace mimic::fuzz {

/// The scratch file (created once, private to this process, removed at exit) holding `data`.
inline const std::filesystem::path& scratch_file(const uint8_t* data, std::size_t size,
                                                 const char* suffix) {
  struct Scratch {
    std::filesystem::path path;
    explicit Scratch(const char* suffix) {
      std::string name = (std::filesystem::temp_directory_path() / "mimic-fuzz-XXXXXX").string();
      name += suffix;
      const int fd = ::mkstemps(name.data(), static_cast<int>(std::string(suffix).size()));
      if (fd < 0) throw std::runtime_error("cannot create a scratch file");
      ::close(fd);
      path = name;
    }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove(path, ec);
    }
  };
  static const Scratch scratch(suffix);
  FILE* f = std::fopen(scratch.path.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write the scratch file");
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return scratch.path;
}

using test::build_registry;

/// A target's assertion: a property every input must keep. When it does not, `what` and where
/// are printed and the process aborts, which libFuzzer reports as a finding and saves the input
/// for. Called through MIMIC_FUZZ_ASSERT_TRUE.
inline void require(bool ok, const char* what, const char* file = "", int line = 0) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: %s:%d: property violated: %s\n", file, line, what);
  std::abort();
}

/// MIMIC_FUZZ_ASSERT_TRUE(ok, what): the property `ok` must hold (require, with the place).
#define MIMIC_FUZZ_ASSERT_TRUE(ok, what) ::mimic::fuzz::require((ok), (what), __FILE__, __LINE__)

/// Runs f() and says whether it returned. mimic::Error (a reader's refusal, the expected outcome
/// of most inputs) is caught and must carry a message; any other exception escapes (a finding).
template <class F>
bool expect_only_mimic_errors(F&& f) {
  try {
    f();
    return true;
  } catch (const Error& e) {
    require(e.what()[0] != '\0', "a refusal without a message");
    return false;
  }
}

/// Runs f() and requires that it does not throw mimic::Error either: a property of an input
/// that was accepted (`what` names it).
template <class F>
void require_no_error(F&& f, const char* what, const char* file = "", int line = 0) {
  try {
    f();
  } catch (const Error& e) {
    std::fprintf(stderr, "fuzz: %s\n", e.what());
    require(false, what, file, line);
  }
}

/// MIMIC_FUZZ_ASSERT_NO_ERROR(f, what): an accepted input's property `what`, that f() does not
/// throw mimic::Error either (require_no_error, with the place).
#define MIMIC_FUZZ_ASSERT_NO_ERROR(f, what) \
  ::mimic::fuzz::require_no_error((f), (what), __FILE__, __LINE__)

}  // namespace mimic::fuzz
