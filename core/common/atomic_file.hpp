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
#include <string_view>

namespace mimic {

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
