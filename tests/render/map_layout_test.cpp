// The map's layout (render/map_layout.h) on crafted crowded scenes of the PEIS-Home: the human
// on the couch over its mat, a busy kitchen, a bathroom full of firing sensors. The labels keep
// off each other and off the bodies, stay near what they name, and the frame draws them where
// the layout says.
#include <gtest/gtest.h>

#include <string>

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

const MapLabel* label_of(const MapLayout& map, MapLabelKind kind, const std::string& names) {
  for (const MapLabel& l : map.labels)
    if (l.kind == kind && l.names == names) return &l;
  return nullptr;
}

TEST(MapLayout, TheFixedSceneKeepsTheRulesAtEverySize) {
  for (const auto& [w, h] : {std::pair{960, 640}, std::pair{480, 320}, std::pair{1920, 1080}}) {
    const MapLayout map = renderer().map_layout(fixed_scene(), w, h);
    EXPECT_TRUE(keeps_the_rules(map, peis_plan(), std::to_string(w) + "x" + std::to_string(h)));
    EXPECT_TRUE(map.hidden().empty());
  }
}

TEST(MapLayout, EveryLabelIsNearWhatItNames) {
  const MapLayout map = renderer().map_layout(fixed_scene());
  const FrameLayout l = frame_layout(kDefaultFrameWidth, kDefaultFrameHeight);
  for (const MapLabel& label : map.labels) {
    ASSERT_TRUE(label.where.placed) << label.text;
    if (label.kind == MapLabelKind::room || label.kind == MapLabelKind::dirt) {
      EXPECT_EQ(label.where.soft, 0) << label.text << " lies in its room, clear of walls";
    } else {
      EXPECT_LE(box_gap(label.where.box, label.anchor), l.px(40)) << label.text << " is far from " << label.names;
    }
  }
  // The human's activity above the disc, the robot's action below, as before.
  const MapLabel* activity = label_of(map, MapLabelKind::activity, "human");
  ASSERT_NE(activity, nullptr);
  EXPECT_LE(activity->where.box.y1, map.bodies[0].box.y0);
  const MapLabel* action = label_of(map, MapLabelKind::action, "robot");
  ASSERT_NE(action, nullptr);
  EXPECT_GE(action->where.box.y0, map.bodies[1].box.y1);
}

TEST(MapLayout, TheHumanOnTheCouchOverItsLitMat) {
  Scene s = fixed_scene();
  s.human = {{3.0, 0.6}, 0.25, "relax"};
  s.sensors.push_back({"mat-couch", "pressure", {3.0, 0.6}, true});
  s.sensors.push_back({"tv-power", "appliance", {3.0, 3.7}, true});
  const MapLayout map = renderer().map_layout(s);
  EXPECT_TRUE(keeps_the_rules(map, peis_plan(), "couch"));
  const MapLabel* couch = label_of(map, MapLabelKind::item, "couch");
  ASSERT_NE(couch, nullptr);
  ASSERT_TRUE(couch->where.placed);
  EXPECT_LE(box_gap(couch->where.box, couch->anchor), 20.0F) << "the couch's name stays by the couch";
  const MapLabel* mat = label_of(map, MapLabelKind::sensor, "mat-couch");
  ASSERT_NE(mat, nullptr);
  EXPECT_TRUE(mat->where.placed);
}

TEST(MapLayout, ABusyKitchen) {
  Scene s = fixed_scene();
  s.human = {sim::Vec2{10.4, 7.25}, 0.25, "cook"};
  s.robot.position = {9.2, 4.0};
  s.robot.action = "robot-clean(kitchen) [wait]";
  s.appliances_on = {"stove", "fridge", "tv"};
  s.sensors = {{"pir-kitchen", "motion", {11.0, 4.0}, true},   {"appliance-stove", "appliance", {10.4, 7.65}, true},
               {"mat-chair-1", "pressure", {10.0, 4.8}, true}, {"mat-chair-2", "pressure", {10.0, 6.2}, true},
               {"contact-kitchen", "contact", {8.5, 5.0}, true}, {"fridge-door", "contact", {11.6, 7.3}, true}};
  s.dirt["kitchen"] = 7.25;
  const MapLayout map = renderer().map_layout(s);
  EXPECT_TRUE(keeps_the_rules(map, peis_plan(), "kitchen"));
  // The stove is named (with its state) off the diamond of its sensor: keeps_the_rules checks
  // no label covers a sensor symbol (the `st◇e` of issue 15).
  const MapLabel* stove = label_of(map, MapLabelKind::item, "stove");
  ASSERT_NE(stove, nullptr);
  EXPECT_EQ(stove->text, "stove ON");
}

TEST(MapLayout, AFullRoomListsWhatDoesNotFitInsteadOfOverlapping) {
  Scene s = fixed_scene();
  for (int i = 0; i < 80; ++i)
    s.sensors.push_back({"sensor-with-a-long-name-" + std::to_string(i), "motion",
                         {4.2 + 0.25 * (i % 9), 4.2 + 0.4 * (i / 9)}, true});
  const MapLayout map = renderer().map_layout(s, 480, 320);
  EXPECT_TRUE(keeps_the_rules(map, peis_plan(), "crowded", /*allow_hidden=*/true));
  EXPECT_FALSE(map.hidden().empty()) << "eighty long names do not fit on a small map";
  // Drawn all the same, with the hidden ones in the panel.
  const Image image = renderer().draw_frame(s, 480, 320);
  EXPECT_EQ(image.width, 480);
}

TEST(MapLayout, TheFrameDrawsTheActivityBoxWhereTheLayoutPutIt) {
  const Scene s = fixed_scene();
  const MapLayout map = renderer().map_layout(s);
  const Image image = renderer().draw_frame(s);
  const MapLabel* activity = label_of(map, MapLabelKind::activity, "human");
  ASSERT_NE(activity, nullptr);
  const Box& b = activity->where.box;
  // Inside the box's padding, left of the text: the box's blue.
  const Color c = image.at(static_cast<int>(b.x0 + 3), static_cast<int>(b.center().y));
  EXPECT_EQ(c.r, colors::kHuman.r);
  EXPECT_EQ(c.g, colors::kHuman.g);
  EXPECT_EQ(c.b, colors::kHuman.b);
}

TEST(MapLayout, NoPlanNoMap) {
  Scene s;
  const MapLayout map = renderer().map_layout(s);
  EXPECT_FALSE(map.has_map);
  EXPECT_TRUE(map.labels.empty());
}

}  // namespace
}  // namespace cohabit::render
