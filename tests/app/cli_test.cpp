// Tests of the `cohabit` command line: exit-code bands and messages that need no grounding.
#include <gtest/gtest.h>

#include <string>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::CliResult;
using testing::run_cohabit;

TEST(Cli, NoSubcommandIsBadInput) {
  const CliResult r = run_cohabit("");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("A subcommand is required"), std::string::npos) << r.output;
}

TEST(Cli, UnknownFlagIsBadInput) {
  const CliResult r = run_cohabit("check --no-such-flag x.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--no-such-flag"), std::string::npos) << r.output;
}

TEST(Cli, HelpExitsZero) {
  const CliResult top = run_cohabit("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("check"), std::string::npos) << top.output;
  const CliResult check = run_cohabit("check --help");
  EXPECT_EQ(check.code, 0);
  EXPECT_NE(check.output.find("FILE"), std::string::npos) << check.output;
}

TEST(Cli, CheckMissingFileIsBadInput) {
  const CliResult r = run_cohabit("check /nonexistent/cohabit-problem.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output, "/nonexistent/cohabit-problem.yaml: error: cannot open file "
                      "'/nonexistent/cohabit-problem.yaml'\n");
}

}  // namespace
}  // namespace cohabit::app
