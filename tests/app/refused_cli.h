// Refused problem files, for the CLI tests of the problem language: each case is a whole file and
// the `line:col: message` of every error `cohabit plan` must print for it, with exit 2 and no
// policy file written.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_cohabit.h"

namespace cohabit::app::refused_testing {

using Errors = std::vector<std::string>;

/// The `line:col: message` of each error `cohabit plan` printed for p.yaml.
inline Errors errors_in(const std::string& output) {
  Errors out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("p.yaml:");
    const std::size_t error = line.find(": error: ");
    if (at == std::string::npos || error == std::string::npos) continue;
    out.push_back(line.substr(at + 7, error - at - 7) + ": " + line.substr(error + 9));
  }
  return out;
}

struct Case {
  std::string text;  ///< the whole file
  Errors errors;
};

/// Plans each case's file as p.yaml in a fresh directory `fresh_dir(suite, "bad")`.
inline void expect_refused(const std::string& suite, const std::vector<Case>& cases) {
  const std::string dir = testing::fresh_dir(suite, "bad");
  std::filesystem::create_directories(dir);
  for (const Case& c : cases) {
    const std::string file = dir + "/p.yaml";
    const std::string json = dir + "/policy.json";
    std::filesystem::remove(json);
    std::ofstream(file) << c.text;
    const auto r = testing::run_cohabit("plan " + file + " --json " + json);
    EXPECT_EQ(r.code, 2) << c.text << "\n" << r.output;
    EXPECT_EQ(errors_in(r.output), c.errors) << c.text << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(json));
  }
}

}  // namespace cohabit::app::refused_testing
