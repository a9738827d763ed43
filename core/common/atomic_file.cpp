// Atomic file replacement through a temporary file and a rename (see atomic_file.hpp).
#include "core/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "core/common/error.hpp"

namespace mimic {
namespace atomic_file_detail {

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

}  // namespace atomic_file_detail

using namespace atomic_file_detail;

unsigned default_file_mode(unsigned base) {
  // The kernel states the umask in /proc/self/status ("Umask:\t0022", Linux >= 4.7).
  if (std::FILE* f = std::fopen("/proc/self/status", "re")) {
    char line[256];
    unsigned mask = 0;
    bool found = false;
    while (!found && std::fgets(line, sizeof line, f))
      found = std::sscanf(line, "Umask: %o", &mask) == 1;
    std::fclose(f);
    if (found) return base & ~mask;
  }
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return base & ~static_cast<unsigned>(mask);
}

struct AtomicFile::Open {
  explicit Open(int descriptor, std::filesystem::path temporary)
      : fd(descriptor), tmp(std::move(temporary)), buffer(fd), out(&buffer) {}
  int fd;
  std::filesystem::path tmp;
  FdBuffer buffer;
  std::ostream out;
};

AtomicFile::AtomicFile(std::filesystem::path path, int mode) : path_(std::move(path)), mode_(mode) {
  if (path_.empty()) throw Error("cannot write a file with an empty path", ErrorKind::io);
  // A fresh name that no one can have planted: mkstemp opens it O_CREAT | O_EXCL (which also
  // refuses a symbolic link in its place), mode 0600.
  std::string name = path_.string() + ".tmp.XXXXXX";
  const int fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0)
    fail(path_, std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
  try {
    open_ = std::make_unique<Open>(fd, std::filesystem::path(name));
  } catch (...) {
    ::close(fd);
    remove_quietly(name);
    throw;
  }
}

AtomicFile::~AtomicFile() {
  if (!open_) return;
  ::close(open_->fd);
  remove_quietly(open_->tmp);
}

std::ostream& AtomicFile::stream() {
  if (!open_) throw Error("'" + path_.string() + "' is already written", ErrorKind::internal);
  return open_->out;
}

void AtomicFile::commit() {
  if (!open_) throw Error("'" + path_.string() + "' is already written", ErrorKind::internal);
  const std::unique_ptr<Open> f = std::move(open_);
  auto give_up = [&](const std::string& what) {
    ::close(f->fd);
    remove_quietly(f->tmp);
    fail(path_, what);
  };
  f->out.flush();
  if (!f->out || f->buffer.error() != 0)
    give_up("writing '" + f->tmp.string() +
            "' failed: " + std::strerror(f->buffer.error() != 0 ? f->buffer.error() : EIO));
  // The permissions a new file gets, and the data on disk before the name points at it.
  ::fchmod(f->fd,
           static_cast<mode_t>(mode_ >= 0 ? static_cast<unsigned>(mode_) : default_file_mode()));
  if (::fsync(f->fd) != 0)
    give_up("writing '" + f->tmp.string() + "' to disk failed: " + std::strerror(errno));
  if (::close(f->fd) != 0) {
    remove_quietly(f->tmp);
    fail(path_, "closing '" + f->tmp.string() + "' failed: " + std::strerror(errno));
  }
  std::error_code ec;
  std::filesystem::rename(f->tmp, path_, ec);
  if (ec) {
    remove_quietly(f->tmp);
    fail(path_, "renaming '" + f->tmp.string() + "' into place failed: " + ec.message());
  }
}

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
  AtomicFile file(path, mode);
  writer(file.stream());  // a writer that throws: ~AtomicFile removes the temporary file
  file.commit();
}

}  // namespace mimic
