// What drives each sensor kind (on a scripted human in the PEIS-Home, perfect sensors), the
// robot opening the fridge, where sensors are drawn, and validate_sensors().
#include "sim/sensors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim/home_sim.h"
#include "tests/sim/homes.h"

namespace cohabit::sim {
namespace {

constexpr SimTime kSecond = 1000;
constexpr SimTime kMinute = 60 * kSecond;

/// Every kind on the PEIS-Home: a PIR per room, mats, contacts on every door and two items, the
/// TV and the stove.
std::vector<SensorDef> every_sensor(const FloorPlan& home) {
  std::vector<SensorDef> out;
  for (const Room& r : home.rooms) out.push_back(make_sensor(SensorKind::motion, r.name));
  for (const char* item : {"bed", "couch"}) out.push_back(make_sensor(SensorKind::pressure, item));
  for (const Door& d : home.doors) out.push_back(make_sensor(SensorKind::contact, d.name));
  for (const char* item : {"fridge", "wardrobe"}) out.push_back(make_sensor(SensorKind::contact, item));
  for (const char* item : {"tv", "stove"}) out.push_back(make_sensor(SensorKind::appliance, item));
  return out;
}

/// The reported changes of the sensor called `name`, as (time, on).
std::vector<std::pair<SimTime, bool>> changes(const HomeSim& sim, const std::string& name) {
  const int s = sim.sensors().index(name);
  EXPECT_GE(s, 0) << name;
  std::vector<std::pair<SimTime, bool>> out;
  for (const SensorReading& r : sim.sensors().readings())
    if (r.sensor == s) out.emplace_back(r.time_ms, r.on);
  return out;
}

/// Time of the first `kind` event of activity `name`.
SimTime when(const HomeSim& sim, const std::string& kind, const std::string& name) {
  for (const Event& e : sim.log().events())
    if (e.kind == kind && e.detail("name") == name) return e.time;
  ADD_FAILURE() << "no " << kind << " of " << name;
  return -1;
}

class SensorKinds : public ::testing::Test {
 protected:
  void SetUp() override {
    const FloorPlan home = test::peis_home();
    HomeSimDef def;
    def.seed = 2;  // noise 0: perfect sensors
    def.agenda = {{"snack", "fridge", 3 * kMinute, 0, false, "", true},
                  {"sleep", "bed", 20 * kMinute, 0, false, "", true},
                  {"relax", "couch", 15 * kMinute, 0, false, "tv", true}};
    def.sensors = every_sensor(home);
    WorldDef w = default_world_def(home);
    w.agents_collide = false;  // the parked robot never blocks the human
    def.world = w;
    sim_ = std::make_unique<HomeSim>(home, def);
    sim_->start();
    sim_->run_until(60 * kMinute);
    ASSERT_TRUE(sim_->human().done());
  }
  std::unique_ptr<HomeSim> sim_;
};

TEST_F(SensorKinds, ThePirOfEachRoomWalkedInto) {
  const SimTime snack = when(*sim_, "activity-start", "snack");
  const auto hall = changes(*sim_, "pir-hall");
  ASSERT_GE(hall.size(), 2u);
  EXPECT_TRUE(hall[0].second);
  EXPECT_GT(hall[0].first, 0) << "the human starts in the living room";
  EXPECT_FALSE(hall[1].second);
  EXPECT_LT(hall[1].first, snack) << "the hall is left before the snack starts";
  const auto kitchen = changes(*sim_, "pir-kitchen");
  ASSERT_GE(kitchen.size(), 2u);
  EXPECT_TRUE(kitchen[0].second);
  EXPECT_GT(kitchen[0].first, hall[0].first);
  EXPECT_LE(kitchen[0].first, snack);
  EXPECT_GT(kitchen[1].first, when(*sim_, "activity-end", "snack")) << "on while the human is busy there";
  EXPECT_TRUE(changes(*sim_, "pir-bathroom").empty()) << "never entered";
}

TEST_F(SensorKinds, APirBarelySeesASleeper) {
  const SimTime from = when(*sim_, "activity-start", "sleep") + 5 * kSecond;
  const SimTime to = when(*sim_, "activity-end", "sleep") - 5 * kSecond;
  const auto pir = changes(*sim_, "pir-bedroom");
  std::size_t on = 0, n = 0;
  bool value = false;
  std::size_t j = 0;
  for (SimTime t = (from / kSecond) * kSecond; t < to; t += kSecond, ++n) {  // each sample
    while (j < pir.size() && pir[j].first <= t) value = pir[j++].second;
    on += value ? 1 : 0;
  }
  const double fraction = static_cast<double>(on) / static_cast<double>(n);
  const double sd = std::sqrt(kDefaultStillFraction * (1 - kDefaultStillFraction) / static_cast<double>(n));
  EXPECT_NEAR(fraction, kDefaultStillFraction, 4 * sd) << on << " of " << n;
}

TEST_F(SensorKinds, TheBedsMatDuringTheSleep) {
  const SimTime start = when(*sim_, "activity-start", "sleep");
  const SimTime end = when(*sim_, "activity-end", "sleep");
  const auto bed = changes(*sim_, "mat-bed");
  ASSERT_EQ(bed.size(), 2u) << "on once, off once: perfect sensors do not flicker";
  EXPECT_TRUE(bed[0].second);
  EXPECT_GE(bed[0].first, start - 3 * kSecond) << "stepping onto the footprint";
  EXPECT_LE(bed[0].first, start + kSecond);
  EXPECT_FALSE(bed[1].second);
  EXPECT_GE(bed[1].first, end);
  EXPECT_LE(bed[1].first, end + 3 * kSecond) << "stepping off it";
  const auto couch = changes(*sim_, "mat-couch");
  ASSERT_FALSE(couch.empty());
  EXPECT_GE(couch[0].first, end) << "the couch only once the relaxing begins";
}

TEST_F(SensorKinds, TheFridgeOpensAtTheStartAndTheEndOfTheSnack) {
  const SimTime start = when(*sim_, "activity-start", "snack");
  const SimTime end = when(*sim_, "activity-end", "snack");
  const auto fridge = changes(*sim_, "contact-fridge");
  ASSERT_EQ(fridge.size(), 4u);
  EXPECT_TRUE(fridge[0].second);
  EXPECT_GE(fridge[0].first, start);
  EXPECT_LT(fridge[0].first, start + kSecond) << "the next sample";
  EXPECT_NEAR(static_cast<double>(fridge[1].first - fridge[0].first), kDefaultOpenMs, kSecond);
  EXPECT_TRUE(fridge[2].second);
  EXPECT_GE(fridge[2].first, end);
  EXPECT_LT(fridge[2].first, end + kSecond);
  EXPECT_NEAR(static_cast<double>(fridge[3].first - fridge[2].first), kDefaultOpenMs, kSecond);
  EXPECT_TRUE(changes(*sim_, "contact-wardrobe").empty()) << "nobody used it";
}

TEST_F(SensorKinds, TheTvWhileItIsOn) {
  const auto tv = changes(*sim_, "appliance-tv");
  ASSERT_EQ(tv.size(), 2u);
  const SimTime period = default_noise(SensorKind::appliance).period_ms;
  EXPECT_GE(tv[0].first, when(*sim_, "activity-start", "relax"));
  EXPECT_LT(tv[0].first, when(*sim_, "activity-start", "relax") + period);
  EXPECT_GE(tv[1].first, when(*sim_, "activity-end", "relax"));
  EXPECT_LT(tv[1].first, when(*sim_, "activity-end", "relax") + period);
  EXPECT_TRUE(changes(*sim_, "appliance-stove").empty());
}

TEST_F(SensorKinds, ADoorContactWhenWalkingThrough) {
  const SimTime snack = when(*sim_, "activity-start", "snack");
  for (const char* door : {"contact-living-door", "contact-kitchen-door"}) {
    const auto c = changes(*sim_, door);
    ASSERT_GE(c.size(), 2u) << door;
    EXPECT_TRUE(c[0].second);
    EXPECT_FALSE(c[1].second);
    EXPECT_LT(c[1].first, snack) << door << ": passed on the way to the fridge";
    EXPECT_LE(c[1].first - c[0].first, 2 * kSecond) << door << ": half a second's overlap, one or two samples";
  }
  EXPECT_TRUE(changes(*sim_, "contact-bathroom-door").empty());
  EXPECT_EQ(changes(*sim_, "contact-bedroom-door").size(), 4u) << "into the bedroom and out again";
}

TEST_F(SensorKinds, ReportsAreLoggedAsSensorEvents) {
  const std::vector<Event> events = sim_->log().of_kind("sensor");
  const std::vector<SensorReading>& readings = sim_->sensors().readings();
  ASSERT_EQ(events.size(), readings.size());
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].time, readings[i].time_ms);
    EXPECT_EQ(events[i].who, "");
    EXPECT_EQ(events[i].detail("name"), sim_->sensors().defs()[static_cast<std::size_t>(readings[i].sensor)].name);
    EXPECT_EQ(events[i].detail("on"), readings[i].on ? "true" : "false");
  }
  EXPECT_EQ(sim_->sensors().take_readings().size(), readings.size());
  EXPECT_TRUE(sim_->sensors().take_readings().empty()) << "each handed out once";
}

TEST(Sensors, TheRobotOpensTheFridgeForADrink) {
  const FloorPlan home = test::peis_home();
  HomeSimDef def;  // the human idles in the living room
  def.sensors = {make_sensor(SensorKind::contact, "fridge")};
  HomeSim sim(home, def);
  sim.start();
  bool fetched = false;
  sim.robot().go_to("fridge", [&](bool ok, const std::string&) {
    ASSERT_TRUE(ok);
    sim.robot().get_drink([&](bool got, const std::string&) { fetched = got; });
  });
  sim.run_until(5 * kMinute);
  ASSERT_TRUE(fetched);
  const std::vector<Event> ends = sim.log().of_kind("robot-command-end");
  ASSERT_EQ(ends.size(), 2u);
  const SimTime start = ends[0].time, end = ends[1].time;
  const auto fridge = changes(sim, "contact-fridge");
  ASSERT_EQ(fridge.size(), 2u);
  EXPECT_GE(fridge[0].first, start);
  EXPECT_LE(fridge[0].first, start + kSecond);
  EXPECT_GE(fridge[1].first, end);
  EXPECT_LE(fridge[1].first, end + kSecond);
}

TEST(Sensors, PositionsNamesAndKinds) {
  const FloorPlan home = test::peis_home();
  HomeSimDef def;
  def.sensors = {make_sensor(SensorKind::motion, "kitchen"), make_sensor(SensorKind::contact, "kitchen-door"),
                 make_sensor(SensorKind::pressure, "bed")};
  HomeSim sim(home, def);
  EXPECT_EQ(sim.sensors().position(0), (Vec2{10.25, 5.5})) << "the room's centroid";
  EXPECT_EQ(sim.sensors().position(1), (Vec2{8.5, 5}));
  EXPECT_EQ(sim.sensors().position(2), (Vec2{2, 6.8}));
  EXPECT_EQ(sim.sensors().index("mat-bed"), 2);
  EXPECT_EQ(sim.sensors().index("nope"), -1);
  EXPECT_EQ(sim.sensors().defs()[1].name, "contact-kitchen-door");
  EXPECT_EQ(default_sensor_name(SensorKind::appliance, "tv"), "appliance-tv");
  for (const SensorKind k : kSensorKinds) EXPECT_EQ(sensor_kind_from_string(to_string(k)), k);
  EXPECT_FALSE(sensor_kind_from_string("sonar"));
  EXPECT_THROW((void)sim.sensors().truth(3), std::out_of_range);
  EXPECT_EQ(sim.queue().pending(), 0u) << "nothing sampled before start()";
}

TEST(Sensors, ValidationNamesEveryProblemAtItsLine) {
  const FloorPlan home = test::peis_home();
  auto at = [](SensorDef d, int line) {
    d.line = line;
    d.col = 3;
    return d;
  };
  SensorDef bad_miss = at(make_sensor(SensorKind::pressure, "couch"), 6);
  bad_miss.noise.miss = 1.5;
  bad_miss.noise.period_ms = 0;
  const std::vector<SensorDef> sensors = {
      at(make_sensor(SensorKind::motion, "bed"), 1),       at(make_sensor(SensorKind::pressure, "kitchen"), 2),
      at(make_sensor(SensorKind::contact, "hall"), 3),     at(make_sensor(SensorKind::appliance, "sofa"), 4),
      at(make_sensor(SensorKind::contact, "bedroom-door"), 5), bad_miss,
      at(make_sensor(SensorKind::motion, "bed"), 7)};
  const std::vector<PlanError> errors = validate_sensors(home, sensors);
  std::vector<std::string> got;
  for (const PlanError& e : errors)
    got.push_back(std::to_string(e.line) + ":" + std::to_string(e.col) + ": " + e.message);
  EXPECT_EQ(got, (std::vector<std::string>{
                     "1:3: a motion sensor watches a room, but 'bed' is an item (sensor 'pir-bed')",
                     "2:3: a pressure sensor sits on an item, but 'kitchen' is a room (sensor 'mat-kitchen')",
                     "3:3: a contact sensor sits on an item or a door, but 'hall' is a room (sensor 'contact-hall')",
                     "4:3: the home has no item 'sofa' (the target of appliance sensor 'appliance-sofa')",
                     "6:3: the miss probability of sensor 'mat-couch' must be between 0 and 1, got 1.5",
                     "6:3: the sampling period of sensor 'mat-couch' must be from 50 ms to 3600000 ms (an hour), got 0 ms",
                     "7:3: duplicate sensor name 'pir-bed' (first at line 1, column 3)",
                     "7:3: a motion sensor watches a room, but 'bed' is an item (sensor 'pir-bed')"}));
  HomeSimDef def;
  def.sensors = {make_sensor(SensorKind::motion, "attic")};
  EXPECT_THROW({ HomeSim s(home, def); }, std::invalid_argument);
  def.sensors.clear();
  def.noise = -0.1;
  EXPECT_THROW({ HomeSim s(home, def); }, std::invalid_argument);
  def.noise = 1e308;  // its products with a latency would overflow the clock
  EXPECT_THROW({ HomeSim s(home, def); }, std::invalid_argument);
}

TEST(Sensors, NumbersBeyondTheirRangesAndTooManySensorsAreRefused) {
  const FloorPlan home = test::peis_home();
  SensorDef slow = make_sensor(SensorKind::motion, "kitchen");
  slow.noise.latency_ms = kMaxSensorDelayMs + 1;
  slow.noise.false_alarms_per_hour = 1e308;
  slow.open_ms = -1;
  const std::vector<PlanError> errors = validate_sensors(home, {slow});
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_NE(errors[0].message.find("false alarms per hour of sensor 'pir-kitchen' must be a number from 0 to 3600"),
            std::string::npos) << errors[0].message;
  EXPECT_NE(errors[1].message.find("latency of sensor 'pir-kitchen' must be from 0 ms to 3600000 ms"),
            std::string::npos) << errors[1].message;
  EXPECT_NE(errors[2].message.find("open time"), std::string::npos) << errors[2].message;

  std::vector<SensorDef> many;
  for (std::size_t i = 0; i <= kMaxSensors; ++i) {
    many.push_back(make_sensor(SensorKind::motion, "kitchen"));
    many.back().name = "pir-" + std::to_string(i);
    many.back().line = static_cast<int>(i) + 1;
  }
  const std::vector<PlanError> too_many = validate_sensors(home, many);
  ASSERT_EQ(too_many.size(), 1u);
  EXPECT_EQ(too_many[0].message, "the home has 1001 sensors; at most 1000 are allowed");
  EXPECT_EQ(too_many[0].line, 1001);
}

}  // namespace
}  // namespace cohabit::sim
