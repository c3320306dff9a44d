// Frames of a home with several robots (Scene::more_robots): every robot drawn like the first
// (disc, heading, battery gauge) where it is, a body of the map's layout that labels keep off,
// labelled with its name and action, listed in the panel with its battery; and a one-robot
// scene drawn as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>
#include <vector>

#include "render/frame_layout.h"
#include "render/map_layout.h"
#include "render/renderer.h"
#include "tests/render/map_checks.h"
#include "tests/render/test_scene.h"

namespace cohabit::render {
namespace {

using test::fixed_scene;
using test::keeps_the_rules;
using test::peis_plan;

Renderer& renderer() {
  static Renderer r;
  return r;
}

bool near(Color got, Color want, int tolerance = 2) {
  return std::abs(got.r - want.r) <= tolerance && std::abs(got.g - want.g) <= tolerance &&
         std::abs(got.b - want.b) <= tolerance;
}

std::string describe(Color c) {
  return "rgb(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

bool same(Color a, Color b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }

Color pixel(const Image& image, Point p) { return image.at(static_cast<int>(p.x), static_cast<int>(p.y)); }

/// The battery gauge's colours (render/frame_map.cpp, render/frame_panel.cpp).
const Color kBatteryGood = rgb(0x3BA55C);
const Color kBatteryLow = rgb(0xE0A800);
const Color kBatteryEmpty = rgb(0xD93025);

/// The second robot: a bigger disc heading up, in the living room's free right half.
constexpr sim::Vec2 kTableAt{5.0, 2.0};
/// The third robot: in the bathroom, clear of the sink and the walls.
constexpr sim::Vec2 kMopAt{5.2, 5.5};

/// The fixed scene with two more robots, all three named (as app/frames.cpp names several).
Scene three_robots() {
  Scene s = fixed_scene();
  s.robot.name = "vac";
  s.more_robots.push_back({kTableAt, std::numbers::pi / 2, 0.3, "robot-move(hall)", 0.3, "table"});
  s.more_robots.push_back({kMopAt, std::numbers::pi, 0.17, "", 0.1, "mop"});
  return s;
}

/// A point of robot `view`'s disc clear of its heading arrow: half its radius to the arrow's side.
sim::Vec2 beside_the_arrow(const RobotView& view) {
  const double r = view.radius * 0.5;
  return view.position + sim::Vec2{-std::sin(view.heading) * r, std::cos(view.heading) * r};
}

/// The action label naming `names`, or null.
const MapLabel* action_of(const MapLayout& map, const std::string& names) {
  for (const MapLabel& l : map.labels)
    if (l.kind == MapLabelKind::action && l.names == names) return &l;
  return nullptr;
}

/// The square around robot `view`'s disc and ring in a frame of `l` mapped as `map`.
Box disc_box(const MapLayout& map, const RobotView& view,
             const FrameLayout& l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight)) {
  const Point c = map.transform(view.position);
  const float r = robot_radius(view, l, map.transform) + l.px(1.5F);
  return {c.x - r, c.y - r, c.x + r, c.y + r};
}

/// World point of pixel `p` (the inverse of MapTransform).
sim::Vec2 world_of(const MapTransform& t, Point p) {
  return {t.min_x + static_cast<double>(p.x - t.ox) / t.k, t.max_y - static_cast<double>(p.y - t.oy) / t.k};
}

TEST(SeveralRobots, EachRobotsDiscIsDrawnWhereItIs) {
  const Scene s = three_robots();
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  const MapTransform t = map_transform(*s.plan, l);
  const Image image = renderer().draw_frame(s);
  const Image one = renderer().draw_frame(fixed_scene());
  for (std::size_t k = 0; k < robot_count(s); ++k) {
    const RobotView& view = robot_view(s, k);
    const Point at = t(beside_the_arrow(view));
    EXPECT_TRUE(near(pixel(image, at), colors::kRobot)) << robot_name(s, k) << ": " << describe(pixel(image, at));
    // Its white heading arrow, three quarters of the radius ahead of the centre.
    const sim::Vec2 ahead{std::cos(view.heading) * view.radius * 0.75, std::sin(view.heading) * view.radius * 0.75};
    EXPECT_TRUE(near(pixel(image, t(view.position + ahead)), colors::kWhite, 40)) << robot_name(s, k);
    // Without the extra robots there is floor there: the disc is the new code's.
    if (k > 0) {
      EXPECT_FALSE(near(pixel(one, at), colors::kRobot, 40)) << robot_name(s, k);
    }
  }
}

TEST(SeveralRobots, EachRobotHasABatteryGaugeFilledToItsCharge) {
  const Scene s = three_robots();
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  const MapTransform t = map_transform(*s.plan, l);
  const Image image = renderer().draw_frame(s);
  const Color want[] = {kBatteryGood, kBatteryLow, kBatteryEmpty};
  for (std::size_t k = 0; k < robot_count(s); ++k) {
    const RobotView& view = robot_view(s, k);
    const Point c = t(view.position);
    const float rr = robot_radius(view, l, t);
    // The gauge stands at the disc's right, as tall as the disc, filled from the bottom.
    const float x = c.x + rr + l.px(4) + l.px(5) / 2;
    // The bottom row (the mop's 10 % are under two pixels) and near the top.
    const Point bottom{x, c.y + rr - 0.5F}, top{x, c.y - rr + 1.5F};
    EXPECT_TRUE(near(pixel(image, bottom), want[k])) << robot_name(s, k) << ": " << describe(pixel(image, bottom));
    EXPECT_TRUE(near(pixel(image, top), colors::kWhite)) << robot_name(s, k) << " is not full";
  }
}

TEST(SeveralRobots, EachRobotIsABodyOfTheLayoutAfterTheFirst) {
  const Scene s = three_robots();
  const MapLayout map = renderer().map_layout(s);
  ASSERT_GE(map.bodies.size(), 5u);
  EXPECT_EQ(map.bodies[0].kind, BodyKind::human);
  const char* names[] = {"vac", "table", "mop"};
  for (std::size_t k = 0; k < 3; ++k) {
    const MapBody& b = map.bodies[1 + k];
    EXPECT_EQ(b.kind, BodyKind::robot) << k;
    EXPECT_EQ(b.name, names[k]);
    const Point c = map.transform(robot_view(s, k).position);
    EXPECT_FLOAT_EQ(b.center.x, c.x);
    EXPECT_FLOAT_EQ(b.center.y, c.y);
    EXPECT_GT(b.radius, map.transform.len(robot_view(s, k).radius)) << "the ring is part of the body";
    // The box holds the disc with its ring and the battery gauge at its right.
    EXPECT_TRUE(disc_box(map, robot_view(s, k)).inside(b.box)) << names[k] << " " << test::describe(b.box);
    EXPECT_GT(b.box.x1, c.x + b.radius) << names[k] << ": the gauge";
  }
  // The table is the bigger robot, and drawn so.
  EXPECT_GT(map.bodies[2].radius, map.bodies[1].radius);
  // The items follow the robots.
  EXPECT_EQ(map.bodies[4].kind, BodyKind::item);
  EXPECT_EQ(map.bodies[4].name, peis_plan().items.front().name);
}

TEST(SeveralRobots, EachRobotIsLabelledWithItsNameAndAction) {
  const Scene s = three_robots();
  const MapLayout map = renderer().map_layout(s);
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  const std::pair<const char*, const char*> want[] = {
      {"vac", "vac: robot-move(kitchen)"}, {"table", "table: robot-move(hall)"}, {"mop", "mop: idle"}};
  for (std::size_t k = 0; k < 3; ++k) {
    const MapLabel* label = action_of(map, want[k].first);
    ASSERT_NE(label, nullptr) << want[k].first;
    EXPECT_EQ(label->text, want[k].second);
    ASSERT_TRUE(label->where.placed) << label->text;
    EXPECT_EQ(label->owner, -1) << "like the first robot's, no robot's label may lie on its disc";
    // Near its robot, or joined to it by a leader line (the first robot's longer label finds no
    // room in the narrow hall and goes beside it into the kitchen).
    EXPECT_TRUE(box_gap(label->where.box, map.bodies[1 + k].box) <= l.px(40) || label->where.leader)
        << label->text << " is far from its robot with no leader line";
    EXPECT_LE(box_gap(label->where.box, map.bodies[1 + k].box), l.px(80)) << label->text;
  }
  // Three action labels, one per robot, and no "robot" label left from the one-robot scene.
  int actions = 0;
  for (const MapLabel& label : map.labels) actions += label.kind == MapLabelKind::action ? 1 : 0;
  EXPECT_EQ(actions, 3);
  EXPECT_EQ(action_of(map, "robot"), nullptr);
}

TEST(SeveralRobots, LabelsKeepOffEveryRobotAtEverySize) {
  const Scene s = three_robots();
  for (const auto& [w, h] : {std::pair{960, 640}, std::pair{480, 320}, std::pair{1920, 1080}}) {
    const std::string where = "three robots " + std::to_string(w) + "x" + std::to_string(h);
    const MapLayout map = renderer().map_layout(s, w, h);
    EXPECT_TRUE(keeps_the_rules(map, peis_plan(), where));
    EXPECT_TRUE(map.hidden().empty());
    // And against the discs as the scene places them, not only as the layout says.
    for (std::size_t k = 0; k < robot_count(s); ++k) {
      const Box disc = disc_box(map, robot_view(s, k), frame_layout(w, h));
      for (const MapLabel& label : map.labels)
        EXPECT_FALSE(label.where.placed && label.where.box.intersects(disc))
            << where << ": '" << label.text << "' covers " << robot_name(s, k);
    }
  }
}

TEST(SeveralRobots, ARobotWhereALabelWasPushesTheLabelAway) {
  // In the one-robot scene the first robot's action sits right below it; a second robot parked
  // on that spot must move it (and every other label) off its disc.
  const Scene one = fixed_scene();
  const MapLayout before = renderer().map_layout(one);
  const MapLabel* label = action_of(before, "robot");
  ASSERT_NE(label, nullptr);
  Scene two = one;
  two.more_robots.push_back({world_of(before.transform, label->where.box.center()), 0.0, 0.17, "robot-wait", 1.0});
  const MapLayout after = renderer().map_layout(two);
  ASSERT_EQ(after.bodies[2].kind, BodyKind::robot);
  EXPECT_TRUE(label->where.box.intersects(after.bodies[2].box)) << "the robot is parked on the old label";
  EXPECT_TRUE(keeps_the_rules(after, peis_plan(), "a robot on the label's spot"));
  // Unnamed robots among several are still told apart.
  const MapLabel* first = action_of(after, "robot");
  const MapLabel* second = action_of(after, "robot 2");
  ASSERT_NE(first, nullptr);
  ASSERT_NE(second, nullptr);
  EXPECT_EQ(first->text, "robot: robot-move(kitchen)");
  EXPECT_EQ(second->text, "robot 2: robot-wait");
}

/// The rows of the panel's battery bars, top to bottom, with their fill colours: runs of a
/// battery colour down the column just inside the bars' left end.
std::vector<Color> battery_bars(const Image& image, const FrameLayout& l) {
  const int x = static_cast<int>(l.panel_x + l.px(16)) + 1;
  std::vector<Color> bars;
  bool in_bar = false;
  for (int y = static_cast<int>(l.header); y < image.height; ++y) {
    const Color c = image.at(x, y);
    const bool battery = near(c, kBatteryGood) || near(c, kBatteryLow) || near(c, kBatteryEmpty);
    if (battery && !in_bar) bars.push_back(c);
    in_bar = battery;
  }
  return bars;
}

TEST(SeveralRobots, ThePanelListsEachRobotWithItsBattery) {
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  const Image before = renderer().draw_frame(fixed_scene());
  const std::vector<Color> one = battery_bars(before, l);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_TRUE(near(one[0], kBatteryGood));
  // Three robots: three bars in the robots' order, each under a line of text (its caption).
  const Image image = renderer().draw_frame(three_robots());
  const std::vector<Color> three = battery_bars(image, l);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_TRUE(near(three[0], kBatteryGood));
  EXPECT_TRUE(near(three[1], kBatteryLow));
  EXPECT_TRUE(near(three[2], kBatteryEmpty));
  // The robots' lines of text: the panel's top differs from the one-robot panel's in many pixels
  // more than the two extra bars cover.
  int changed = 0;
  for (int y = static_cast<int>(l.header); y < static_cast<int>(l.header + l.px(140)); ++y)
    for (int x = static_cast<int>(l.panel_x) + 2; x < l.width; ++x)
      changed += same(image.at(x, y), before.at(x, y)) ? 0 : 1;
  EXPECT_GT(changed, 200);
}

TEST(SeveralRobots, ManyRobotsAreCountedInThePanelNotListed) {
  Scene s = fixed_scene();
  // Seven robots in a row across the bedroom and the living room's floor (kPanelRobots is 5:
  // four get a line and a bar, "and 3 more robots on the map" stands for the rest).
  for (int k = 0; k < 6; ++k)
    s.more_robots.push_back({{0.6 + 0.5 * k, 2.6}, 0.0, 0.15, "", 0.9, "r" + std::to_string(k + 2)});
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  const Image image = renderer().draw_frame(s);
  EXPECT_EQ(battery_bars(image, l).size(), 4u);
  // Every robot is still drawn.
  const MapTransform t = map_transform(*s.plan, l);
  for (const RobotView& r : s.more_robots)
    EXPECT_TRUE(near(pixel(image, t(beside_the_arrow(r))), colors::kRobot)) << r.name;
}

bool same_pixels(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.rgba == b.rgba;
}

TEST(SeveralRobots, OneRobotSceneIsDrawnAsBefore) {
  const Scene one = fixed_scene();
  const MapLayout map = renderer().map_layout(one);
  // Its label is its bare action, named "robot"; its body is "robot" right after the human's.
  const MapLabel* label = action_of(map, "robot");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->text, "robot-move(kitchen)");
  EXPECT_EQ(map.bodies[1].name, "robot");
  EXPECT_EQ(map.bodies[2].kind, BodyKind::item);
  // A scene that had more robots and lost them again draws the very same pixels (nothing of the
  // several-robot path is left behind), at every size.
  Scene again = three_robots();
  again.more_robots.clear();
  again.robot.name.clear();
  for (const auto& [w, h] : {std::pair{960, 640}, std::pair{480, 320}})
    EXPECT_TRUE(same_pixels(renderer().draw_frame(one, w, h), renderer().draw_frame(again, w, h))) << w << "x" << h;
  // An unnamed idle robot says "idle" alone.
  Scene idle = fixed_scene();
  idle.robot.action.clear();
  const MapLayout idle_map = renderer().map_layout(idle);
  ASSERT_NE(action_of(idle_map, "robot"), nullptr);
  EXPECT_EQ(action_of(idle_map, "robot")->text, "idle");
}

TEST(SeveralRobots, AddingARobotChangesTheMapOnlyWhereItAndTheRobotLabelsAre) {
  // Away from the new robot, its label and the robots' labels (the first one's now carries its
  // name), the map is pixel for pixel the one-robot map: the first robot, the human, furniture,
  // sensors and the other labels do not move.
  const Scene one = fixed_scene();
  Scene two = fixed_scene();
  two.more_robots.push_back({kMopAt, 0.0, 0.17, "robot-wait", 0.9});
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  const MapLayout before = renderer().map_layout(one), after = renderer().map_layout(two);
  std::vector<Box> changed{after.bodies[2].box};
  for (const MapLayout* m : {&before, &after})
    for (const MapLabel& label : m->labels)
      if (label.kind == MapLabelKind::action) {
        ASSERT_FALSE(label.where.leader) << label.text << ": a leader line would need excluding too";
        changed.push_back(label.where.box);
      }
  // The other labels are where they were.
  for (const MapLabel& label : before.labels) {
    if (label.kind == MapLabelKind::action) continue;
    const auto it = std::find_if(after.labels.begin(), after.labels.end(), [&](const MapLabel& a) {
      return a.kind == label.kind && a.names == label.names;
    });
    ASSERT_NE(it, after.labels.end()) << label.text;
    EXPECT_EQ(test::describe(it->where.box), test::describe(label.where.box)) << label.text;
  }
  const Image a = renderer().draw_frame(one), b = renderer().draw_frame(two);
  int differ = 0, inside = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < static_cast<int>(l.panel_x); ++x) {
      const bool excluded = std::any_of(changed.begin(), changed.end(), [&](const Box& box) {
        return static_cast<float>(x) >= box.x0 - 2 && static_cast<float>(x) <= box.x1 + 2 &&
               static_cast<float>(y) >= box.y0 - 2 && static_cast<float>(y) <= box.y1 + 2;
      });
      const bool kept = same(a.at(x, y), b.at(x, y));
      if (excluded) inside += kept ? 0 : 1;
      else differ += kept ? 0 : 1;
    }
  EXPECT_EQ(differ, 0) << "pixels changed away from the robots and their labels";
  EXPECT_GT(inside, 50) << "the new robot is drawn";
}

}  // namespace
}  // namespace cohabit::render
