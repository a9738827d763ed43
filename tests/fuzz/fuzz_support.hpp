// What the libFuzzer targets share. Each target feeds one input to one of mimic's readers and
// lets only mimic::Error pass: any other exception escaping (a library's own, std::bad_alloc),
// a crash, a sanitizer report or a hang is a finding. Readers that take a path get the input
// through one scratch file per process, rewritten for every input.
#pragma once

#include <stdlib.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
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

/// Runs f(), letting mimic::Error (a reader's refusal, the expected outcome of most inputs)
/// pass silently.
template <class F>
void expect_only_mimic_errors(F&& f) {
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace mimic::fuzz
