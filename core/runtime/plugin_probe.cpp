#include "core/runtime/plugin_probe.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"
#include "core/runtime/plugin_library.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

void write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

/// The child: opens files[from..] in order, reporting "B k" before and "O k" or "E k message"
/// after each, then leaves without running the parent's exit handlers.
[[noreturn]] void child(const std::vector<fs::path>& files, std::size_t from,
                        const PluginLoadOptions& options, int fd) {
  for (std::size_t k = from; k < files.size(); ++k) {
    write_all(fd, "B " + std::to_string(k) + "\n");
    std::string line;
    try {
      load_library(files[k], options);
      line = "O " + std::to_string(k) + "\n";
    } catch (const std::exception& e) {
      std::string message = e.what();
      for (char& c : message)
        if (c == '\n' || c == '\r') c = ' ';
      line = "E " + std::to_string(k) + " " + message + "\n";
    } catch (...) {
      line = "E " + std::to_string(k) + " unknown exception while loading\n";
    }
    write_all(fd, line);
  }
  ::_exit(0);
}

std::string what_happened(int status) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = ::strsignal(sig);
    return "crashed (signal " + std::to_string(sig) + ", " + (name ? name : "?") +
           ") while being opened";
  }
  if (WIFEXITED(status))
    return "ended the process (exit status " + std::to_string(WEXITSTATUS(status)) +
           ") while being opened";
  return "stopped the process while being opened";
}

std::vector<std::string> probe_in_children(const std::vector<fs::path>& files,
                                           const PluginLoadOptions& options);

/// The probe's memory (see plugin_probe.hpp): the libraries a child opened and validated, by
/// canonical path, device, inode, size and modification and change times. One line each.
class ProbeCache {
 public:
  explicit ProbeCache(fs::path path) : path_(std::move(path)) {
    if (path_.empty()) return;
    struct stat st {};
    // Trusted only as far as the plugins are: the user's or root's, writable by no one else.
    if (::stat(path_.c_str(), &st) != 0 || (st.st_mode & (S_IWGRP | S_IWOTH)) != 0 ||
        (st.st_uid != ::geteuid() && st.st_uid != 0))
      return;
    std::ifstream in(path_);
    for (std::string line; std::getline(in, line) && entries_.size() < 4096;)
      entries_.push_back(line);
  }
  bool holds(const fs::path& file) const {
    const std::string key = key_of(file);
    return !key.empty() && std::find(entries_.begin(), entries_.end(), key) != entries_.end();
  }
  void remember(const fs::path& file) {
    const std::string key = key_of(file);
    if (key.empty() || holds(file)) return;
    entries_.push_back(key);
    changed_ = true;
  }
  void save() const noexcept {
    if (!changed_ || path_.empty()) return;
    try {
      std::error_code ec;
      fs::create_directories(path_.parent_path(), ec);
      std::string text;
      // The newest entries last; an old one for a file that changed simply never matches again.
      const std::size_t from = entries_.size() > 1024 ? entries_.size() - 1024 : 0;
      for (std::size_t k = from; k < entries_.size(); ++k) text += entries_[k] + "\n";
      write_file_atomically(path_, text, 0600);  // trusted only if no one else may write it
    } catch (...) {  // a cache that cannot be written costs a probe next time, nothing else
    }
  }

 private:
  static std::string key_of(const fs::path& file) {
    std::error_code ec;
    const fs::path canonical = fs::canonical(file, ec);
    struct stat st {};
    if (ec || ::stat(canonical.c_str(), &st) != 0) return "";
    return std::to_string(st.st_dev) + " " + std::to_string(st.st_ino) + " " +
           std::to_string(st.st_size) + " " + std::to_string(st.st_mtim.tv_sec) + "." +
           std::to_string(st.st_mtim.tv_nsec) + " " + std::to_string(st.st_ctim.tv_sec) + "." +
           std::to_string(st.st_ctim.tv_nsec) + " " + canonical.string();
  }
  fs::path path_;
  std::vector<std::string> entries_;
  bool changed_ = false;
};

}  // namespace

fs::path default_probe_cache() {
  if (const char* env = std::getenv("MIMIC_PLUGIN_PROBE_CACHE"))
    return std::string_view(env) == "off" ? fs::path() : fs::path(env);
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    return fs::path(xdg) / "mimic" / "probed-plugins";
  if (const char* home = std::getenv("HOME"); home && *home)
    return fs::path(home) / ".cache" / "mimic" / "probed-plugins";
  return {};
}

std::vector<std::string> probe_libraries(const std::vector<fs::path>& all_files,
                                         const PluginLoadOptions& options) {
  std::vector<std::string> all_results(all_files.size());
  ProbeCache cache(options.probe_cache);
  std::vector<fs::path> files;
  std::vector<std::size_t> index;  // of each file to probe in all_files
  for (std::size_t k = 0; k < all_files.size(); ++k)
    if (!cache.holds(all_files[k])) {
      files.push_back(all_files[k]);
      index.push_back(k);
    }
  const std::vector<std::string> probed = probe_in_children(files, options);
  for (std::size_t k = 0; k < files.size(); ++k) {
    all_results[index[k]] = probed[k];
    if (probed[k].empty()) cache.remember(files[k]);
  }
  cache.save();
  return all_results;
}

namespace {

std::vector<std::string> probe_in_children(const std::vector<fs::path>& files,
                                           const PluginLoadOptions& options) {
  const auto quiet = options.probe_timeout;
  std::vector<std::string> result(files.size());
  std::vector<bool> done(files.size(), false);
  std::size_t next = 0;
  while (next < files.size()) {
    int fds[2];
    if (::pipe(fds) != 0) throw Error("plugin probe: cannot create a pipe", ErrorKind::io);
    std::fflush(nullptr);  // a library that exits in the child must not flush our buffers again
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(fds[0]);
      ::close(fds[1]);
      throw Error("plugin probe: cannot fork", ErrorKind::io);
    }
    if (pid == 0) {
      ::close(fds[0]);
      child(files, next, options, fds[1]);
    }
    ::close(fds[1]);
    std::string buffer;
    long current = -1;  // the library the child is opening
    bool timed_out = false;
    auto deadline = std::chrono::steady_clock::now() + quiet;
    for (;;) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      pollfd p{fds[0], POLLIN, 0};
      const int ready = left.count() <= 0 ? 0 : ::poll(&p, 1, static_cast<int>(left.count()));
      if (ready < 0 && errno == EINTR) continue;
      if (ready == 0) {
        timed_out = true;
        ::kill(pid, SIGKILL);
        break;
      }
      char chunk[4096];
      const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // the child closed its end: done or dead
      buffer.append(chunk, static_cast<std::size_t>(n));
      std::size_t eol;
      while ((eol = buffer.find('\n')) != std::string::npos) {
        const std::string line = buffer.substr(0, eol);
        buffer.erase(0, eol + 1);
        // A library may write into the pipe it inherited: a line that is not the child's own
        // is skipped.
        std::size_t k = files.size();
        if (line.size() < 3 || (line[0] != 'B' && line[0] != 'O' && line[0] != 'E') ||
            line[1] != ' ')
          continue;
        const auto parsed = std::from_chars(line.data() + 2, line.data() + line.size(), k);
        if (parsed.ec != std::errc() || k >= files.size()) continue;
        const std::size_t space = static_cast<std::size_t>(parsed.ptr - line.data());
        if (line[0] == 'B') {
          current = static_cast<long>(k);
          deadline = std::chrono::steady_clock::now() + quiet;  // each library its own time
        } else {
          done[k] = true;
          result[k] = line[0] == 'O' ? "" : space < line.size() ? line.substr(space + 1) : "";
          current = -1;
        }
      }
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (current >= 0 && !done[static_cast<std::size_t>(current)]) {
      const auto k = static_cast<std::size_t>(current);
      done[k] = true;
      result[k] = files[k].string() + ": " +
                  (timed_out ? "did not finish opening within " +
                                   std::to_string(quiet.count() / 1000.0).substr(0, 4) + " s"
                             : what_happened(status)) +
                  " (tried in a separate process; not loaded)";
    }
    // Go on after the last library the child finished (or failed on).
    std::size_t resume = next;
    while (resume < files.size() && done[resume]) ++resume;
    if (resume == next) {  // the child died before starting: report the first and move on
      result[next] = files[next].string() + ": " + what_happened(status) +
                     " (tried in a separate process; not loaded)";
      done[next] = true;
      ++resume;
    }
    next = resume;
  }
  return result;
}

}  // namespace

}  // namespace mimic
