// Run folders written whole (core/runtime/run_folder.hpp).
#include "core/runtime/run_folder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/common/error.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch_root() {
  const fs::path dir =
      fs::temp_directory_path() / ("mimic_run_folder_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// What is in `dir`, names only, hidden ones included.
std::vector<std::string> names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void write_run(const fs::path& dir, const std::string& name) {
  std::ofstream(dir / "pipeline.toml")
      << "# Fully resolved pipeline written by mimic (test)\nname = '" << name << "'\n";
  std::ofstream(dir / (name + ".txt")) << name;
}

}  // namespace

TEST(RunFolder, ARunIsWrittenAsideAndPutInPlaceWhole) {
  const fs::path root = scratch_root();
  const fs::path target = root / "runs" / "demo";
  {
    mimic::RunFolder folder(target);
    EXPECT_NE(folder.path(), target);
    EXPECT_EQ(folder.path().parent_path(), target.parent_path());
    EXPECT_EQ(folder.path().filename().string().rfind(".demo.incomplete-", 0), 0u);
    EXPECT_FALSE(fs::exists(target));  // nothing under the final name until the end
    write_run(folder.path(), "first");
    folder.commit();
  }
  EXPECT_EQ(names(root / "runs"), std::vector<std::string>{"demo"});
  EXPECT_EQ(names(target), (std::vector<std::string>{"first.txt", "pipeline.toml"}));
  EXPECT_TRUE(mimic::is_run_folder(target));
  // A second run replaces the first whole: none of its files stays (no stale model.json).
  {
    mimic::RunFolder folder(target);
    write_run(folder.path(), "second");
    EXPECT_EQ(names(target), (std::vector<std::string>{"first.txt", "pipeline.toml"}));
    folder.commit();
  }
  EXPECT_EQ(names(root / "runs"), std::vector<std::string>{"demo"});
  EXPECT_EQ(names(target), (std::vector<std::string>{"pipeline.toml", "second.txt"}));
  fs::remove_all(root);
}

TEST(RunFolder, AFailedRunLeavesItsFolderMarkedIncompleteOrNothing) {
  const fs::path root = scratch_root();
  const fs::path target = root / "demo";
  {
    mimic::RunFolder folder(target);
    EXPECT_FALSE(folder.abandon());  // nothing written: removed
    EXPECT_FALSE(fs::exists(folder.path()));
  }
  fs::path kept;
  {
    mimic::RunFolder folder(target);
    std::ofstream(folder.path() / "demos.csv") << "t,x1\n";
    EXPECT_TRUE(folder.abandon());
    kept = folder.path();
  }
  EXPECT_TRUE(fs::exists(kept / "demos.csv"));
  EXPECT_FALSE(fs::exists(target));
  fs::remove_all(root);
}

// `--out ~` must not delete a home folder: only an empty folder or a run folder is replaced.
TEST(RunFolder, RefusesToReplaceAFolderThatIsNotARunFolder) {
  const fs::path root = scratch_root();
  const fs::path home = root / "home";
  fs::create_directories(home);
  std::ofstream(home / "thesis.tex") << "years of work";
  try {
    mimic::RunFolder folder(home);
    FAIL() << "expected mimic::Error";
  } catch (const mimic::Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(home.string()), std::string::npos) << m;
    EXPECT_NE(m.find("is not a mimic run folder"), std::string::npos) << m;
  }
  EXPECT_EQ(names(home), std::vector<std::string>{"thesis.tex"});
  EXPECT_EQ(names(root), std::vector<std::string>{"home"});  // nothing created beside it
  std::ofstream(root / "file") << "x";
  EXPECT_THROW(mimic::RunFolder(root / "file"), mimic::Error);
  // Nor the working directory, or a folder holding it, even when it looks like a run.
  const fs::path cwd = fs::current_path();
  fs::current_path(home);
  write_run(home, "copied");
  for (const fs::path& t : {home, root, fs::path(".")}) {
    try {
      mimic::RunFolder folder(t);
      FAIL() << t;
    } catch (const mimic::Error& e) {
      EXPECT_NE(std::string(e.what()).find("is the working directory or holds it"),
                std::string::npos)
          << e.what();
    }
  }
  fs::current_path(cwd);
  // An empty folder is fine.
  fs::create_directories(root / "empty");
  mimic::RunFolder folder(root / "empty");
  write_run(folder.path(), "r");
  folder.commit();
  EXPECT_TRUE(mimic::is_run_folder(root / "empty"));
  fs::remove_all(root);
}
