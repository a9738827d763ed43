// CSV reading and writing of demonstration sets (see csv_loader.hpp).
#include "core/data/csv_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_set>
#include <vector>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/common/input_file.hpp"
#include "core/data/validate.hpp"
#include "core/signal/differentiation.hpp"

namespace mimic {
namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// Context for messages: "file:line".
struct Where {
  std::string file;
  long line = 0;
  std::string str() const { return file + ":" + std::to_string(line); }
};

[[noreturn]] void fail_at(const Where& w, const std::string& what) {
  throw Error(w.str() + ": " + what);
}

// One demo while it is being read.
struct PendingDemo {
  long long id = 0;
  long first_line = 0;
  long last_line = 0;
  std::vector<double> t;
  std::vector<double> values;  // per row: x1..xD[, v1..vD]
};

class CsvReader {
 public:
  /// named: the position columns may have any distinct names (load_named_csv).
  CsvReader(const std::filesystem::path& path, bool named) : path_(path), named_(named) {
    where_.file = path.string();
  }

  /// The names of the position columns, after read().
  std::vector<std::string> position_names() const {
    return {names_.begin() + 2, names_.begin() + 2 + dim_};
  }

  DemoSet read() {
    {
      std::error_code ec;
      if (std::filesystem::exists(path_, ec)) check_input_file(path_, kMaxDataBytes, "CSV file");
    }
    std::ifstream in(path_, std::ios::binary);
    if (!in) {
      throw Error(where_.file + ": cannot open the file for reading", ErrorKind::io);
    }
    std::string line;
    bool have_header = false;
    while (std::getline(in, line)) {
      ++where_.line;
      std::string_view view = trim(line);
      if (where_.line == 1 && view.substr(0, 3) == "\xEF\xBB\xBF") view = trim(view.substr(3));
      if (view.empty()) continue;
      if (!have_header) {
        parse_header(view);
        have_header = true;
      } else {
        parse_row(view);
      }
    }
    if (in.bad()) throw Error(where_.file + ": reading the file failed", ErrorKind::io);
    if (!have_header) {
      where_.line = std::max(where_.line, 1L);
      fail_at(where_, "bad header: the file is empty (expected 'demo,t,x1,...,xD')");
    }
    finish_demo();
    validate_demo_set(set_, where_.file);
    return std::move(set_);
  }

 private:
  void parse_header(std::string_view line) {
    names_.clear();
    for (std::string_view f : split_fields(line)) names_.emplace_back(f);
    if (named_) {
      parse_named_header(line);
      return;
    }
    const std::string expected =
        "expected 'demo,t,x1,...,xD' optionally followed by 'v1,...,vD', got '" +
        std::string(line) + "'";
    const std::size_t n = names_.size();
    if (n < 3) fail_at(where_, "bad header: too few columns (" + expected + ")");
    const std::size_t rest = n - 2;
    // D columns of positions, or D positions then D velocities: decide by the name of
    // column D + 3 (1-based) when rest is even.
    with_velocity_ = rest % 2 == 0 && names_[2 + rest / 2] == "v1";
    dim_ = static_cast<int>(with_velocity_ ? rest / 2 : rest);
    for (std::size_t c = 0; c < n; ++c) {
      std::string want;
      if (c == 0) {
        want = "demo";
      } else if (c == 1) {
        want = "t";
      } else if (c < 2 + static_cast<std::size_t>(dim_)) {
        want = std::string("x").append(std::to_string(c - 1));
      } else {
        want = std::string("v").append(std::to_string(c - 1 - dim_));
      }
      if (names_[c] != want) {
        fail_at(where_, "bad header: column " + std::to_string(c + 1) + " is '" + names_[c] +
                            "' but '" + want + "' was expected (" + expected + ")");
      }
    }
  }

  // 'demo,t,<name>,...': positions only, the names distinct and not empty.
  void parse_named_header(std::string_view line) {
    const std::string expected =
        "expected 'demo,t,' then one named column per coordinate, got '" + std::string(line) + "'";
    if (names_.size() < 3) fail_at(where_, "bad header: too few columns (" + expected + ")");
    if (names_[0] != "demo" || names_[1] != "t")
      fail_at(where_, "bad header: it must start with 'demo,t' (" + expected + ")");
    std::unordered_set<std::string> seen;
    for (std::size_t c = 2; c < names_.size(); ++c) {
      if (names_[c].empty())
        fail_at(where_, "bad header: column " + std::to_string(c + 1) + " has no name");
      if (!seen.insert(names_[c]).second)
        fail_at(where_, "bad header: column " + std::to_string(c + 1) + " ('" + names_[c] +
                            "') appears twice");
    }
    with_velocity_ = false;
    dim_ = static_cast<int>(names_.size() - 2);
  }

  std::string column(std::size_t c) const {
    return "column " + std::to_string(c + 1) + " ('" + names_[c] + "')";
  }

  double parse_number(std::string_view field, std::size_t c) const {
    double value = 0.0;
    const char* begin = field.data();
    const char* end = field.data() + field.size();
    if (!field.empty() && *begin == '+') ++begin;  // from_chars rejects a leading '+'
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (field.empty() || ec == std::errc::invalid_argument || ptr != end) {
      fail_at(where_, column(c) + ": '" + std::string(field) + "' is not a number");
    }
    if (ec == std::errc::result_out_of_range) {
      fail_at(where_, column(c) + ": '" + std::string(field) + "' is out of range");
    }
    if (!std::isfinite(value)) {
      fail_at(where_,
              column(c) + ": value is " + std::string(field) + " (expected a finite number)");
    }
    return value;
  }

  long long parse_id(std::string_view field) const {
    long long id = 0;
    const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), id);
    if (field.empty() || ec != std::errc() || ptr != field.data() + field.size()) {
      fail_at(where_, column(0) + ": '" + std::string(field) + "' is not an integer demo id");
    }
    return id;
  }

  void parse_row(std::string_view line) {
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.size() != names_.size()) {
      fail_at(where_, "expected " + std::to_string(names_.size()) +
                          " fields as in the header, got " + std::to_string(fields.size()));
    }
    const long long id = parse_id(fields[0]);
    if (!pending_ || id != pending_->id) {
      finish_demo();
      if (!seen_ids_.insert(id).second) {
        fail_at(where_, "demo " + std::to_string(id) +
                            " appears again after other demos (the rows of one demo must "
                            "be contiguous)");
      }
      pending_ = PendingDemo{};
      pending_->id = id;
      pending_->first_line = where_.line;
    }
    const double t = parse_number(fields[1], 1);
    if (!pending_->t.empty() && !(t > pending_->t.back())) {
      std::ostringstream s;
      s.precision(17);
      s << column(1) << ": t = " << t
        << " is not greater than the previous row's t = " << pending_->t.back()
        << " (expected strictly increasing times within demo " << id << ")";
      fail_at(where_, s.str());
    }
    pending_->t.push_back(t);
    for (std::size_t c = 2; c < fields.size(); ++c) {
      pending_->values.push_back(parse_number(fields[c], c));
    }
    pending_->last_line = where_.line;
  }

  // Turns the pending demo into a Demonstration (velocities by differences if absent).
  void finish_demo() {
    if (!pending_) return;
    PendingDemo& p = *pending_;
    const Eigen::Index T = static_cast<Eigen::Index>(p.t.size());
    if (T < kMinDemoSamples) {
      Where w = where_;
      w.line = p.first_line;
      fail_at(w, "demo " + std::to_string(p.id) + " (lines " + std::to_string(p.first_line) + "-" +
                     std::to_string(p.last_line) + ") has " + std::to_string(T) +
                     " samples (expected at least " + std::to_string(kMinDemoSamples) + ")");
    }
    const Eigen::Index D = dim_;
    const Eigen::Index per_row = with_velocity_ ? 2 * D : D;
    const Eigen::Map<const Eigen::MatrixXd> rows(p.values.data(), per_row, T);
    Demonstration demo;
    demo.t = Eigen::Map<const Eigen::VectorXd>(p.t.data(), T);
    demo.position = rows.topRows(D);
    demo.velocity = with_velocity_ ? Eigen::MatrixXd(rows.bottomRows(D))
                                   : central_differences(demo.position, demo.t);
    demo.label = path_.filename().string() + " demo " + std::to_string(p.id);
    set_.demos.push_back(std::move(demo));
    pending_.reset();
  }

  std::filesystem::path path_;
  bool named_ = false;
  Where where_;
  std::vector<std::string> names_;
  int dim_ = 0;
  bool with_velocity_ = false;
  std::optional<PendingDemo> pending_;
  std::unordered_set<long long> seen_ids_;
  DemoSet set_;
};

void append_number(std::string& out, double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw Error("write_csv: cannot format a number", ErrorKind::internal);
  out.append(buffer, ptr);
}

}  // namespace

DemoSet load_csv(const std::filesystem::path& path) {
  CsvReader reader(path, false);
  DemoSet set = reader.read();
  set.source = path.string();
  return set;
}

NamedDemoSet load_named_csv(const std::filesystem::path& path) {
  CsvReader reader(path, true);
  NamedDemoSet out{reader.read(), {}};
  out.set.source = path.string();
  out.columns = reader.position_names();
  return out;
}

void write_csv(const std::filesystem::path& path, const DemoSet& set) {
  validate_demo_set(set, set.source.empty() ? "write_csv(" + path.string() + ")" : set.source);
  const int D = set.dim();
  write_file_atomically(path, [&](std::ostream& out) {
    std::string header = "demo,t";
    for (int d = 1; d <= D; ++d) header += ",x" + std::to_string(d);
    for (int d = 1; d <= D; ++d) header += ",v" + std::to_string(d);
    out << header << '\n';
    std::string row;
    for (std::size_t i = 0; i < set.demos.size(); ++i) {
      const Demonstration& demo = set.demos[i];
      for (Eigen::Index k = 0; k < demo.length(); ++k) {
        row = std::to_string(i + 1);
        row += ',';
        append_number(row, demo.t(k));
        for (int d = 0; d < D; ++d) {
          row += ',';
          append_number(row, demo.position(d, k));
        }
        for (int d = 0; d < D; ++d) {
          row += ',';
          append_number(row, demo.velocity(d, k));
        }
        row += '\n';
        out << row;
      }
    }
  });
}

}  // namespace mimic
