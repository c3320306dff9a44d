// The timeline picture: bars in their kinds' colours where their times are, markers across the
// lanes, labels that do not fit going below, the height following the labels.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "render/color.h"
#include "render/kind_colors.h"
#include "render/png.h"
#include "render/renderer.h"

namespace cohabit::render {
namespace {

Renderer& renderer() {
  static Renderer r;
  return r;
}

constexpr sim::SimTime kMin = 60'000;

Timeline morning() {
  Timeline t;
  t.title = "test morning";
  t.span_ms = 300 * kMin;
  t.lanes.push_back({"human (A1)",
                     {{0, 30 * kMin, "sleep", "sleep"},
                      {30 * kMin, 31 * kMin, "go(livingroom)", "walk"},
                      {31 * kMin, 131 * kMin, "relax", "relax"},
                      {131 * kMin, 300 * kMin, "cook", "cook"}}});
  t.lanes.push_back({"robot",
                     {{0, 2 * kMin, "move(hall)", "robot-move"},
                      {2 * kMin, 4 * kMin, "move(kitchen)", "robot-move"},
                      {4 * kMin, 14 * kMin, "clean(kitchen)", "robot-clean"},
                      {14 * kMin, 300 * kMin, "wait", "wait"}}});
  t.markers.push_back({131 * kMin, "branch at node 79: observed human-in = livingroom"});
  return t;
}

bool near(Color a, Color b, int tol = 2) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

TEST(RenderTimeline, BarsAreWhereTheirTimesAreInTheirKindsColour) {
  const Timeline t = morning();
  const TimelineLayout l = renderer().timeline_layout(t);
  const Image image = renderer().draw_timeline(t);
  ASSERT_EQ(image.width, kTimelineWidth);
  ASSERT_EQ(image.height, l.height);
  ASSERT_EQ(l.lane_top.size(), 2u);
  // Near the top edge of the bar (below its border, above its label).
  const auto at = [&](std::size_t lane, double minute) {
    return image.at(static_cast<int>(l.x_of(minute * kMin)), static_cast<int>(l.lane_top[lane] + 3));
  };
  const auto colors = timeline_colors(t);
  EXPECT_TRUE(near(at(0, 80), colors.at("relax")));
  EXPECT_TRUE(near(at(0, 200), colors.at("cook")));
  EXPECT_TRUE(near(at(1, 9), colors.at("robot-clean")));
  EXPECT_TRUE(near(at(1, 200), colors.at("wait")));
  // After the span: no bar.
  EXPECT_TRUE(near(image.at(kTimelineWidth - 5, static_cast<int>(l.lane_top[0] + 3)), colors::kWhite));
}

TEST(RenderTimeline, EveryKindHasAColourOfItsOwn) {
  const auto colors = timeline_colors(morning());
  // sleep, relax, cook, move, clean: five colours, all different; walks and waits grey.
  std::set<std::uint32_t> seen;
  for (const char* kind : {"sleep", "relax", "cook", "robot-move", "robot-clean"}) {
    const Color c = colors.at(kind);
    seen.insert(static_cast<std::uint32_t>(c.r) << 16 | c.g << 8 | c.b);
  }
  EXPECT_EQ(seen.size(), 5u);
  EXPECT_EQ(colors.at("wait"), colors.at("idle"));
  EXPECT_NE(colors.at("walk"), colors.at("wait"));
}

TEST(RenderTimeline, AKindHasItsColourWhateverComesFirst) {
  // The same kinds in another order of first appearance (the robot cleans before it moves, the
  // human cooks before relaxing) and with a kind the morning lacks: every shared kind keeps its
  // colour, in the colour table and in the pixels.
  Timeline other;
  other.span_ms = 60 * kMin;
  other.lanes.push_back({"human", {{0, 20 * kMin, "cook", "cook"}, {20 * kMin, 40 * kMin, "tea", "tea"},
                                   {40 * kMin, 60 * kMin, "relax", "relax"}}});
  other.lanes.push_back({"robot", {{0, 30 * kMin, "clean(r1)", "robot-clean"}, {30 * kMin, 60 * kMin, "move(r2)", "robot-move"}}});
  const auto a = timeline_colors(morning());
  const auto b = timeline_colors(other);
  for (const char* kind : {"cook", "relax", "robot-clean", "robot-move", "wait", "walk"}) EXPECT_EQ(a.at(kind), b.at(kind)) << kind;
  EXPECT_EQ(b.at("robot-clean"), kind_color("robot-clean"));
  const TimelineLayout l = renderer().timeline_layout(other);
  const Image image = renderer().draw_timeline(other);
  const auto at = [&](std::size_t lane, double minute) {
    return image.at(static_cast<int>(l.x_of(minute * kMin)), static_cast<int>(l.lane_top[lane] + 3));
  };
  EXPECT_TRUE(near(at(1, 15), a.at("robot-clean")));
  EXPECT_TRUE(near(at(1, 45), a.at("robot-move")));
  EXPECT_TRUE(near(at(0, 10), a.at("cook")));
}

TEST(RenderTimeline, LabelsThatDoNotFitGoBelowTheirBar) {
  const TimelineLayout l = renderer().timeline_layout(morning());
  const auto& human = l.bar_labels[0];
  EXPECT_TRUE(human[0].inside);   // sleep: 30 minutes is wide enough
  EXPECT_FALSE(human[1].inside);  // go(livingroom): one minute is not
  EXPECT_TRUE(human[1].shown);
  EXPECT_GT(human[1].baseline, l.lane_top[0] + l.bar_height);
  EXPECT_LT(human[1].baseline, l.lane_top[1]);  // and above the next lane
  // Two narrow neighbours do not share a row.
  const auto& robot = l.bar_labels[1];
  EXPECT_FALSE(robot[0].inside);
  EXPECT_FALSE(robot[1].inside);
  EXPECT_NE(robot[0].baseline, robot[1].baseline);
}

TEST(RenderTimeline, MarkerIsDrawnAcrossTheLanes) {
  const Timeline t = morning();
  const TimelineLayout l = renderer().timeline_layout(t);
  const Image image = renderer().draw_timeline(t);
  ASSERT_EQ(l.marker_labels.size(), 1u);
  EXPECT_TRUE(l.marker_labels[0].shown);
  EXPECT_LT(l.marker_labels[0].baseline, l.lanes_top);
  // Some marker red on the marker's column between the lanes.
  const int x = static_cast<int>(l.marker_labels[0].anchor_x);
  int red = 0;
  for (int y = static_cast<int>(l.lanes_top); y < static_cast<int>(l.axis_y); ++y)
    for (int dx = -1; dx <= 1; ++dx) red += near(image.at(x + dx, y), colors::kMarker, 40) ? 1 : 0;
  EXPECT_GT(red, 10);
  // Without the marker the picture is shorter (no marker row) and has no marker red there.
  Timeline plain = morning();
  plain.markers.clear();
  EXPECT_LT(renderer().timeline_layout(plain).height, l.height);
}

TEST(RenderTimeline, DeterministicAndDecodable) {
  const std::string a = encode_png(renderer().draw_timeline(morning()));
  const std::string b = encode_png(renderer().draw_timeline(morning()));
  EXPECT_EQ(a, b);
  const auto back = decode_png(a);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->width, kTimelineWidth);
}

TEST(RenderTimeline, EmptyTimelineStillDraws) {
  Timeline t;
  t.title = "nothing happened";
  const Image image = renderer().draw_timeline(t, 400);
  EXPECT_EQ(image.width, 400);
  EXPECT_GT(image.height, 40);
}

}  // namespace
}  // namespace cohabit::render
