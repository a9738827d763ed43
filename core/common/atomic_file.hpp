// Atomic file replacement: write everything to a temporary file beside the target, then
// rename it into place, so a reader never sees a half-written model, CSV or metrics file
// (architecture notes: "written to a temporary file and renamed into place").
//
// The temporary file is "<name>.tmp.XXXXXX" in the target's folder (same file system, so
// std::filesystem::rename is atomic on POSIX), created by mkstemp (O_CREAT | O_EXCL: a name no
// one can have planted, nor a symbolic link followed). Every write is checked (a full disk is
// an error naming the file, not a short file) and the data are fsynced before the rename. On
// any failure the temporary file is removed and mimic::Error (kind io) is thrown naming the
// target path; the target is then untouched.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string_view>

namespace mimic {

/// 0666 less the process's umask: the mode a new file gets (read without changing the umask
/// where the kernel can tell it, /proc/self/status; else set and restored, which is not safe
/// against another thread creating a file at that instant). `base` is 0666 or 0777.
unsigned default_file_mode(unsigned base = 0666);

/// A file written as it goes and put in place whole (the same temporary file, checks and
/// rename as write_file_atomically): stream() takes the contents, commit() fsyncs and renames.
/// Destroyed without commit(), the temporary file is removed and the target untouched. For a
/// file too large to hold in memory first (reproductions.csv of a long run).
class AtomicFile {
 public:
  /// Creates the temporary file beside `path`. Throws mimic::Error (io).
  explicit AtomicFile(std::filesystem::path path, int mode = -1);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream();
  /// Throws mimic::Error (io) naming the target if a write failed (a full disk) or the rename
  /// does; the temporary file is then removed.
  void commit();
  const std::filesystem::path& path() const { return path_; }

 private:
  struct Open;
  std::filesystem::path path_;
  int mode_;
  std::unique_ptr<Open> open_;
};

/// Replaces `path` with `contents` atomically. Throws mimic::Error (io) on failure. The file
/// gets 0666 less the umask, or `mode` when given (0600: for the user alone).
void write_file_atomically(const std::filesystem::path& path, std::string_view contents,
                           int mode = -1);

/// Streaming variant: `writer` writes the contents to the stream it is given (opened in
/// binary mode). If `writer` throws, the temporary file is removed and the exception
/// propagates unchanged; if the stream ends up in a failed state, mimic::Error (io) is thrown.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& writer, int mode = -1);

}  // namespace mimic
