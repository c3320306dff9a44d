// Writing output files so that a failed or interrupted run never leaves a half-written one, and
// output folders so that a refused run leaves none.
//
// The experiments write every file through it (problem candidates, index.csv, results.csv on
// resume, summary.md, the plot's script and data); the command line uses it too (app/ may include
// experiments/, not the other way round), so there is one copy.
#pragma once

#include <optional>
#include <string>

namespace cohabit::experiments {

/// The whole file at `path`; nullopt when it cannot be read.
[[nodiscard]] std::optional<std::string> read_whole_file(const std::string& path);

/// Writes `text` to `path` through `path.tmp` and a rename; false (and no file) on failure.
bool write_file_atomically(const std::string& path, const std::string& text);

/// An experiment's output folder, created here when it is missing and removed again by the
/// destructor unless keep() was called: an experiment refused for bad input leaves no folder
/// behind. A folder that already existed is never removed.
class CreatedFolder {
 public:
  /// Creates `path` (and its parents) when missing; check ok().
  explicit CreatedFolder(std::string path);
  ~CreatedFolder();
  CreatedFolder(const CreatedFolder&) = delete;
  CreatedFolder& operator=(const CreatedFolder&) = delete;
  /// The folder is there.
  [[nodiscard]] bool ok() const noexcept { return ok_; }
  /// The folder holds output to keep: the destructor leaves it.
  void keep() noexcept { created_ = false; }

 private:
  std::string path_;
  bool ok_ = false;
  bool created_ = false;  ///< made here and not kept: removed at the end
};

}  // namespace cohabit::experiments
