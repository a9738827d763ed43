// LASA and letters MAT-file loaders on libmatio (see mat_loader.hpp).
//
// Ownership with matio: Mat_Open's mat_t is closed by MatFile, the variable read by
// Mat_VarRead is freed by MatVar; cells (Mat_VarGetCell) and struct fields
// (Mat_VarGetStructFieldByName) are borrowed from it and never freed separately.
#include "core/data/mat_loader.hpp"

#include <matio.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <unordered_set>

#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/data/mat_structure.hpp"
#include "core/data/validate.hpp"
#include "core/signal/differentiation.hpp"

namespace mimic {
namespace {

struct MatCloser {
  void operator()(mat_t* mat) const noexcept { Mat_Close(mat); }
};
struct VarFreer {
  void operator()(matvar_t* var) const noexcept { Mat_VarFree(var); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

enum class TimeSource { field_t, letters_step };

bool strictly_increasing(const Eigen::VectorXd& t) {
  for (Eigen::Index k = 1; k < t.size(); ++k) {
    if (!(t(k) > t(k - 1))) return false;  // also false for NaN
  }
  return true;
}

std::size_t element_count(const matvar_t* var) {
  if (var->rank < 1 || var->dims == nullptr) return 0;
  std::size_t n = 1;
  for (int i = 0; i < var->rank; ++i) n *= var->dims[i];
  return n;
}

std::string shape_of(const matvar_t* var) {
  if (var->rank < 1 || var->dims == nullptr) return "empty";
  std::string s;
  for (int i = 0; i < var->rank; ++i) {
    if (i > 0) s += " x ";
    s += std::to_string(var->dims[i]);
  }
  return s;
}

const char* class_name(matio_classes c) {
  switch (c) {
    case MAT_C_CELL:
      return "cell";
    case MAT_C_STRUCT:
      return "struct";
    case MAT_C_CHAR:
      return "char";
    case MAT_C_DOUBLE:
      return "double";
    case MAT_C_SINGLE:
      return "single";
    case MAT_C_EMPTY:
      return "empty";
    default:
      return "non-double numeric";
  }
}

class MatReader {
 public:
  MatReader(const std::filesystem::path& path, const MatOptions& options, TimeSource time)
      : path_(path),
        file_(path.string()),
        name_(path.filename().string()),
        options_(options),
        time_(time) {}

  DemoSet read() {
    check_options();
    MatFile mat = open();
    MatVar demos(Mat_VarRead(mat.get(), "demos"));
    if (!demos) {
      fail("has no variable 'demos' (expected a 1 x N cell array of structs; variables: " +
           variable_names(mat.get()) + ")");
    }
    if (demos->class_type != MAT_C_CELL) {
      fail("'demos' is a " + std::string(class_name(demos->class_type)) + " " +
           shape_of(demos.get()) + " (expected a 1 x N cell array of structs)");
    }
    const std::size_t count = element_count(demos.get());
    if (count == 0) fail("'demos' is an empty cell array (expected at least one demo)");

    std::vector<int> selection = options_.demos;
    if (selection.empty()) {
      for (std::size_t i = 1; i <= count; ++i) selection.push_back(static_cast<int>(i));
    }
    std::unordered_set<int> seen;
    for (int index : selection) {
      if (index < 1 || static_cast<std::size_t>(index) > count) {
        throw Error(file_ + ": demo " + std::to_string(index) + " requested but " + name_ +
                    " has " + std::to_string(count) + " (valid: 1.." + std::to_string(count) + ")");
      }
      if (!seen.insert(index).second) {
        throw Error(file_ + ": demo " + std::to_string(index) + " requested twice");
      }
    }

    DemoSet set;
    set.source = file_;
    for (int index : selection) {
      const matvar_t* cell = Mat_VarGetCell(demos.get(), index - 1);
      set.demos.push_back(read_demo(cell, index));
    }
    validate_demo_set(set, file_);
    return set;
  }

 private:
  [[noreturn]] void fail(const std::string& what, ErrorKind kind = ErrorKind::argument) const {
    throw Error(file_ + ": " + what, kind);
  }
  [[noreturn]] void fail_demo(int index, const std::string& what) const {
    fail("demo " + std::to_string(index) + ": " + what);
  }

  void check_options() const {
    if (options_.subsample < 1) {
      fail("subsample = " + std::to_string(options_.subsample) + " (expected >= 1)");
    }
  }

  MatFile open() const {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) fail("file not found", ErrorKind::io);
    if (std::filesystem::is_directory(path_, ec)) {
      fail("is a directory (expected a MAT-file)", ErrorKind::io);
    }
    check_input_file(path_, kMaxDataBytes, "MAT-file");  // before opening: a FIFO would block
    if (std::filesystem::file_size(path_, ec) == 0 && !ec)
      fail("is empty (0 bytes; expected a MAT-file)", ErrorKind::io);
    check_mat_structure(path_);  // every size against the file's, before libmatio trusts them
    if (!std::ifstream(path_, std::ios::binary)) {
      fail("cannot open the file for reading", ErrorKind::io);
    }
    MatFile mat(Mat_Open(file_.c_str(), MAT_ACC_RDONLY));
    if (!mat) fail("not a MAT-file (libmatio cannot open it)", ErrorKind::io);
    // matio falls back to MAT v4 for files without a v5 header (a truncated file opens that
    // way); v4 cannot hold cell arrays, so such a file is not a dataset.
    if (Mat_GetVersion(mat.get()) == MAT_FT_MAT4) {
      fail(
          "not a MATLAB 5 or 7.3 MAT-file (libmatio reads it only as MAT v4, which cannot "
          "hold the 'demos' cell array)",
          ErrorKind::io);
    }
    return mat;
  }

  static std::string variable_names(mat_t* mat) {
    std::string names;
    Mat_Rewind(mat);
    int listed = 0;
    while (matvar_t* info = Mat_VarReadNextInfo(mat)) {
      const MatVar owned(info);
      if (listed == 10) {
        names += ", ...";
        break;
      }
      if (listed > 0) names += ", ";
      names += info->name != nullptr ? info->name : "?";
      ++listed;
    }
    return names.empty() ? "none" : names;
  }

  // A real double matrix field, or nullptr if the field is absent. Throws if it exists
  // but is not a real double matrix.
  const matvar_t* double_field(const matvar_t* demo, int index, const char* name) const {
    const matvar_t* f = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(demo), name, 0);
    if (f == nullptr) return nullptr;
    if (element_count(f) == 0) return f;  // empty: the caller decides
    if (f->class_type != MAT_C_DOUBLE || f->isComplex || f->rank != 2 || f->data == nullptr ||
        f->data_type != MAT_T_DOUBLE || f->data_size != static_cast<int>(sizeof(double))) {
      fail_demo(index, "field '" + std::string(name) + "' is a " +
                           std::string(f->isComplex ? "complex " : "") + class_name(f->class_type) +
                           " " + shape_of(f) + " (expected a real double matrix)");
    }
    return f;
  }

  Demonstration read_demo(const matvar_t* cell, int index) const {
    if (cell == nullptr || cell->class_type != MAT_C_STRUCT) {
      const std::string found = cell == nullptr ? std::string("missing")
                                : cell->class_type == MAT_C_EMPTY
                                    ? std::string("empty")
                                    : std::string("a ") + class_name(cell->class_type);
      fail_demo(index, "is " + found + ", not a struct (expected a struct with fields pos, vel" +
                           (time_ == TimeSource::field_t ? ", t" : "") +
                           "; is the file truncated?)");
    }
    if (element_count(cell) != 1) {
      fail_demo(index, "is a " + shape_of(cell) + " struct array (expected 1 x 1)");
    }
    const matvar_t* pos = double_field(cell, index, "pos");
    if (pos == nullptr || element_count(pos) == 0) {
      fail_demo(
          index,
          "has no field 'pos', or it is empty or cannot be read (expected a D x T double matrix)");
    }
    const auto D = static_cast<Eigen::Index>(pos->dims[0]);
    const auto T = static_cast<Eigen::Index>(pos->dims[1]);
    const Eigen::Map<const Eigen::MatrixXd> position(static_cast<const double*>(pos->data), D, T);

    Eigen::VectorXd t(T);
    if (time_ == TimeSource::field_t) {
      const matvar_t* tf = double_field(cell, index, "t");
      if (tf == nullptr)
        fail_demo(index, "has no field 't', or it cannot be read (expected 1 x " +
                             std::to_string(T) + ")");
      if (element_count(tf) != static_cast<std::size_t>(T) ||
          (tf->dims[0] != 1 && tf->dims[1] != 1)) {
        fail_demo(index, "field 't' is " + shape_of(tf) + " (expected 1 x " + std::to_string(T) +
                             ", one time per column of pos)");
      }
      t = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(tf->data), T);
    } else {
      for (Eigen::Index k = 0; k < T; ++k) t(k) = static_cast<double>(k) * kLettersDt;
    }

    const matvar_t* vel = double_field(cell, index, "vel");
    const bool have_vel = vel != nullptr && element_count(vel) > 0;
    if (have_vel && (static_cast<Eigen::Index>(vel->dims[0]) != D ||
                     static_cast<Eigen::Index>(vel->dims[1]) != T)) {
      fail_demo(index, "field 'vel' is " + shape_of(vel) + " (expected " + shape_of(pos) +
                           ", the shape of pos)");
    }

    // Sub-sampling: keep samples 0, k, 2k, ...
    const Eigen::Index k = options_.subsample;
    const Eigen::Index kept = (T + k - 1) / k;
    Demonstration demo;
    demo.t.resize(kept);
    demo.position.resize(D, kept);
    for (Eigen::Index j = 0; j < kept; ++j) {
      demo.t(j) = t(j * k);
      demo.position.col(j) = position.col(j * k);
    }
    if (have_vel && options_.velocity == MatOptions::Velocity::automatic) {
      const Eigen::Map<const Eigen::MatrixXd> velocity(static_cast<const double*>(vel->data), D, T);
      demo.velocity.resize(D, kept);
      for (Eigen::Index j = 0; j < kept; ++j) demo.velocity.col(j) = velocity.col(j * k);
    } else if (strictly_increasing(demo.t)) {
      demo.velocity = central_differences(demo.position, demo.t);
    } else {
      // Bad times: validate_demo_set below names the row; no velocity can be computed.
      demo.velocity = Eigen::MatrixXd::Zero(D, kept);
    }
    demo.label = name_ + " demo " + std::to_string(index);
    return demo;
  }

  std::filesystem::path path_;
  std::string file_;
  std::string name_;
  const MatOptions& options_;
  TimeSource time_;
};

}  // namespace

DemoSet load_lasa(const std::filesystem::path& path, const MatOptions& options) {
  return MatReader(path, options, TimeSource::field_t).read();
}

DemoSet load_letters(const std::filesystem::path& path, const MatOptions& options) {
  return MatReader(path, options, TimeSource::letters_step).read();
}

}  // namespace mimic
