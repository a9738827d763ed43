#include "core/common/input_file.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"

namespace mimic {

namespace {

std::string mebibytes(std::uintmax_t bytes) {
  std::ostringstream s;
  s.precision(3);
  s << static_cast<double>(bytes) / static_cast<double>(kMiB) << " MiB";
  return s.str();
}

}  // namespace

std::uintmax_t input_limit(std::uintmax_t bytes) {
  if (const char* env = std::getenv("MIMIC_MAX_INPUT_BYTES")) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(env, &end, 10);
    if (end != env && *end == '\0' && v > 0) return v;
  }
  return bytes;
}

void check_input_file(const std::filesystem::path& path, std::uintmax_t limit,
                      const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error(path.string() + ": no such file (expected a " + what + ")", ErrorKind::io);
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(
        path.string() + ": not a regular file (a directory, device or FIFO); expected a " + what,
        ErrorKind::io);
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path.string() + ": cannot read its size: " + ec.message(), ErrorKind::io);
  const std::uintmax_t max = input_limit(limit);
  if (size > max)
    throw Error(path.string() + ": " + mebibytes(size) + ", over the limit of " + mebibytes(max) +
                    " for a " + what + " (MIMIC_MAX_INPUT_BYTES raises it)",
                ErrorKind::io);
}

std::string read_input_file(const std::filesystem::path& path, std::uintmax_t limit,
                            const std::string& what) {
  check_input_file(path, limit, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": cannot open the " + what, ErrorKind::io);
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error(path.string() + ": could not be read", ErrorKind::io);
  return s.str();
}

}  // namespace mimic
