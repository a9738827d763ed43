// MAT-file loaders: the real LASA and letters files (skipped without ../shared/data) and
// small files written with matio to exercise every error.
#include "core/data/mat_loader.hpp"

#include <gtest/gtest.h>
#include <matio.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tests/core/data/test_support.hpp"

namespace mimic {
namespace {

using test::expect_error;
using test::ScratchDir;

std::filesystem::path lasa_file(const std::string& name) {
  const auto dir = test::shared_data_dir();
  return dir ? *dir / "lasa" / name : std::filesystem::path();
}
std::filesystem::path letters_file(const std::string& name) {
  const auto dir = test::shared_data_dir();
  return dir ? *dir / "letters" / name : std::filesystem::path();
}

#define REQUIRE_SHARED_DATA()                                                                  \
  do {                                                                                         \
    if (!test::shared_data_dir()) {                                                            \
      GTEST_SKIP() << "shared data folder " << test::shared_data_candidate()                   \
                   << " not found; set MIMIC_SHARED_DATA to the data folder to run this test"; \
    }                                                                                          \
  } while (false)

// Writes a MAT v5 file whose variable `var_name` is a 1 x N cell of 1 x 1 structs, one per
// entry of `demos`, each with the given double fields.
struct Field {
  std::string name;
  Eigen::MatrixXd value;
};
void write_mat(const std::filesystem::path& path, const std::vector<std::vector<Field>>& demos,
               const char* var_name = "demos") {
  mat_t* mat = Mat_CreateVer(path.string().c_str(), nullptr, MAT_FT_MAT5);
  ASSERT_NE(mat, nullptr);
  size_t cell_dims[2] = {1, demos.size()};
  matvar_t* cell = Mat_VarCreate(var_name, MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0);
  for (std::size_t i = 0; i < demos.size(); ++i) {
    std::vector<const char*> names;
    for (const Field& f : demos[i]) names.push_back(f.name.c_str());
    size_t struct_dims[2] = {1, 1};
    matvar_t* s = Mat_VarCreateStruct(nullptr, 2, struct_dims, names.data(),
                                      static_cast<unsigned>(names.size()));
    for (const Field& f : demos[i]) {
      size_t dims[2] = {static_cast<size_t>(f.value.rows()), static_cast<size_t>(f.value.cols())};
      matvar_t* v = Mat_VarCreate(f.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                                  const_cast<double*>(f.value.data()), 0);
      Mat_VarSetStructFieldByName(s, f.name.c_str(), 0, v);
    }
    Mat_VarSetCell(cell, static_cast<int>(i), s);
  }
  EXPECT_EQ(Mat_VarWrite(mat, cell, MAT_COMPRESSION_NONE), 0);
  Mat_VarFree(cell);
  Mat_Close(mat);
}

// A LASA-like demo: pos D x T (linear ramps), t 1 x T, vel D x T.
std::vector<Field> lasa_like(Eigen::Index T, int D = 2) {
  Eigen::MatrixXd pos(D, T), vel = Eigen::MatrixXd::Constant(D, T, 7.0);
  Eigen::MatrixXd t(1, T);
  for (Eigen::Index k = 0; k < T; ++k) {
    t(0, k) = 0.5 * static_cast<double>(k);
    for (int d = 0; d < D; ++d) pos(d, k) = static_cast<double>((d + 1) * k);
  }
  return {{"pos", pos}, {"t", t}, {"vel", vel}};
}

TEST(LoadLasa, GShapeHasSevenDemosOfTwoByThousandEndingAtTheOrigin) {
  REQUIRE_SHARED_DATA();
  const DemoSet set = load_lasa(lasa_file("GShape.mat"));
  ASSERT_EQ(set.size(), 7u);
  EXPECT_EQ(set.dim(), 2);
  for (std::size_t m = 0; m < set.size(); ++m) {
    const Demonstration& d = set.demos[m];
    EXPECT_EQ(d.length(), 1000);
    EXPECT_EQ(d.label, "GShape.mat demo " + std::to_string(m + 1));
    EXPECT_DOUBLE_EQ(d.t(0), 0.0);
    EXPECT_LT(d.position.col(999).norm(), 1e-6) << d.label;  // README: ends at (0, 0)
    EXPECT_GT(d.position.col(0).norm(), 1.0) << d.label;     // and does not start there
  }
}

TEST(LoadLasa, AutomaticVelocityIsTheFilesForwardDifference) {
  REQUIRE_SHARED_DATA();
  const DemoSet set = load_lasa(lasa_file("GShape.mat"), MatOptions{{3}});
  const Demonstration& d = set.demos.at(0);
  // README: vel is the forward difference of pos, its last sample set to zero.
  for (Eigen::Index k = 0; k + 1 < d.length(); ++k) {
    const Eigen::Vector2d forward =
        (d.position.col(k + 1) - d.position.col(k)) / (d.t(k + 1) - d.t(k));
    ASSERT_LE((d.velocity.col(k) - forward).norm(), 1e-6 * (1.0 + forward.norm())) << "k " << k;
  }
  EXPECT_EQ(d.velocity.col(d.length() - 1), Eigen::Vector2d::Zero());
}

TEST(LoadLasa, CentralDifferencesRecomputeTheVelocity) {
  REQUIRE_SHARED_DATA();
  MatOptions options{{3}};
  options.velocity = MatOptions::Velocity::central_differences;
  const Demonstration d = load_lasa(lasa_file("GShape.mat"), options).demos.at(0);
  double largest_change = 0.0;
  const DemoSet file_vel = load_lasa(lasa_file("GShape.mat"), MatOptions{{3}});
  for (Eigen::Index k = 1; k + 1 < d.length(); ++k) {
    const Eigen::Vector2d central =
        (d.position.col(k + 1) - d.position.col(k - 1)) / (d.t(k + 1) - d.t(k - 1));
    ASSERT_LE((d.velocity.col(k) - central).norm(), 1e-9 * (1.0 + central.norm())) << "k " << k;
    largest_change =
        std::max(largest_change, (d.velocity.col(k) - file_vel.demos[0].velocity.col(k)).norm());
  }
  EXPECT_GT(largest_change, 1e-3);  // really not the file's forward difference
}

TEST(LoadLasa, SelectionKeepsTheRequestedDemosInOrder) {
  REQUIRE_SHARED_DATA();
  const DemoSet all = load_lasa(lasa_file("GShape.mat"));
  const DemoSet four = load_lasa(lasa_file("GShape.mat"), MatOptions{{1, 2, 3, 4}});
  ASSERT_EQ(four.size(), 4u);
  const DemoSet two = load_lasa(lasa_file("GShape.mat"), MatOptions{{6, 2}});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two.demos[0].label, "GShape.mat demo 6");
  EXPECT_EQ(two.demos[1].label, "GShape.mat demo 2");
  EXPECT_EQ(two.demos[0].position, all.demos[5].position);
  EXPECT_EQ(two.demos[1].position, all.demos[1].position);
}

TEST(LoadLasa, SubsamplingByTwoKeepsEveryOtherSample) {
  REQUIRE_SHARED_DATA();
  const DemoSet all = load_lasa(lasa_file("GShape.mat"), MatOptions{{1}});
  MatOptions options{{1}};
  options.subsample = 2;
  const DemoSet half = load_lasa(lasa_file("GShape.mat"), options);
  const Demonstration& d = half.demos.at(0);
  ASSERT_EQ(d.length(), 500);
  for (Eigen::Index j = 0; j < 500; ++j) {
    ASSERT_EQ(d.t(j), all.demos[0].t(2 * j));
    ASSERT_EQ(d.position.col(j), all.demos[0].position.col(2 * j));
    ASSERT_EQ(d.velocity.col(j), all.demos[0].velocity.col(2 * j));  // the file's vel, kept
  }
  options.subsample = 3;
  EXPECT_EQ(load_lasa(lasa_file("GShape.mat"), options).demos[0].length(), 334);  // ceil(1000/3)
}

TEST(LoadLasa, OutOfRangeOrRepeatedSelectionIsAnError) {
  REQUIRE_SHARED_DATA();
  const auto path = lasa_file("GShape.mat");
  expect_error([&] { load_lasa(path, MatOptions{{9}}); },
               {"demo 9 requested but GShape.mat has 7"});
  expect_error([&] { load_lasa(path, MatOptions{{0}}); }, {"demo 0 requested", "GShape.mat"});
  expect_error([&] { load_lasa(path, MatOptions{{2, 2}}); }, {"demo 2 requested twice"});
  MatOptions zero;
  zero.subsample = 0;
  expect_error([&] { load_lasa(path, zero); }, {"GShape.mat", "subsample = 0"});
}

TEST(LoadLetters, AHasTenDemosOf200SamplesAtTenMilliseconds) {
  REQUIRE_SHARED_DATA();
  const DemoSet set = load_letters(letters_file("A.mat"));
  ASSERT_EQ(set.size(), 10u);  // counted with matio: demos is a 1 x 10 cell
  EXPECT_EQ(set.dim(), 2);
  for (const Demonstration& d : set.demos) {
    ASSERT_EQ(d.length(), 200);
    EXPECT_DOUBLE_EQ(d.t(0), 0.0);
    EXPECT_NEAR(d.t(1) - d.t(0), 0.01, 1e-15);
    EXPECT_NEAR(d.t(199), 1.99, 1e-12);
  }
  EXPECT_EQ(set.demos[9].label, "A.mat demo 10");
  // README: vel is the gradient of pos divided by 0.01, i.e. the symmetric difference inside.
  const Demonstration& d = set.demos[0];
  for (Eigen::Index k = 1; k + 1 < d.length(); ++k) {
    const Eigen::Vector2d central = (d.position.col(k + 1) - d.position.col(k - 1)) / 0.02;
    ASSERT_LE((d.velocity.col(k) - central).norm(), 1e-6 * (1.0 + central.norm())) << "k " << k;
  }
}

TEST(LoadMat, EveryStoredLasaAndLettersFileLoadsAndValidates) {
  REQUIRE_SHARED_DATA();
  int files = 0;
  for (const char* folder : {"lasa", "letters"}) {
    for (const auto& entry :
         std::filesystem::directory_iterator(*test::shared_data_dir() / folder)) {
      if (entry.path().extension() != ".mat") continue;
      const DemoSet set =
          std::string(folder) == "lasa" ? load_lasa(entry.path()) : load_letters(entry.path());
      EXPECT_GE(set.size(), 1u) << entry.path();
      EXPECT_EQ(set.dim(), 2) << entry.path();
      ++files;
    }
  }
  EXPECT_GT(files, 0);
}

TEST(LoadMat, AFileThatIsNotAMatFileIsAClearError) {
  ScratchDir dir;
  std::string garbage(600, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i)
    garbage[i] = static_cast<char>((i * 37 + 11) % 251);
  const auto path = dir.write("garbage.mat", garbage);
  expect_error([&] { load_lasa(path); }, {"garbage.mat", "not a"});
  const auto text = dir.write("text.mat", "this is a text file, not a MAT-file\n");
  expect_error([&] { load_letters(text); }, {"text.mat", "not a"});
  const auto empty = dir.write("empty.mat", "");
  expect_error([&] { load_lasa(empty); }, {"empty.mat", "is empty (0 bytes; expected a MAT-file)"});
}

TEST(LoadMat, AMissingFileIsAnIoErrorNamingIt) {
  ScratchDir dir;
  const auto path = dir / "absent.mat";
  try {
    load_lasa(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::io);
    EXPECT_NE(std::string(e.what()).find("absent.mat: file not found"), std::string::npos)
        << e.what();
  }
}

TEST(LoadMat, ATruncatedFileIsAnErrorNotACrash) {
  REQUIRE_SHARED_DATA();
  ScratchDir dir;
  std::ifstream in(lasa_file("GShape.mat"), std::ios::binary);
  std::string head(20000, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  const auto path = dir.write("cut.mat", head);
  expect_error([&] { load_lasa(path); }, {"cut.mat"});
}

/// The file's bytes, and a copy with the 32-bit word at `offset` set to `value`.
std::string bytes_of(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Loads `bytes` as a LASA file: true if it loaded, false if it was a mimic::Error. A crash
/// or another exception fails the test.
bool loads(const ScratchDir& dir, const std::string& bytes, int* refused_by_structure) {
  const auto path = dir.write("mutated.mat", bytes);
  try {
    load_lasa(path);
    return true;
  } catch (const Error& e) {
    if (std::string(e.what()).find("not a valid MAT-file") != std::string::npos)
      ++*refused_by_structure;
    return false;
  }
}

// Issue 14: libmatio trusts the sizes in the file (one size field made it allocate over 4 GB,
// one changed byte crashed its struct-field lookup). Every 32-bit word of an uncompressed file
// set to a huge value, and every byte flipped, loads or is an error; never a crash, never a
// huge allocation. The structure check (mat_structure.hpp) refuses most before libmatio runs.
TEST(LoadMat, EverySizeOrByteChangedInAnUncompressedFileIsAnErrorNotACrash) {
  ScratchDir dir;
  write_mat(dir / "good.mat", {lasa_like(40), lasa_like(30)});
  const std::string good = bytes_of(dir / "good.mat");
  ASSERT_GT(good.size(), 1000u);
  int refused = 0, loaded = 0, trials = 0;
  for (std::size_t at = 128; at + 4 <= good.size(); at += 4) {
    for (const std::uint32_t value : {0x7fffffffu, 0x00100000u}) {
      std::string b = good;
      std::memcpy(b.data() + at, &value, 4);
      loaded += loads(dir, b, &refused);
      ++trials;
    }
  }
  for (std::size_t at = 128; at < good.size(); ++at) {
    std::string b = good;
    b[at] = static_cast<char>(b[at] ^ 0x41);
    loaded += loads(dir, b, &refused);
    ++trials;
  }
  std::printf("%d mutated files: %d loaded, %d refused by the structure check, %d by the reader\n",
              trials, loaded, refused, trials - loaded - refused);
  EXPECT_GT(refused, 0);  // and no crash: the test process is still here
}

// The same on a real LASA file stored uncompressed (its compressed variable inflated in place).
TEST(LoadMat, AnUncompressedLasaFileWithBytesChangedIsAnErrorNotACrash) {
  REQUIRE_SHARED_DATA();
  ScratchDir dir;
  const std::string file = bytes_of(lasa_file("GShape.mat"));
  std::string plain = file.substr(0, 128);
  for (std::size_t at = 128; at + 8 <= file.size();) {  // each variable, inflated
    std::uint32_t type = 0, size = 0;
    std::memcpy(&type, file.data() + at, 4);
    std::memcpy(&size, file.data() + at + 4, 4);
    ASSERT_EQ(type, 15u);  // miCOMPRESSED
    std::string inflated(64u << 20, '\0');
    uLongf length = inflated.size();
    ASSERT_EQ(uncompress(reinterpret_cast<Bytef*>(inflated.data()), &length,
                         reinterpret_cast<const Bytef*>(file.data() + at + 8), size),
              Z_OK);
    plain += inflated.substr(0, length);
    at += 8 + size;
  }
  int refused = 0;
  ASSERT_TRUE(loads(dir, plain, &refused));  // the uncompressed copy is a valid file
  std::mt19937_64 rng(14);
  std::uniform_int_distribution<std::size_t> where(128, plain.size() - 1);
  for (int k = 0; k < 300; ++k) {
    std::string b = plain;
    for (int flips = 0; flips < 1 + k % 3; ++flips)
      b[where(rng)] ^= static_cast<char>(1 << (k % 8));
    loads(dir, b, &refused);
  }
  // One size field set beyond the file: refused before libmatio allocates for it.
  std::string huge = plain;
  const std::uint32_t big = 0x7ffffff0u;
  std::memcpy(huge.data() + 132, &big, 4);
  EXPECT_FALSE(loads(dir, huge, &refused));
}

TEST(LoadMat, ReadsAFileWrittenWithMatio) {
  ScratchDir dir;
  const auto path = dir / "small.mat";
  write_mat(path, {lasa_like(6), lasa_like(5)});
  const DemoSet set = load_lasa(path);
  ASSERT_EQ(set.size(), 2u);
  EXPECT_EQ(set.demos[1].length(), 5);
  EXPECT_EQ(set.demos[0].position(1, 3), 6.0);  // row 2 is 2k
  EXPECT_EQ(set.demos[0].t(3), 1.5);
  EXPECT_EQ(set.demos[0].velocity(0, 0), 7.0);  // the file's vel
  // As letters: t from the 0.01 s step, not the file's t.
  const DemoSet letters = load_letters(path);
  EXPECT_NEAR(letters.demos[0].t(3), 0.03, 1e-15);
}

TEST(LoadMat, MissingDemosVariableIsAnErrorListingWhatIsThere) {
  ScratchDir dir;
  const auto path = dir / "other.mat";
  write_mat(path, {lasa_like(5)}, "trajectories");
  expect_error([&] { load_lasa(path); }, {"other.mat", "no variable 'demos'", "trajectories"});
}

TEST(LoadMat, WrongFieldShapesAreErrorsNamingDemoAndField) {
  ScratchDir dir;
  auto bad_t = lasa_like(5);
  bad_t[1].value = Eigen::MatrixXd::Zero(1, 4);
  write_mat(dir / "t.mat", {lasa_like(5), bad_t});
  expect_error([&] { load_lasa(dir / "t.mat"); }, {"t.mat: demo 2: field 't' is 1 x 4"});

  auto bad_vel = lasa_like(5);
  bad_vel[2].value = Eigen::MatrixXd::Zero(3, 5);
  write_mat(dir / "vel.mat", {bad_vel});
  expect_error([&] { load_lasa(dir / "vel.mat"); }, {"vel.mat: demo 1: field 'vel' is 3 x 5"});

  auto no_t = lasa_like(5);
  no_t.erase(no_t.begin() + 1);
  write_mat(dir / "no_t.mat", {no_t});
  expect_error([&] { load_lasa(dir / "no_t.mat"); }, {"no_t.mat: demo 1: has no field 't'"});
  EXPECT_NO_THROW(load_letters(dir / "no_t.mat"));  // letters have no t

  auto no_pos = lasa_like(5);
  no_pos.erase(no_pos.begin());
  write_mat(dir / "no_pos.mat", {no_pos});
  expect_error([&] { load_lasa(dir / "no_pos.mat"); }, {"no_pos.mat: demo 1", "'pos'"});
}

TEST(LoadMat, InvalidValuesAreCaughtByValidation) {
  ScratchDir dir;
  auto with_nan = lasa_like(5);
  with_nan[0].value(1, 3) = std::numeric_limits<double>::quiet_NaN();
  write_mat(dir / "nan.mat", {lasa_like(5), with_nan});
  expect_error([&] { load_lasa(dir / "nan.mat"); },
               {"nan.mat", "demo 2 (nan.mat demo 2): row 4: position[2] is NaN"});
  // Two samples after sub-sampling by 3 of 5.
  MatOptions options;
  options.subsample = 3;
  write_mat(dir / "short.mat", {lasa_like(5)});
  expect_error([&] { load_lasa(dir / "short.mat", options); }, {"short.mat", "2 samples"});
  // Non-increasing t, velocities recomputed.
  auto flat_t = lasa_like(5);
  flat_t[1].value(0, 2) = flat_t[1].value(0, 1);
  write_mat(dir / "flat.mat", {flat_t});
  options = MatOptions{};
  options.velocity = MatOptions::Velocity::central_differences;
  expect_error([&] { load_lasa(dir / "flat.mat", options); }, {"flat.mat", "row 3", "strictly"});
}

}  // namespace
}  // namespace mimic
