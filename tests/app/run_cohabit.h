// Test helper: run the built `cohabit` command line and capture its exit code and output.
#pragma once

#include <sys/wait.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cohabit::app::testing {

struct CliResult {
  int code = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `cohabit ARGS` (from the source root) and returns its exit code and output; `env`, if
/// given, is put before the command (`PATH=/nowhere`).
inline CliResult run_cohabit(const std::string& args, const std::string& env = "") {
  CliResult r;
  const std::string command =
      std::string("cd '") + COHABIT_SOURCE_DIR + "' && " + env + " '" + COHABIT_BINARY + "' " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// A fresh (removed, not yet created) temporary path `<tmp>/cohabit-<suite>-<pid>/<name>`.
inline std::string fresh_dir(const std::string& suite, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("cohabit-" + suite + "-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  return d.string();
}

/// A whole file ("" when it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

/// The rows of a CSV file as column name -> cell maps (no quoting: the
/// project's CSV files have none).
inline std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::map<std::string, std::string>> rows;
  std::string line;
  if (!std::getline(in, line)) return rows;
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string h; std::getline(hs, h, ',');) header.push_back(h);
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::map<std::string, std::string> row;
    std::size_t i = 0;
    for (std::string cell; std::getline(ss, cell, ',') && i < header.size(); ++i) row[header[i]] = cell;
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace cohabit::app::testing
