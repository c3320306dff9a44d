// Output folders are whole or absent (app/output_folder.h): a rerun replaces a previous run's
// folder whole, a folder that is not one is refused and left alone, a killed run leaves the
// previous run untouched and its own part under a name that says so, and `cohabit plan` writes
// all of its files or none.
#include "app/output_folder.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "tests/app/run_cohabit.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::run_cohabit;
using testing::slurp;

std::string dir(const std::string& name) { return testing::fresh_dir("output", name); }

/// The names in `parent` that start with `prefix`.
std::vector<std::string> names_starting(const fs::path& parent, const std::string& prefix) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(parent, ec))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path().filename().string());
  return out;
}

const std::string kAfternoon = "run scenarios/three-rooms/afternoon.yaml ";

TEST(OutputFolder, WhatATargetHolds) {
  const fs::path d = dir("state");
  EXPECT_EQ(target_state(d, "run"), TargetState::empty);
  fs::create_directories(d);
  EXPECT_EQ(target_state(d, "run"), TargetState::empty);
  std::ofstream(d / "notes.txt") << "mine";
  std::string why;
  EXPECT_EQ(target_state(d, "run", &why), TargetState::foreign);
  EXPECT_NE(why.find("holds other files and no .cohabit-output"), std::string::npos) << why;
  std::ofstream(d / ".cohabit-output") << "cohabit generate\n";
  EXPECT_EQ(target_state(d, "run", &why), TargetState::foreign);
  EXPECT_EQ(why, "it holds the output of `cohabit generate`, not of `cohabit run`");
  EXPECT_EQ(target_state(d, "generate"), TargetState::previous);
  EXPECT_EQ(target_state(d / "notes.txt", "run", &why), TargetState::foreign);
  EXPECT_EQ(why, "it exists and is not a folder");
}

TEST(OutputFolder, AStagedFolderAppearsOnlyWhenCommitted) {
  const fs::path d = dir("staged");
  OutputProblem problem;
  {
    std::optional<StagedFolder> s = StagedFolder::open(d.string(), "run", problem);
    ASSERT_TRUE(s) << problem.message;
    std::ofstream(s->path() / "a.txt") << "1";
    EXPECT_FALSE(fs::exists(d));
  }  // dropped uncommitted: nothing is left
  EXPECT_FALSE(fs::exists(d));
  EXPECT_TRUE(names_starting(d.parent_path(), ".staged.cohabit-partial-").empty());
  for (const char* content : {"1", "2"}) {
    std::optional<StagedFolder> s = StagedFolder::open(d.string(), "run", problem);
    ASSERT_TRUE(s) << problem.message;
    std::ofstream(s->path() / (std::string("only-") + content)) << content;
    std::string error;
    ASSERT_TRUE(s->commit(error)) << error;
  }
  EXPECT_FALSE(fs::exists(d / "only-1")) << "the previous output is replaced whole";
  EXPECT_EQ(slurp((d / "only-2").string()), "2");
  EXPECT_EQ(slurp((d / ".cohabit-output").string()), "cohabit run\n");
  EXPECT_TRUE(names_starting(d.parent_path(), ".staged.cohabit-").empty());
}

TEST(OutputFolder, AFolderWhereSummaryJsonGoesIsRefusedAndNothingIsWritten) {
  // The example: a folder where summary.json goes. It once left events.jsonl and the
  // frames behind with exit 2; now the target is refused before the run, and left as it was.
  const std::string out = dir("summary-folder");
  fs::create_directories(out + "/summary.json");
  const CliResult r = run_cohabit(kAfternoon + "--frames-every 10m --out " + out);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("cohabit run: error: --out " + out + ": it is a folder that holds other files and no "
                          ".cohabit-output of `cohabit run`, so cohabit will not replace it"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out + "/events.jsonl"));
  EXPECT_FALSE(fs::exists(out + "/frames"));
  EXPECT_TRUE(fs::is_directory(out + "/summary.json"));
  EXPECT_TRUE(names_starting(fs::path(out).parent_path(), ".summary-folder.cohabit-").empty());
}

TEST(OutputFolder, ARerunReplacesThePreviousRunWhole) {
  const std::string out = dir("rerun");
  ASSERT_EQ(run_cohabit(kAfternoon + "--frames-every 10m --out " + out).code, 0);
  ASSERT_TRUE(fs::exists(out + "/frames/000001.png"));
  ASSERT_EQ(slurp(out + "/.cohabit-output"), "cohabit run\n");
  const CliResult r = run_cohabit(kAfternoon + "--no-frames --agenda A2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("replaced the previous run in " + out), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out + "/frames")) << "no frame of the first run stays beside the second";
  EXPECT_NE(slurp(out + "/summary.json").find("\"A2\""), std::string::npos);
  EXPECT_TRUE(names_starting(fs::path(out).parent_path(), ".rerun.cohabit-").empty());
}

TEST(OutputFolder, AKilledRerunLeavesThePreviousRunWholeAndItsOwnPartMarked) {
  const std::string out = dir("killed");
  const std::string scenario = "scenarios/peis-home/morning.yaml";
  ASSERT_EQ(run_cohabit("run " + scenario + " --no-frames --out " + out).code, 0);
  const std::string summary = slurp(out + "/summary.json");
  const fs::path partial = fs::path(out).parent_path();
  // A second run with frames, killed once its first frames are written.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    if (::chdir(COHABIT_SOURCE_DIR) != 0) ::_exit(127);
    ::execl(COHABIT_BINARY, COHABIT_BINARY, "run", scenario.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path staging = partial / (".killed.cohabit-partial-" + std::to_string(child));
  bool seen = false;
  for (int i = 0; i < 60'000 && !seen; ++i) {  // waits for an event, not for a time: at most a minute
    seen = fs::exists(staging / "frames" / "000002.png");
    if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(seen) << "the second run wrote no frames";
  EXPECT_EQ(slurp(out + "/summary.json"), summary) << "the previous run is untouched";
  EXPECT_FALSE(fs::exists(out + "/frames")) << "no new frame beside the old summary";
  EXPECT_TRUE(fs::exists(staging / "frames")) << "the killed run's part stays under its partial name";
  // The next run into the same folder removes the dead run's part.
  ASSERT_EQ(run_cohabit("run " + scenario + " --no-frames --out " + out).code, 0);
  EXPECT_FALSE(fs::exists(staging));
}

TEST(OutputFolder, PlanWritesAllItsFilesOrNone) {
  const std::string d = dir("plan");
  fs::create_directories(d);
  const CliResult r =
      run_cohabit("plan scenarios/three-rooms/problem.yaml --json " + d + "/p.json --dot /proc/cohabit/p.dot");
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("/proc/cohabit/p.dot: error: cannot write the policy"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/p.json")) << "the first file is not left without the second";
  EXPECT_TRUE(fs::is_empty(d)) << "no temporary file either";
  const CliResult ok = run_cohabit("plan scenarios/three-rooms/problem.yaml --json " + d + "/p.json --dot " + d + "/p.dot");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(d + "/p.json"));
  EXPECT_TRUE(fs::exists(d + "/p.dot"));
}

TEST(OutputFolder, GenerateRefusesAFolderOfOtherFilesAndReplacesItsOwn) {
  const std::string out = dir("generate");
  fs::create_directories(out);
  std::ofstream(out + "/notes.txt") << "mine";
  const std::string args = "generate --setup vacuum-1 --limit 1 --count-per-cell 1 --quiet --out " + out;
  const CliResult refused = run_cohabit(args);
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("cohabit generate: error: --out " + out + ": it is a folder that holds other files"),
            std::string::npos) << refused.output;
  EXPECT_EQ(slurp(out + "/notes.txt"), "mine");
  fs::remove(out + "/notes.txt");
  ASSERT_EQ(run_cohabit(args).code, 0);
  const std::string index = slurp(out + "/index.csv");
  const CliResult again = run_cohabit(args);
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("replaced the previous problems in " + out), std::string::npos) << again.output;
  EXPECT_EQ(slurp(out + "/index.csv"), index);
  // The problems still find their domain from the folder they were put in.
  EXPECT_EQ(run_cohabit("check " + out + "/vacuum-1-a1-e1-0.yaml").code, 0);
}

}  // namespace
}  // namespace cohabit::app
