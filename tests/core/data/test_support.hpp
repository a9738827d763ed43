// Helpers shared by the data tests: a scratch folder, the shared data folder, and a check
// that an action throws mimic::Error with given pieces in its message.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>

#include "core/common/error.hpp"

namespace mimic::test {

/// A fresh folder under the system temp folder, removed with everything in it at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "mimic_data_test_" + std::to_string(::getpid());
    if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  /// Writes `contents` to a file of the folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& contents) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream out(p, std::ios::binary);
    out << contents;
    return p;
  }

 private:
  std::filesystem::path path_;
};

/// The shared data folder to use: $MIMIC_SHARED_DATA if set, else ../shared/data.
inline std::filesystem::path shared_data_candidate() {
  const char* env = std::getenv("MIMIC_SHARED_DATA");
  return env != nullptr && *env != '\0' ? std::filesystem::path(env)
                                        : std::filesystem::path(MIMIC_SHARED_DATA_DIR);
}

/// shared_data_candidate() if it is a folder, else nullopt (tests then GTEST_SKIP).
inline std::optional<std::filesystem::path> shared_data_dir() {
  std::filesystem::path dir = shared_data_candidate();
  if (!std::filesystem::is_directory(dir)) return std::nullopt;
  return dir;
}

/// The message of the mimic::Error thrown by `action` (fails the test if none is thrown).
inline std::string error_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const mimic::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a mimic::Error";
  return {};
}

/// Expects `action` to throw mimic::Error whose message contains every piece.
inline void expect_error(const std::function<void()>& action,
                         std::initializer_list<std::string> pieces) {
  const std::string message = error_message(action);
  for (const std::string& piece : pieces) {
    EXPECT_NE(message.find(piece), std::string::npos)
        << "message '" << message << "' lacks '" << piece << "'";
  }
}

}  // namespace mimic::test
