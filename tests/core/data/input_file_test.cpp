// Input files bounded before they are read (issue 14): devices and FIFOs are refused instead of
// read until memory runs out or forever, and a file over its kind's limit is refused by size.
#include "core/common/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/common/error.hpp"
#include "core/data/csv_loader.hpp"
#include "core/data/mat_loader.hpp"

namespace fs = std::filesystem;

namespace {

template <class F>
std::string input_error(F&& read) {
  try {
    read();
  } catch (const mimic::Error& e) {
    return e.what();
  }
  return "";
}

fs::path scratch_dir() {
  const fs::path d =
      fs::temp_directory_path() / ("mimic_input_file_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(InputFile, DevicesAndFifosAreRefusedBeforeReading) {
  const fs::path fifo = scratch_dir() / "demos.csv";
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& p : {fs::path("/dev/zero"), fifo}) {
    SCOPED_TRACE(p.string());
    EXPECT_NE(input_error([&] { mimic::load_csv(p); }).find(p.string() + ": not a regular file"),
              std::string::npos);
    EXPECT_NE(input_error([&] { mimic::load_lasa(p); }).find("not a regular file"),
              std::string::npos);
    EXPECT_NE(input_error([&] {
                mimic::read_input_file(p, mimic::kMaxModelBytes, "model file");
              }).find("expected a model file"),
              std::string::npos);
  }
  fs::remove_all(fifo.parent_path());
}

TEST(InputFile, AFileOverItsLimitIsRefusedBySizeAndTheLimitCanBeRaised) {
  const fs::path big = scratch_dir() / "pipeline.toml";
  { std::ofstream(big) << "name = \"x\"\n"; }
  fs::resize_file(big, mimic::kMaxPipelineBytes + 1);  // sparse: nothing is written
  const std::string m =
      input_error([&] { mimic::read_input_file(big, mimic::kMaxPipelineBytes, "pipeline file"); });
  EXPECT_NE(m.find("16 MiB, over the limit of 16 MiB for a pipeline file"), std::string::npos) << m;
  fs::resize_file(big, 101);
  ::setenv("MIMIC_MAX_INPUT_BYTES", "100", 1);
  EXPECT_NE(input_error([&] {
              mimic::read_input_file(big, mimic::kMaxPipelineBytes, "pipeline file");
            }).find("over the limit"),
            std::string::npos);
  ::setenv("MIMIC_MAX_INPUT_BYTES", "101", 1);
  EXPECT_EQ(mimic::read_input_file(big, mimic::kMaxPipelineBytes, "pipeline file").size(), 101u);
  // Not a positive number of bytes ("-5" was read as 2^64 - 5, lifting every limit): an error.
  for (const char* bad : {"-5", "99999999999999999999999", "1e9", "0", "12 MB"}) {
    ::setenv("MIMIC_MAX_INPUT_BYTES", bad, 1);
    EXPECT_NE(input_error([&] {
                mimic::read_input_file(big, mimic::kMaxPipelineBytes, "pipeline file");
              }).find("MIMIC_MAX_INPUT_BYTES"),
              std::string::npos)
        << bad;
  }
  ::unsetenv("MIMIC_MAX_INPUT_BYTES");
  fs::remove_all(big.parent_path());
}

// A file that reports a size of 0 (as those under /proc do) is still read only up to the limit.
TEST(InputFile, AFileReportingSizeZeroIsReadOnlyUpToTheLimit) {
  ::setenv("MIMIC_MAX_INPUT_BYTES", "16", 1);
  EXPECT_NE(input_error([] {
              mimic::read_input_file("/proc/self/maps", 1, "model file");
            }).find("over the limit of"),
            std::string::npos);
  ::unsetenv("MIMIC_MAX_INPUT_BYTES");
}
