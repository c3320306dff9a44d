// `cohabit sweep` and `cohabit sweep-merge` end to end on the three-room afternoon: a row re-run
// alone with its printed command gives the same figures; a sweep killed with SIGKILL and resumed
// equals an uninterrupted one; --resume with other parameters is refused; shards merged equal
// the unsharded sweep. Planning seconds are wall-clock time and are left out of comparisons.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "experiments/sweep.h"
#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

using testing::fresh_dir;
using testing::run_cohabit;
using testing::slurp;

/// The test's sweep, with option `key` (e.g. "--runs") given `value` instead.
std::string grid(const std::string& key = "", const std::string& value = "") {
  const std::vector<std::pair<std::string, std::string>> options = {
      {"--noise", "0,1"}, {"--sigma", "0,0.2"}, {"--runs", "3"}, {"--controllers", "human-aware,reactive,human-unaware"}, {"--seed", "5"}};
  std::string out = "sweep scenarios/three-rooms/afternoon.yaml";
  bool replaced = false;
  for (const auto& [k, v] : options) {
    out += " " + k + " " + (k == key ? value : v);
    replaced = replaced || k == key;
  }
  if (!key.empty() && !replaced) out += " " + key + " " + value;
  return out;
}
const std::string kGrid = grid();

/// results.csv's rows without the wall-clock column, in file order.
std::vector<std::string> rows_of(const std::string& dir) {
  std::vector<std::string> out;
  std::istringstream in(slurp(dir + "/results.csv"));
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    auto row = experiments::parse_row(line);
    EXPECT_TRUE(row.has_value()) << line;
    if (!row) continue;
    row->planning_seconds = 0;
    row->replan_seconds = 0;
    row->cpu_seconds = 0;
    out.push_back(experiments::format_row(*row));
  }
  return out;
}

std::size_t lines_in(const std::string& file) {
  const std::string text = slurp(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Sweep, WritesRowsSummaryAndPlotsAndARowReRunsAlone) {
  const std::string out = fresh_dir("sweep", "plain");
  const auto r = run_cohabit(kGrid + " --jobs 2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::vector<std::string> rows = rows_of(out);
  EXPECT_EQ(rows.size(), 2u * 2u * 3u * 3u);
  const std::string summary = slurp(out + "/summary.md");
  EXPECT_NE(summary.find("Student-t"), std::string::npos);
  EXPECT_NE(summary.find("Paired differences against human-aware"), std::string::npos);
  EXPECT_NE(summary.find("**human-unaware** shares more time with the human than human-aware"), std::string::npos) << summary;
  for (const char* png : {"sweep-degree.png", "sweep-shared.png", "sweep-replans.png", "sweep-accuracy.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + png)) << png << "\n" << r.output;

  // Two rows re-run alone with the command they print: the same figures.
  for (const std::size_t index : {std::size_t{7}, rows.size() - 1}) {
    const auto row = experiments::parse_row(rows[index]);
    ASSERT_TRUE(row.has_value());
    std::string command = row->command;
    ASSERT_EQ(command.rfind("cohabit run ", 0), 0u) << command;
    const std::string rerun = fresh_dir("sweep", "rerun-" + std::to_string(index));
    command = command.substr(std::string("cohabit ").size());
    command.replace(command.find("--out sweep-row"), std::string("--out sweep-row").size(), "--out " + rerun);
    const auto again = run_cohabit(command);
    ASSERT_EQ(again.code, 0) << again.output;
    const auto s = nlohmann::json::parse(slurp(rerun + "/summary.json"));
    EXPECT_EQ(s["success_degree"].get<double>(), row->success_degree) << command;
    EXPECT_EQ(s["shared_room_minutes"].get<double>(), row->shared_minutes) << command;
    EXPECT_EQ(s["constraint_violation_seconds"].get<std::int64_t>(), row->violation_seconds) << command;
    EXPECT_EQ(s["robot_cost"].get<double>(), row->robot_cost) << command;
    EXPECT_EQ(s["outcome"].get<std::string>(), row->outcome) << command;
  }
}

TEST(Sweep, AKilledSweepResumedEqualsAnUninterruptedOne) {
  const std::string whole = fresh_dir("sweep", "whole");
  ASSERT_EQ(run_cohabit(kGrid + " --jobs 1 --out " + whole).code, 0);

  // Started, killed with SIGKILL once a few rows are in, then resumed.
  const std::string cut = fresh_dir("sweep", "cut");
  std::filesystem::create_directories(cut);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    if (::chdir(COHABIT_SOURCE_DIR) != 0) ::_exit(127);
    const std::string cmd = "exec '" + std::string(COHABIT_BINARY) + "' " + kGrid + " --jobs 1 --out " + cut + " 2>/dev/null";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines_in(cut + "/results.csv") < 6 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it could be killed";
  const std::size_t before = rows_of(cut).size();
  EXPECT_GE(before, 5u);
  EXPECT_LT(before, 36u);

  // Without --resume the folder is not overwritten; with other parameters it is refused.
  const auto again = run_cohabit(kGrid + " --out " + cut);
  EXPECT_EQ(again.code, 2) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  const auto other = run_cohabit(grid("--runs", "4") + " --resume --out " + cut);
  EXPECT_EQ(other.code, 2) << other.output;
  EXPECT_NE(other.output.find("runs: 4 here, 3 in the folder"), std::string::npos) << other.output;
  EXPECT_EQ(rows_of(cut).size(), before);

  const auto resumed = run_cohabit(kGrid + " --jobs 2 --resume --out " + cut);
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  EXPECT_EQ(rows_of(cut), rows_of(whole));  // no row lost, none twice, same figures
  EXPECT_EQ(slurp(cut + "/sweep.json"), slurp(whole + "/sweep.json"));
}

TEST(Sweep, ShardsMergedEqualTheUnshardedSweep) {
  const std::string whole = fresh_dir("sweep", "unsharded");
  ASSERT_EQ(run_cohabit(kGrid + " --jobs 2 --out " + whole).code, 0);
  std::vector<std::string> shards;
  for (int i = 1; i <= 3; ++i) {
    shards.push_back(fresh_dir("sweep", "shard" + std::to_string(i)));
    const auto r = run_cohabit(kGrid + " --shard " + std::to_string(i) + "/3 --out " + shards.back());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  // Two of three shards are not the whole sweep.
  const std::string partial = fresh_dir("sweep", "partial");
  const auto missing = run_cohabit("sweep-merge " + shards[0] + " " + shards[2] + " --out " + partial);
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("shard 2/3 is missing"), std::string::npos) << missing.output;

  const std::string merged = fresh_dir("sweep", "merged");
  const auto r = run_cohabit("sweep-merge " + shards[2] + " " + shards[0] + " " + shards[1] + " --out " + merged);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(rows_of(merged), rows_of(whole));
  EXPECT_EQ(slurp(merged + "/sweep.json"), slurp(whole + "/sweep.json"));
}

TEST(Sweep, BadOptionsAreRefusedWithExit2) {
  const std::string out = fresh_dir("sweep", "bad");
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"--noise", "0,nan"}, {"--noise", "0,,1"}, {"--controllers", "human-aware,robot"}, {"--runs", "0"},
           {"--shard", "4/3"}, {"--agendas", "A9"}, {"--sigma", "-1"}, {"--seed", "-1"}}) {
    const std::string bad = key + " " + value;
    const auto r = run_cohabit(grid(key, value) + " --out " + out);
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.output;
    // The message names the option or the value at fault.
    EXPECT_TRUE(r.output.find(key) != std::string::npos || r.output.find(value) != std::string::npos) << bad << "\n" << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/results.csv"));
}

}  // namespace
}  // namespace cohabit::app
