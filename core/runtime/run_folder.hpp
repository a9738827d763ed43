// A run folder that is whole or clearly incomplete (issue 14, item 4).
//
// Everything a run writes goes into a fresh private folder beside the target, created with
// mkdtemp as "<parent>/.<name>.incomplete-XXXXXX" (so no file in it can have been planted, and a
// run killed half-way leaves a folder that says what it is). commit() then puts it in place in
// one step: with Linux's renameat2(RENAME_EXCHANGE) the new folder and an existing run folder
// swap atomically and the old one is removed, so the target always holds one whole run, never
// a mix of two; where the file system cannot exchange, the old folder is renamed aside first.
//
// An existing target is replaced only if it is empty or a mimic run folder (its pipeline.toml
// written by mimic), checked when the run starts and again before the swap, and never if it is
// the working directory or holds it: `--out ~` must not delete a home folder.
#pragma once

#include <filesystem>

namespace mimic {

class RunFolder {
 public:
  /// Checks the target and creates the private folder. Throws mimic::Error (io) naming the
  /// target when it exists and is not a run folder, or the folder cannot be created.
  explicit RunFolder(const std::filesystem::path& target);
  RunFolder(const RunFolder&) = delete;
  RunFolder& operator=(const RunFolder&) = delete;
  /// A run that was not committed leaves its private folder where it is: incomplete, by name.
  ~RunFolder() = default;

  /// Where the run writes: the private folder.
  const std::filesystem::path& path() const { return path_; }
  const std::filesystem::path& target() const { return target_; }

  /// Puts the written folder in place of the target (see above). Throws mimic::Error (io).
  void commit();

  /// For a run that failed: removes the private folder if nothing was written into it, and
  /// returns whether it was kept (it holds the incomplete run). Never throws.
  bool abandon() noexcept;

 private:
  /// Throws unless the target is absent, an empty folder or a run folder (`shown` in messages).
  void check_replaceable(const std::filesystem::path& shown) const;
  std::filesystem::path target_, path_;
};

/// Is `dir` a folder written by `mimic run` (its pipeline.toml says so)?
bool is_run_folder(const std::filesystem::path& dir);

/// The folder a RunFolder for `target` replaces: absolute, lexically normal, without a trailing
/// slash.
std::filesystem::path run_folder_target(const std::filesystem::path& target);

}  // namespace mimic
