#include "core/runtime/step_files.hpp"

#include <charconv>
#include <cmath>
#include <ostream>
#include <sstream>
#include <string>

#include <sys/statvfs.h>

#include "core/common/error.hpp"

namespace mimic {

namespace {

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// A row assembled in a fixed buffer: numbers by std::to_chars (shortest round trip, no locale,
/// no allocation), written to the stream in pieces of at most the buffer.
class Row {
 public:
  explicit Row(std::ostream& out) : out_(out) {}
  void first(int64_t v) { put(v); }
  void integer(int64_t v) {
    comma();
    put(v);
  }
  /// ",v", or "," alone where v is not finite.
  void number(double v) {
    comma();
    if (std::isfinite(v)) put(v);
  }
  void end() {
    room();
    text_[size_++] = '\n';
    out_.write(text_, static_cast<std::streamsize>(size_));
    size_ = 0;
  }

 private:
  static constexpr std::size_t kField = 40;  ///< more than a comma and any number's text
  void room() {
    if (size_ + kField > sizeof text_) {
      out_.write(text_, static_cast<std::streamsize>(size_));
      size_ = 0;
    }
  }
  void comma() {
    room();
    text_[size_++] = ',';
  }
  template <class T>
  void put(T v) {
    const auto r = std::to_chars(text_ + size_, text_ + size_ + kField - 1, v);
    size_ = static_cast<std::size_t>(r.ptr - text_);
  }
  std::ostream& out_;
  char text_[1024];
  std::size_t size_ = 0;
};

void row_start(Row& row, const StepRecord& s) {
  row.first(static_cast<int64_t>(s.attempt) + 1);
  row.integer(s.step);
  row.number(s.t);
}

/// The path of reproductions.csv in `run_dir`, once `bytes` are known to fit in the space free
/// there (refused otherwise, instead of filling the disk).
std::filesystem::path with_room_for(const std::filesystem::path& run_dir, double bytes) {
  struct statvfs fs {};
  if (::statvfs(run_dir.c_str(), &fs) == 0) {  // unknown: the writes will tell
    const double free = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
    if (bytes > free) {
      std::ostringstream m;
      m.precision(3);
      m << "[reproduction] steps: the rows of reproductions.csv and joints.csv need at least "
        << bytes / double(1 << 30) << " GiB, more than the " << free / double(1 << 30)
        << " GiB free in " << run_dir.parent_path().string() << "; use fewer steps or starts";
      throw Error(m.str(), ErrorKind::io);
    }
  }
  return run_dir / "reproductions.csv";
}

/// At least 8 bytes a field (a comma and seven characters; real rows hold about 20).
double least_bytes(double rows, int dim, const RobotJoints* joints) {
  const double fields =
      5.0 + 2.0 * dim + (joints ? 3.0 + static_cast<double>(joints->joints.size()) : 0.0);
  return 8.0 * fields * rows;
}

[[noreturn]] void write_failed(const AtomicFile& file) {
  throw Error("cannot write '" + file.path().string() + "' (the disk is full, or failing)",
              ErrorKind::io);
}

}  // namespace

StepFiles::StepFiles(const std::filesystem::path& run_dir, int dim, const RobotJoints* joints,
                     double rows)
    : dim_(dim), reproductions_(with_room_for(run_dir, least_bytes(rows, dim, joints))) {
  std::ostream& r = reproductions_.stream();
  r << "attempt,step,t";
  for (int d = 1; d <= dim; ++d) r << ",x" << d;
  for (int d = 1; d <= dim; ++d) r << ",v" << d;
  r << ",kp,log_likelihood\n";
  if (joints) {
    joints_.emplace(run_dir / "joints.csv");
    std::ostream& j = joints_->stream();
    j << "attempt,step,t";
    for (const auto& joint : joints->joints) j << ',' << csv_field(joint.name);
    j << '\n';
  }
}

void StepFiles::record(const StepRecord& s) {
  Row r(reproductions_.stream());
  row_start(r, s);
  for (int d = 0; d < dim_ && d < s.dim; ++d) r.number(s.position[d]);
  for (int d = 0; d < dim_ && d < s.dim; ++d) r.number(s.velocity[d]);
  r.number(s.kp);
  r.number(s.log_likelihood);
  r.end();
  if (!reproductions_.stream()) write_failed(reproductions_);
  if (joints_ && s.joints) {
    Row j(joints_->stream());
    row_start(j, s);
    for (int q = 0; q < s.dof; ++q) j.number(s.joints[q]);
    j.end();
    if (!joints_->stream()) write_failed(*joints_);
  }
}

void StepFiles::commit() {
  reproductions_.commit();
  if (joints_) joints_->commit();
}

}  // namespace mimic
