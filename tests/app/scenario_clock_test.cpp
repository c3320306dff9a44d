// The scenario's `clock:` key (the time of day at minute 0): read as minutes after midnight,
// anything else refused at its line:col, and the story of a run told in times of day with it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/loader/scenario_loader.h"
#include "executor/episode_report.h"

namespace cohabit::app {
namespace {

namespace fs = std::filesystem;

std::string write_scenario(const std::string& clock_line) {
  static std::atomic<int> counter{0};
  const fs::path dir = fs::temp_directory_path() /
                       ("cohabit-clock-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  fs::create_directories(dir);
  const fs::path p = dir / "s.yaml";
  std::ofstream(p) << "scenario: s\nhome: h.yaml\nproblem: p.yaml\n" << clock_line
                   << "human:\n  agenda: A1\n  activities:\n    tea: {place: kitchen}\n";
  return p.string();
}

TEST(ScenarioClock, ReadsHoursAndMinutes) {
  planner::Diagnostics diags;
  const auto file = load_scenario_file(write_scenario("clock: \"08:05\"\n"), diags);
  ASSERT_TRUE(file.has_value()) << diags.format();
  EXPECT_EQ(file->clock_minutes, 8 * 60 + 5);
  const auto none = load_scenario_file(write_scenario(""), diags);
  ASSERT_TRUE(none.has_value()) << diags.format();
  EXPECT_FALSE(none->clock_minutes.has_value());
}

TEST(ScenarioClock, RefusesWhatIsNotATimeOfDayAtItsLocation) {
  for (const std::string bad : {"\"24:00\"", "\"8:00\"", "\"08:60\"", "\"noon\"", "\"-1:00\"", "480"}) {
    planner::Diagnostics diags;
    const auto file = load_scenario_file(write_scenario("clock: " + bad + "\n"), diags);
    EXPECT_FALSE(file.has_value()) << bad;
    ASSERT_FALSE(diags.items().empty()) << bad;
    const planner::Diagnostic& d = diags.items().front();
    EXPECT_EQ(d.loc.line, 4) << bad;
    // At the value: its first character, inside the quotes when quoted.
    EXPECT_EQ(d.loc.col, bad.front() == '"' ? 9 : 8) << bad;
    EXPECT_NE(d.message.find("expected 'clock' as HH:MM"), std::string::npos) << d.message;
  }
}

TEST(ScenarioClock, TheStoryIsToldInTimesOfDay) {
  sim::EventLog log;
  log.record(154 * 60'000, "policy-edge", "controller")
      .with("branch", true)
      .with("edge", std::string("b"))
      .with("observations", std::string("[tv-on = false][]"))
      .with("observed", std::string("relax"));
  log.record(154 * 60'000, "policy-node", "controller").with("action", std::string("robot-move(livingroom)"));
  executor::EpisodeResult r;
  EXPECT_EQ(executor::story(r, log),
            std::vector<std::string>{"2:34 branch b: relax observed complete ([tv-on = false][]) -> robot-move(livingroom)"});
  r.clock_minutes = 23 * 60;  // past midnight wraps
  EXPECT_EQ(executor::story(r, log),
            std::vector<std::string>{"01:34 branch b: relax observed complete ([tv-on = false][]) -> robot-move(livingroom)"});
}

}  // namespace
}  // namespace cohabit::app
