// Atomic file replacement through a temporary file and a rename (see atomic_file.hpp).
#include "core/common/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <string>
#include <system_error>

#include "core/common/error.hpp"

namespace mimic {
namespace {

std::filesystem::path temporary_path_for(const std::filesystem::path& path) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(static_cast<long long>(::getpid()));
  return tmp;
}

void remove_quietly(const std::filesystem::path& path) noexcept {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw Error("cannot write '" + path.string() + "': " + what, ErrorKind::io);
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  write_file_atomically(path, [contents](std::ostream& out) {
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  });
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& writer) {
  if (path.empty()) throw Error("cannot write a file with an empty path", ErrorKind::io);
  const std::filesystem::path tmp = temporary_path_for(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) fail(path, "cannot create the temporary file '" + tmp.string() + "'");
    try {
      writer(out);
    } catch (...) {
      out.close();
      remove_quietly(tmp);
      throw;
    }
    out.flush();
    if (!out) {
      out.close();
      remove_quietly(tmp);
      fail(path, "writing the temporary file '" + tmp.string() + "' failed");
    }
    out.close();
    if (!out) {
      remove_quietly(tmp);
      fail(path, "closing the temporary file '" + tmp.string() + "' failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    fail(path, "renaming '" + tmp.string() + "' into place failed: " + ec.message());
  }
}

}  // namespace mimic
