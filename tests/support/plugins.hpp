// Tests load plugins exactly as the host does: through the registry over the
// build tree's plugin folder.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "build_registry.hpp"
#include "core/runtime/handles.hpp"

namespace mimic::test {

inline std::shared_ptr<const Plugin> find_plugin(mimic_kind kind, const std::string& id) {
  return build_registry().find(kind, id);
}

/// A robot plugin of the build tree, configured from a TOML table's text.
inline RobotHandle make_robot(const std::string& id, const std::string& config = "") {
  return RobotHandle(find_plugin(MIMIC_KIND_ROBOT, id), config);
}

/// ../shared/data (or $MIMIC_SHARED_DATA); empty when absent.
inline std::filesystem::path shared_data_dir() {
  if (const char* env = std::getenv("MIMIC_SHARED_DATA")) return env;
  std::error_code ec;
  const std::filesystem::path p(MIMIC_SHARED_DATA_DIR);
  return std::filesystem::is_directory(p, ec) ? p : std::filesystem::path();
}

}  // namespace mimic::test
