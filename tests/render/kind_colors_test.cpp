// render/kind_colors.h: a kind's colour depends on its name only, the shipped robot kinds have
// their fixed colours, and hashed kinds stay clear of them.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "render/kind_colors.h"

namespace cohabit::render {
namespace {

std::uint32_t hex(Color c) { return static_cast<std::uint32_t>(c.r) << 16 | static_cast<std::uint32_t>(c.g) << 8 | c.b; }

TEST(KindColors, Fnv1aIsTheStandardHash) {
  // The published FNV-1a 32-bit test vectors: the colours cannot drift with a compiler or machine.
  EXPECT_EQ(fnv1a(""), 0x811C9DC5U);
  EXPECT_EQ(fnv1a("a"), 0xE40C292CU);
  EXPECT_EQ(fnv1a("foobar"), 0xBF9CF968U);
}

TEST(KindColors, RobotKindsOfTheShippedDomainsHaveFixedDistinctColours) {
  std::set<std::uint32_t> seen;
  for (const char* kind : {"robot-move", "robot-clean", "robot-stay", "robot-sleep", "robot-get-drink", "robot-deliver", "robot-look"})
    seen.insert(hex(kind_color(kind)));
  EXPECT_EQ(seen.size(), 7u);
  EXPECT_EQ(hex(kind_color("robot-move")), 0x4E79A7U);
  EXPECT_EQ(hex(kind_color("robot-clean")), 0xF28E2BU);
  // Every wait is the robot idling: one light grey, as is "idle"; walks have their own.
  EXPECT_EQ(kind_color("robot-wait"), kind_color("wait"));
  EXPECT_EQ(kind_color("robot-wait-long"), kind_color("wait"));
  EXPECT_EQ(kind_color("idle"), kind_color("wait"));
  EXPECT_NE(kind_color("walk"), kind_color("wait"));
}

TEST(KindColors, HashedKindsAvoidTheFixedColours) {
  std::set<std::uint32_t> fixed;
  for (const char* kind : {"robot-move", "robot-clean", "robot-stay", "robot-sleep", "robot-get-drink", "robot-deliver",
                           "robot-look", "wait", "walk"})
    fixed.insert(hex(kind_color(kind)));
  // The human's sleep is not the robot's robot-sleep; neither are other names.
  for (const char* kind : {"sleep", "bathe", "breakfast", "relax", "read", "cook", "lunch", "tea", "nap", "robot-fly", "move"})
    EXPECT_EQ(fixed.count(hex(kind_color(kind))), 0u) << kind;
  EXPECT_NE(kind_color("sleep"), kind_color("robot-sleep"));
  // The PEIS-Home morning's activities all differ, so its timeline and agendas read at a glance.
  std::set<std::uint32_t> morning;
  for (const char* kind : {"sleep", "bathe", "breakfast", "relax", "read", "cook", "lunch"}) morning.insert(hex(kind_color(kind)));
  EXPECT_EQ(morning.size(), 7u);
}

TEST(KindColors, TheSameNameTheSameColour) {
  const std::string a = "watch-tv", b = std::string("watch-") + "tv";
  EXPECT_EQ(kind_color(a), kind_color(b));
  EXPECT_EQ(hex_color(rgb(0x4E79A7)), "#4e79a7");
  EXPECT_TRUE(is_dark(rgb(0x2B3440)));
  EXPECT_FALSE(is_dark(rgb(0xF4F1EA)));
}

}  // namespace
}  // namespace cohabit::render
