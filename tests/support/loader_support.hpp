// What the loader's tests share: the fixture libraries' folder, a file's bytes, the message a
// load or any call fails with, and a fresh scratch folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/common/error.hpp"
#include "core/runtime/plugin_library.hpp"

namespace mimic::test {

inline const std::filesystem::path kFixtures(MIMIC_FIXTURE_DIR);

inline std::string slurp_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The error message of f(), or "" when it does not throw mimic::Error.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// The message load_plugin(path) fails with, or "".
inline std::string load_error(const std::filesystem::path& path,
                              const PluginLoadOptions& options = {}) {
  return error_of([&] { load_plugin(path, options); });
}

/// An empty folder `name` under the temporary directory (emptied when it exists).
inline std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace mimic::test
