#include "core/runtime/run_folder.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "core/common/atomic_file.hpp"
#include "core/common/error.hpp"

namespace mimic {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPipelineHeader = "# Fully resolved pipeline written by mimic";

/// A fresh, private (0700) folder "<parent>/.<name>.<what>-XXXXXX".
fs::path fresh_folder(const fs::path& target, const char* what) {
  std::string name(".");  // appended piece by piece (GCC 12 warns, wrongly, on "." + string)
  name.append(target.filename().string()).append(".").append(what).append("-XXXXXX");
  std::string templ = (target.parent_path() / name).string();
  if (!::mkdtemp(templ.data()))
    throw Error(
        target.string() + ": cannot create a folder beside it for the run: " + std::strerror(errno),
        ErrorKind::io);
  return templ;
}

void sync_folder(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

bool is_run_folder(const fs::path& dir) {
  std::ifstream in(dir / "pipeline.toml");
  std::string first;
  return in && std::getline(in, first) && first.rfind(kPipelineHeader, 0) == 0;
}

fs::path run_folder_target(const fs::path& target) {
  std::error_code ec;
  fs::path t = fs::absolute(target, ec).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();  // "runs/x/"
  return t;
}

RunFolder::RunFolder(const fs::path& target) {
  if (target.empty()) throw Error("the run folder's path is empty", ErrorKind::io);
  std::error_code ec;
  target_ = run_folder_target(target);
  // Never the working directory or a folder holding it: swapping it out would remove what the
  // user is working in.
  const fs::path cwd = fs::current_path(ec).lexically_normal();
  if (!ec) {
    const auto rel = cwd.lexically_relative(target_);
    if (!rel.empty() && *rel.begin() != "..")
      throw Error(
          target.string() + ": is the working directory or holds it; choose a run folder inside it",
          ErrorKind::io);
  }
  check_replaceable(target);
  fs::create_directories(target_.parent_path(), ec);
  if (ec)
    throw Error(target_.parent_path().string() + ": cannot create the folder: " + ec.message(),
                ErrorKind::io);
  path_ = fresh_folder(target_, "incomplete");
}

void RunFolder::check_replaceable(const fs::path& shown) const {
  std::error_code ec;
  const auto status = fs::symlink_status(target_, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status))
      throw Error(shown.string() + ": exists and is not a folder; choose another run folder",
                  ErrorKind::io);
    if (!fs::is_empty(target_, ec) && !is_run_folder(target_))
      throw Error(shown.string() +
                      ": exists and is not a mimic run folder (no pipeline.toml written by "
                      "mimic), so it is not replaced; choose another run folder or empty it",
                  ErrorKind::io);
  }
}

void RunFolder::commit() {
  // Again at the end: something else may have appeared under the name during the run.
  try {
    check_replaceable(target_);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + "; the run is in " + path_.string(), ErrorKind::io);
  }
  // mkdtemp made it 0700; a run folder is as readable as any other folder the user creates.
  ::chmod(path_.c_str(), static_cast<mode_t>(default_file_mode(0777)));
  sync_folder(path_);
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    if (::rename(path_.c_str(), target_.c_str()) != 0)
      throw Error(target_.string() + ": cannot put the run in place (" + std::strerror(errno) +
                      "); it is in " + path_.string(),
                  ErrorKind::io);
  } else if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) ==
             0) {
    fs::remove_all(path_, ec);  // now the previous run
  } else {
    // No atomic exchange here: the previous run goes aside first, whole, then the new one in.
    const fs::path aside = fresh_folder(target_, "replaced");
    if (::rename(target_.c_str(), aside.c_str()) != 0 ||
        ::rename(path_.c_str(), target_.c_str()) != 0)
      throw Error(target_.string() + ": cannot put the run in place (" + std::strerror(errno) +
                      "); it is in " + path_.string() + ", and the previous run in " +
                      aside.string() + " if it is not under the name",
                  ErrorKind::io);
    fs::remove_all(aside, ec);
  }
  sync_folder(target_.parent_path());
  path_ = target_;
}

bool RunFolder::abandon() noexcept {
  std::error_code ec;
  if (path_ == target_) return true;
  if (fs::is_empty(path_, ec) && !ec) {
    fs::remove(path_, ec);
    return false;
  }
  return true;
}

}  // namespace mimic
