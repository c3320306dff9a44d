#include "sim/human.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/home_sim.h"
#include "sim/navigation.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr SimTime kMinute = 60000;

/// A PEIS-Home day: TV with a drink, cooking, reading in the living room.
std::vector<Activity> agenda() {
  return {
      {"watch-tv", "couch", 30 * kMinute, 0.0, true, "tv", true},
      {"cook", "stove", 20 * kMinute, 1.5, false, "stove", true},
      {"read", "livingroom", 10 * kMinute, 0.25, false, "", false},
  };
}

HomeSimDef quiet_def(const FloorPlan& home) {
  HomeSimDef def;
  def.seed = 1;
  def.agenda = agenda();
  WorldDef w = default_world_def(home);
  w.agents_collide = false;  // the parked robot never blocks the human
  def.world = w;
  return def;
}

TEST(Human, TimelineFollowsTheAgendaAndTheWalkingTimes) {
  const FloorPlan home = test::peis_home();
  HomeSim sim(home, quiet_def(home));
  std::vector<std::string> ended;
  sim.human().on_activity_end([&](const Activity& a, SimTime t) {
    ended.push_back(a.name + "@" + std::to_string(t));
  });
  sim.start();
  sim.run_until(4 * 60 * kMinute);
  ASSERT_TRUE(sim.human().done());

  const std::vector<Event> walks = sim.log().of_kind("human-walk-start");
  const std::vector<Event> starts = sim.log().of_kind("activity-start");
  const std::vector<Event> ends = sim.log().of_kind("activity-end");
  const std::vector<Activity> plan = agenda();
  ASSERT_EQ(walks.size(), plan.size());
  ASSERT_EQ(starts.size(), plan.size());
  ASSERT_EQ(ends.size(), plan.size());
  ASSERT_EQ(ended.size(), plan.size());

  const Navigator nav(home);
  Vec2 from = default_world_def(home).human.start;
  SimTime walk_start = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Vec2 to = resolve_place(home, plan[i].place)->at;
    const std::optional<Path> path = nav.plan(from, to);
    ASSERT_TRUE(path.has_value());
    const SimTime walk = travel_time_ms(path->length, 1.0);
    const auto legs = static_cast<SimTime>(path->waypoints.size() - 1);
    EXPECT_EQ(walks[i].time, walk_start) << plan[i].name;
    EXPECT_EQ(walks[i].detail("activity"), plan[i].name);
    // Travel takes whole 50 ms steps, rounded up leg by leg.
    EXPECT_GE(starts[i].time - walk_start, walk - 1) << plan[i].name;
    EXPECT_LE(starts[i].time - walk_start, walk + 50 * legs) << plan[i].name;
    EXPECT_EQ(ends[i].time - starts[i].time, plan[i].duration) << "exact durations";
    EXPECT_EQ(ends[i].detail("observable"), plan[i].observable ? "true" : "false");
    EXPECT_EQ(ended[i], plan[i].name + "@" + std::to_string(ends[i].time));
    from = to;
    walk_start = ends[i].time;
  }
  EXPECT_EQ(sim.log().of_kind("agenda-done").size(), 1u);
  EXPECT_EQ(distance(sim.world().position(Agent::human), from), 0.0) << "stands at the last place";
}

TEST(Human, EffectsHappenAtTheStartAndTheEnd) {
  const FloorPlan home = test::peis_home();
  HomeSim sim(home, quiet_def(home));
  sim.start();
  HomeState& s = sim.state();
  EXPECT_FALSE(s.human_wants_drink);
  // Walk to the couch (a few metres), then watch TV.
  sim.run_until(kMinute);
  EXPECT_EQ(s.human_activity, "watch-tv");
  EXPECT_TRUE(s.appliance_on("tv"));
  EXPECT_TRUE(s.human_wants_drink) << "raised when the activity starts";
  // Cooking: the stove is on while it lasts, the TV off; dirt only at the end.
  sim.run_until(32 * kMinute);
  EXPECT_EQ(s.human_activity, "cook");
  EXPECT_TRUE(s.appliance_on("stove"));
  EXPECT_FALSE(s.appliance_on("tv"));
  EXPECT_EQ(s.dirt_in("kitchen"), 0.0);
  sim.run_until(4 * 60 * kMinute);
  EXPECT_EQ(s.dirt_in("kitchen"), 1.5);
  EXPECT_EQ(s.dirt_in("livingroom"), 0.25);
  EXPECT_TRUE(s.appliances_on.empty());
  EXPECT_EQ(s.human_activity, "");
  EXPECT_TRUE(s.human_wants_drink) << "nobody brought it";
}

TEST(Human, NormalDurationsComeFromTheHumanStream) {
  const FloorPlan home = test::peis_home();
  auto ends = [&](std::uint64_t seed) {
    HomeSimDef def = quiet_def(home);
    def.seed = seed;
    def.durations = {DurationModel::Kind::normal, 0.2};
    HomeSim sim(home, def);
    sim.start();
    sim.run_until(5 * 60 * kMinute);
    std::vector<std::string> out;
    for (const Event& e : sim.log().of_kind("activity-end")) out.push_back(e.detail("duration"));
    return out;
  };
  const std::vector<std::string> a = ends(11);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a, ends(11));
  EXPECT_NE(a, ends(12));
  EXPECT_NE(a[0], std::to_string(30 * kMinute)) << "drawn, not exact";
}

TEST(Human, UncertainDurationsAreDrawnAmongTheirPoints) {
  // watch-tv lasts 20 or 40 minutes (0.25 / 0.75): over 200 seeds each point turns up about as
  // often as planned, the same seed draws the same, and nothing else is ever drawn.
  const FloorPlan home = test::peis_home();
  auto tv = [&](std::uint64_t seed) {
    HomeSimDef def = quiet_def(home);
    def.seed = seed;
    def.agenda[0].duration = 40 * kMinute;
    def.agenda[0].choices = {{20 * kMinute, 0.25}, {40 * kMinute, 0.75}};
    HomeSim sim(home, def);
    sim.start();
    sim.run_until(5 * 60 * kMinute);
    return sim.log().of_kind("activity-end").at(0).detail("duration");
  };
  int short_ones = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const std::string d = tv(seed);
    ASSERT_TRUE(d == std::to_string(20 * kMinute) || d == std::to_string(40 * kMinute)) << d;
    short_ones += d == std::to_string(20 * kMinute);
  }
  EXPECT_NEAR(short_ones / 200.0, 0.25, 0.1);  // 4 SE of a binomial(200, 0.25) is 0.12
  EXPECT_EQ(tv(7), tv(7));
}

TEST(Human, DurationsAreClampedToOneSecond) {
  const FloorPlan home = test::three_rooms();
  HomeSimDef def;
  def.agenda = {{"blink", "r1", 1500, 0, false, "", false},
                {"blink", "r1", 1500, 0, false, "", false},
                {"blink", "r1", 1500, 0, false, "", false}};
  def.durations = {DurationModel::Kind::normal, 5.0};  // wild draws, some negative
  HomeSim sim(home, def);
  sim.start();
  sim.run_until(10 * kMinute);
  for (const Event& e : sim.log().of_kind("activity-end")) {
    EXPECT_GE(std::stoll(e.detail("duration")), 1000);
  }
}

TEST(Human, SpreadsAndDurationsBeyondTheirRangesAreRefused) {
  // A sigma of 1e300 once drew a duration that wrapped the clock to a negative time.
  const FloorPlan home = test::three_rooms();
  HomeSimDef def;
  def.agenda = {{"read", "r1", 60'000, 0, false, "", false}};
  def.durations = {DurationModel::Kind::normal, 1e300};
  EXPECT_THROW({ HomeSim s(home, def); }, std::invalid_argument);
  def.durations = {DurationModel::Kind::normal, kMaxRelativeSigma};
  EXPECT_NO_THROW({ HomeSim s(home, def); });
  def.durations = {};
  def.agenda[0].duration = kMaxActivityMs + 1;
  EXPECT_THROW({ HomeSim s(home, def); }, std::invalid_argument);
}

TEST(Human, DrawsFarInTheTailAreClampedWithinTheClock) {
  const FloorPlan home = test::three_rooms();
  HomeSimDef def;
  // The longest activity at the widest spread: a draw may land anywhere up to ~90 times it.
  def.agenda = {{"long", "r1", kMaxActivityMs, 0, false, "", false}};
  def.durations = {DurationModel::Kind::normal, kMaxRelativeSigma};
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    def.seed = seed;
    HomeSim sim(home, def);
    const SimTime drawn = sim.human().true_durations().front();
    EXPECT_GE(drawn, 1000) << seed;
    EXPECT_LE(drawn, kMaxActivityMs) << seed;
  }
}

}  // namespace
}  // namespace cohabit::sim
