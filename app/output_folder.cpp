#include "app/output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "experiments/file_io.h"

namespace cohabit::app {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view kPartial = ".cohabit-partial-";

/// `target` made absolute, without a trailing separator, so that its name and parent are known.
fs::path normal(const std::string& target) {
  std::error_code ec;
  fs::path p = fs::absolute(target, ec).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

/// The staging folder of `target` for process `pid`.
fs::path staging_of(const fs::path& target, long pid) {
  return target.parent_path() / ("." + target.filename().string() + std::string(kPartial) + std::to_string(pid));
}

/// Removes the staging folders of `target` whose processes are gone (a killed run's leftovers).
void remove_stale(const fs::path& target) {
  const std::string prefix = "." + target.filename().string() + std::string(kPartial);
  std::error_code ec;
  for (fs::directory_iterator it(target.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) continue;
    const long pid = std::stol(digits);
    if (pid == ::getpid() || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      std::error_code ignored;
      fs::remove_all(it->path(), ignored);
    }
  }
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

TargetState target_state(const fs::path& target, std::string_view command, std::string* why) {
  const auto say = [&](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return TargetState::foreign;
  };
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(target, ec);
  if (!fs::exists(st)) return TargetState::empty;
  if (!fs::is_directory(st)) return say("it exists and is not a folder");
  if (fs::is_empty(target, ec) && !ec) return TargetState::empty;
  const std::string mine = "cohabit " + std::string(command);
  if (fs::is_regular_file(target / kOutputMarker, ec)) {
    const std::string line = first_line(target / kOutputMarker);
    if (line == mine) return TargetState::previous;
    return say("it holds the output of `" + line + "`, not of `" + mine + "`");
  }
  // Output written before the marker existed: what every earlier run or generate wrote.
  if (command == "run" && fs::is_regular_file(target / "summary.json", ec) &&
      fs::is_regular_file(target / "events.jsonl", ec))
    return TargetState::previous;
  if (command == "generate" &&
      first_line(target / "index.csv").rfind("file,setup,agendas,events,index,seed,attempts", 0) == 0)
    return TargetState::previous;
  return say("it is a folder that holds other files and no " + std::string(kOutputMarker) + " of `" + mine + "`");
}

std::optional<StagedFolder> StagedFolder::open(const std::string& given, std::string_view command,
                                               OutputProblem& problem) {
  const fs::path target = normal(given);
  if (!target.has_filename() || target == target.root_path()) {
    problem = {true, given + ": cannot write an output folder there; choose a folder below it"};
    return std::nullopt;
  }
  std::string why;
  const TargetState state = target_state(target, command, &why);
  if (state == TargetState::foreign) {
    problem = {true, given + ": " + why + ", so cohabit will not replace it; choose another folder or remove it"};
    return std::nullopt;
  }
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec || !fs::is_directory(target.parent_path())) {
    problem = {false, given + ": error: cannot write: cannot create the folder " + target.parent_path().string()};
    return std::nullopt;
  }
  remove_stale(target);
  const fs::path staging = staging_of(target, ::getpid());
  if (!fs::create_directory(staging, ec) || ec) {
    problem = {false, given + ": error: cannot write: cannot create " + staging.string() +
                          (ec ? " (" + ec.message() + ")" : std::string())};
    return std::nullopt;
  }
  return StagedFolder(target, staging, std::string(command), state == TargetState::previous);
}

StagedFolder::StagedFolder(fs::path target, fs::path staging, std::string command, bool replaces)
    : target_(std::move(target)), staging_(std::move(staging)), command_(std::move(command)), replaces_(replaces) {}

StagedFolder::StagedFolder(StagedFolder&& other) noexcept
    : target_(std::move(other.target_)),
      staging_(std::move(other.staging_)),
      command_(std::move(other.command_)),
      replaces_(other.replaces_),
      done_(other.done_) {
  other.done_ = true;
}

StagedFolder::~StagedFolder() {
  if (done_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

bool StagedFolder::commit(std::string& error) {
  const auto fail = [&](std::string why) {
    error = target_.string() + ": error: cannot write: " + why;
    std::error_code ec;
    fs::remove_all(staging_, ec);
    done_ = true;
    return false;
  };
  if (done_) return fail("already committed");
  if (!experiments::write_file_atomically((staging_ / kOutputMarker).string(), "cohabit " + command_ + "\n"))
    return fail("cannot write " + (staging_ / kOutputMarker).string());
  // Looked at again: something else may have appeared there while the command ran.
  std::string why;
  const TargetState state = target_state(target_, command_, &why);
  if (state == TargetState::foreign) return fail(why + "; the output was not put there");
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) return fail(errno_text());
    done_ = true;
    return true;
  }
  // One atomic swap: the target is the previous output or the new one at every instant.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    fs::remove_all(staging_, ec);  // the previous output, now under the staging name
    done_ = true;
    return true;
  }
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return fail(errno_text());
  // No exchange on this file system: the previous output moves aside first, under a name that
  // says it is not the target, then the new one takes its place.
  const fs::path old = target_.parent_path() / ("." + target_.filename().string() + ".cohabit-old-" +
                                                std::to_string(::getpid()));
  fs::remove_all(old, ec);
  if (std::rename(target_.c_str(), old.c_str()) != 0) return fail(errno_text());
  if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
    const std::string text = errno_text();
    std::rename(old.c_str(), target_.c_str());  // put the previous output back
    return fail(text);
  }
  fs::remove_all(old, ec);
  done_ = true;
  return true;
}

StagedFiles::~StagedFiles() {
  std::error_code ec;
  for (const auto& [staged, final_path] : files_) fs::remove(staged, ec);
}

std::string StagedFiles::stage(const std::string& path) {
  // The extension stays last, so that whatever derives a name from it (a DOT fallback) still can.
  const fs::path p(path);
  const std::string staged =
      (p.parent_path() / (p.stem().string() + std::string(kPartial) + std::to_string(::getpid()) + p.extension().string()))
          .string();
  add(staged, path);
  return staged;
}

void StagedFiles::add(const std::string& staged, const std::string& path) { files_.emplace_back(staged, path); }

bool StagedFiles::commit(std::string& error) {
  std::error_code ec;
  for (const auto& [staged, final_path] : files_) {
    if (!fs::exists(staged, ec)) continue;  // not written: nothing to put in place
    if (std::rename(staged.c_str(), final_path.c_str()) != 0) {
      error = final_path + ": error: cannot write: " + errno_text();
      return false;  // the destructor removes the staged files left
    }
  }
  files_.clear();
  return true;
}

std::string renamed_in(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace cohabit::app
