// Output that is whole or absent: a command's output folder (or set of files) is written under
// temporary names next to its target and put in place only when complete, so that a failed, killed
// or interrupted command never leaves a folder that mixes two runs or looks finished when it is
// not (docs/command-line.md, "Output folders").
//
// Flow (cmd_run, cmd_generate):
//   StagedFolder::open(target, "run", ...)   // refuses a target that is no output of `run`
//   ... write everything into staged.path()   // <parent>/.<name>.cohabit-partial-<pid>/
//   staged.commit(...)                        // marker file, then swapped into the target's place
// The destructor removes an uncommitted staging folder; a killed process leaves it behind under
// its `.cohabit-partial-` name (never the target's), and the next open() of the same target removes
// it once its process is gone. The swap is one renameat2(RENAME_EXCHANGE) where the file system has
// it, so the target is at every instant either the previous output, whole, or the new one.
//
// StagedFiles does the same for loose files (`cohabit plan --json F --svg G`): each is written under
// a temporary name beside it and all are renamed into place at the end, so that a failure before
// then leaves none of them (only a failing rename, in a folder just written to, could leave some).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cohabit::app {

/// The name of the marker file a command writes into its output folder: `.cohabit-output`,
/// holding `cohabit <command>`. A folder with it may be replaced by the same command.
inline constexpr std::string_view kOutputMarker = ".cohabit-output";

/// Why a folder cannot be used as a command's output: bad input (the target is something else)
/// or the environment (cannot create the staging folder).
struct OutputProblem {
  bool bad_input = true;  ///< false: could not write (exit 4), true: refused target (exit 2)
  std::string message;    ///< what is wrong and what to do, without a "cohabit CMD: error:" prefix
};

/// What a target folder holds, for `command`: nothing (absent or an empty folder), a previous
/// output of that command (its marker, or for `run` the summary.json and events.jsonl that runs
/// wrote before the marker existed), or something else (a file, another command's output, a
/// folder with other files). `why` says what, for the last.
enum class TargetState { empty, previous, foreign };
[[nodiscard]] TargetState target_state(const std::filesystem::path& target, std::string_view command,
                                       std::string* why = nullptr);

/// A command's output folder under construction.
class StagedFolder {
 public:
  /// Prepares to write `target` for `command` ("run", "generate"): refuses a foreign target,
  /// removes staging folders of the same target left by processes that are gone, creates the
  /// target's parent and a fresh staging folder beside the target.
  static std::optional<StagedFolder> open(const std::string& target, std::string_view command,
                                          OutputProblem& problem);

  StagedFolder(StagedFolder&& other) noexcept;
  StagedFolder& operator=(StagedFolder&&) = delete;
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;
  /// Removes the staging folder unless it was committed.
  ~StagedFolder();

  /// Where to write now (the staging folder).
  [[nodiscard]] const std::filesystem::path& path() const noexcept { return staging_; }
  /// Where the output will be (as given).
  [[nodiscard]] const std::filesystem::path& target() const noexcept { return target_; }
  /// True when the target held a previous output that commit() replaces.
  [[nodiscard]] bool replaces() const noexcept { return replaces_; }

  /// Writes the marker and puts the staging folder in the target's place, the previous output
  /// removed. False with `error` (the staging folder is then removed and the target untouched).
  bool commit(std::string& error);

 private:
  StagedFolder(std::filesystem::path target, std::filesystem::path staging, std::string command, bool replaces);

  std::filesystem::path target_;
  std::filesystem::path staging_;
  std::string command_;
  bool replaces_ = false;
  bool done_ = false;  ///< committed or moved from: nothing to remove
};

/// Loose output files written together or not at all.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  /// Removes every staged file not committed.
  ~StagedFiles();

  /// The temporary path to write instead of `path` (`DIR/NAME.cohabit-partial-<pid>.EXT`).
  [[nodiscard]] std::string stage(const std::string& path);
  /// Registers a file written under the temporary name `staged` for `path`.
  void add(const std::string& staged, const std::string& path);
  /// Renames every staged file that was written into place. False with `error` naming the file
  /// that could not be renamed; the staged files left are removed.
  bool commit(std::string& error);

 private:
  std::vector<std::pair<std::string, std::string>> files_;  // (staged, final)
};

/// `text` with every `from` replaced by `to`: a message about a staged file, made to name the
/// file where it will be.
[[nodiscard]] std::string renamed_in(std::string text, const std::string& from, const std::string& to);

}  // namespace cohabit::app
