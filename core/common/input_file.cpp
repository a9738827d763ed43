#include "core/common/input_file.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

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
  const char* env = std::getenv("MIMIC_MAX_INPUT_BYTES");
  if (env == nullptr || *env == '\0') return bytes;
  // Digits only (strtoull would take "-5" as 2^64 - 5), at most 10^18.
  std::uintmax_t v = 0;
  const std::string text(env);
  const bool digits =
      text.size() <= 18 && text.find_first_not_of("0123456789") == std::string::npos;
  if (digits) v = std::stoull(text);
  if (!digits || v == 0)
    throw Error("MIMIC_MAX_INPUT_BYTES = \"" + text.substr(0, 40) +
                "\": expected a positive number of bytes (at most 18 digits)");
  return v;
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
  // Read at most the limit, also where the size said less (files under /proc report 0).
  const std::uintmax_t max = input_limit(limit);
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max)
      throw Error(path.string() + ": over the limit of " + mebibytes(max) + " for a " + what +
                      " (MIMIC_MAX_INPUT_BYTES raises it)",
                  ErrorKind::io);
  }
  if (in.bad()) throw Error(path.string() + ": could not be read", ErrorKind::io);
  return text;
}

}  // namespace mimic
