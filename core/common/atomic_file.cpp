// Atomic file replacement through a temporary file and a rename (see atomic_file.hpp).
#include "core/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ostream>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {
namespace {

void remove_quietly(const std::filesystem::path& path) noexcept {
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
}

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw Error("cannot write '" + path.string() + "': " + what, ErrorKind::io);
}

/// An output stream buffer over a file descriptor that remembers the first write error
/// (ENOSPC on a full disk, EIO), so that it is reported instead of a short file.
class FdBuffer : public std::streambuf {
 public:
  explicit FdBuffer(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!flush_buffer()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

 private:
  bool flush_buffer() {
    const char* p = pbase();
    while (p < pptr()) {
      const ssize_t n = ::write(fd_, p, static_cast<std::size_t>(pptr() - p));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        if (error_ == 0) error_ = n < 0 ? errno : EIO;
        return false;
      }
      p += n;
    }
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return true;
  }
  int fd_;
  int error_ = 0;
  std::vector<char> buffer_;
};

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view contents, int mode) {
  write_file_atomically(
      path,
      [contents](std::ostream& out) {
        out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
      },
      mode);
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& writer, int mode) {
  if (path.empty()) throw Error("cannot write a file with an empty path", ErrorKind::io);
  // A fresh name that no one can have planted: mkstemp opens it O_CREAT | O_EXCL (which also
  // refuses a symbolic link in its place), mode 0600.
  std::string name = path.string() + ".tmp.XXXXXX";
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0)
    fail(path, std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
  const std::filesystem::path tmp(name);
  auto give_up = [&](const std::string& what) {
    ::close(fd);
    remove_quietly(tmp);
    fail(path, what);
  };
  FdBuffer buffer(fd);
  {
    std::ostream out(&buffer);
    try {
      writer(out);
    } catch (...) {
      ::close(fd);
      remove_quietly(tmp);
      throw;
    }
    out.flush();
    if (!out || buffer.error() != 0)
      give_up("writing '" + tmp.string() +
              "' failed: " + std::strerror(buffer.error() != 0 ? buffer.error() : EIO));
  }
  // The permissions a new file gets (0666 less the umask), and the data on disk before the
  // name points at it.
  if (mode >= 0) {
    ::fchmod(fd, static_cast<mode_t>(mode));
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
  }
  if (::fsync(fd) != 0)
    give_up("writing '" + tmp.string() + "' to disk failed: " + std::strerror(errno));
  if (::close(fd) != 0) {
    remove_quietly(tmp);
    fail(path, "closing '" + tmp.string() + "' failed: " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    fail(path, "renaming '" + tmp.string() + "' into place failed: " + ec.message());
  }
}

}  // namespace mimic
