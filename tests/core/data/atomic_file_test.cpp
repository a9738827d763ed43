// Atomic file replacement (core/common/atomic_file.hpp), tested here because mimic_data
// is its first user.
#include "core/common/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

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

// Issue 14: a write that fails part-way (here a file size limit; on a full disk ENOSPC) is an
// error naming the file, never a short file under its name. Run in a child process, which alone
// gets the limit.
TEST(AtomicFile, AWriteThatFailsPartWayIsAnErrorNotAShortFile) {
  ScratchDir dir;
  std::filesystem::path target = dir / "big.csv";
  std::ofstream(target) << "old";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG instead of killing us
    const rlimit limit{100000, 100000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 1;
    try {
      write_file_atomically(target, std::string(1000000, 'x'));
    } catch (const Error& e) {
      const std::string m = e.what();
      code = e.kind() == ErrorKind::io && m.find(target.string()) != std::string::npos &&
                     m.find("failed") != std::string::npos
                 ? 0
                 : 2;
    }
    ::_exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error, 2: an error not naming the file";
  EXPECT_EQ(read_all(target), "old");     // untouched
  EXPECT_EQ(count_files(dir.path()), 1);  // no temporary file left
}

// The temporary name is fresh (mkstemp): a symbolic link planted at the old predictable name
// "<file>.tmp.<pid>" is neither followed nor removed, and the file gets the usual permissions.
TEST(AtomicFile, APlantedLinkIsNotFollowedAndTheFileHasTheUsualMode) {
  ScratchDir dir;
  const std::filesystem::path victim = dir.write("victim", "precious");
  const std::filesystem::path target = dir / "model.json";
  std::filesystem::create_symlink(victim, target.string() + ".tmp." + std::to_string(::getpid()));
  write_file_atomically(target, std::string_view("{}"));
  EXPECT_EQ(read_all(victim), "precious");
  EXPECT_EQ(read_all(target), "{}");
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(target.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
}

}  // namespace
}  // namespace mimic
