// Atomic file replacement (core/common/atomic_file.hpp), tested here because mimic_data
// is its first user.
#include "core/common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/core/data/test_support.hpp"

namespace mimic {
namespace {

using test::ScratchDir;

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_files(const std::filesystem::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(AtomicFile, WritesAndReplacesContents) {
  ScratchDir dir;
  const auto path = dir / "model.json";
  write_file_atomically(path, std::string_view("first\n"));
  EXPECT_EQ(read_all(path), "first\n");
  write_file_atomically(path, [](std::ostream& out) { out << "second " << 2 << '\n'; });
  EXPECT_EQ(read_all(path), "second 2\n");
  EXPECT_EQ(count_files(dir.path()), 1);  // no temporary file left behind
}

TEST(AtomicFile, AThrowingWriterLeavesTheTargetUntouched) {
  ScratchDir dir;
  const auto path = dir / "keep.txt";
  write_file_atomically(path, std::string_view("original"));
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "partial";
                                       throw std::runtime_error("writer failed");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_all(path), "original");
  EXPECT_EQ(count_files(dir.path()), 1);
}

TEST(AtomicFile, AFailedStreamIsAnIoErrorNamingThePath) {
  ScratchDir dir;
  const auto path = dir / "bad.txt";
  try {
    write_file_atomically(path, [](std::ostream& out) { out.setstate(std::ios::badbit); });
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_EQ(count_files(dir.path()), 0);
}

TEST(AtomicFile, AMissingFolderIsAnIoErrorNamingThePath) {
  ScratchDir dir;
  const auto path = dir / "no" / "such" / "folder.txt";
  try {
    write_file_atomically(path, std::string_view("x"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, RenameOntoADirectoryFailsCleanly) {
  ScratchDir dir;
  std::filesystem::create_directories(dir / "occupied" / "child");
  EXPECT_THROW(write_file_atomically(dir / "occupied", std::string_view("x")), Error);
  EXPECT_TRUE(std::filesystem::is_directory(dir / "occupied"));
  EXPECT_EQ(count_files(dir.path()), 1);  // the temporary file was removed
}

}  // namespace
}  // namespace mimic
