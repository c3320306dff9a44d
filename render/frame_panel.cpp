// The header strip and the side panel of a frame, and the frame's layout.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "render/frame_layout.h"

namespace cohabit::render {

namespace {

constexpr float kReferenceWidth = 960.0F;
constexpr float kReferenceHeight = 640.0F;
constexpr float kPanelWidth = 290.0F;  // at the reference size
constexpr std::size_t kPanelRobots = 5;  // robots with a line and a bar in the panel, at most

/// Writes the panel top to bottom; `y` is the baseline of the next line.
class PanelWriter {
 public:
  PanelWriter(Canvas& c, const FrameLayout& l) : c_(c), l_(l) {
    x_ = l.panel_x + l.px(16);
    width_ = static_cast<int>(static_cast<float>(l.width) - x_ - l.px(14));
    y_ = l.header + l.px(10);
  }

  void section(const std::string& title) {
    y_ += l_.px(14) + static_cast<float>(c_.metrics(l_.text_small).ascender);
    c_.text(x_, y_, title, l_.text_small, colors::kMuted);
    c_.fill_rect(x_, y_ + l_.px(4), x_ + static_cast<float>(width_), y_ + l_.px(4) + 1, colors::kMuted.with_alpha(90));
    y_ += l_.px(6);
  }

  /// Text wrapped over at most `max_lines` lines (the last one ellipsized).
  void text(const std::string& s, Color color, int max_lines = 2) {
    std::vector<std::string> lines = c_.wrap(s, l_.text_normal, width_);
    if (static_cast<int>(lines.size()) > max_lines) {
      std::string rest;
      for (std::size_t i = static_cast<std::size_t>(max_lines) - 1; i < lines.size(); ++i) rest += (rest.empty() ? "" : " ") + lines[i];
      lines.resize(static_cast<std::size_t>(max_lines));
      lines.back() = c_.fit(rest, l_.text_normal, width_);
    }
    for (const std::string& line : lines) {
      y_ += static_cast<float>(c_.metrics(l_.text_normal).height);
      c_.text(x_, y_, line, l_.text_normal, color);
    }
  }

  /// A horizontal bar filled to `fraction`, with `caption` at its right.
  void bar(double fraction, Color fill, const std::string& caption) {
    const float h = l_.px(9);
    const int caption_w = c_.text_width(caption, l_.text_small);
    const float bar_w = static_cast<float>(width_ - caption_w) - l_.px(8);
    const float top = y_ + l_.px(6);
    c_.fill_rect(x_, top, x_ + bar_w, top + h, rgb(0xC9CED6));
    c_.fill_rect(x_, top, x_ + bar_w * static_cast<float>(std::clamp(fraction, 0.0, 1.0)), top + h, fill);
    c_.text(x_ + static_cast<float>(width_), top + h, caption, l_.text_small, colors::kText, Align::right);
    y_ = top + h;
  }

  /// A name on the left and a value on the right of one line.
  void pair(const std::string& name, const std::string& value) {
    y_ += static_cast<float>(c_.metrics(l_.text_normal).height);
    const int vw = c_.text_width(value, l_.text_normal);
    c_.text(x_, y_, c_.fit(name, l_.text_normal, width_ - vw - static_cast<int>(l_.px(8))), l_.text_normal, colors::kText);
    c_.text(x_ + static_cast<float>(width_), y_, value, l_.text_normal, colors::kText, Align::right);
  }

  [[nodiscard]] float y() const noexcept { return y_; }
  [[nodiscard]] float x() const noexcept { return x_; }
  [[nodiscard]] int width() const noexcept { return width_; }

 private:
  Canvas& c_;
  const FrameLayout& l_;
  float x_ = 0, y_ = 0;
  int width_ = 0;
};

/// The legend, two columns at the bottom of the panel; returns its top.
float draw_legend(Canvas& c, const FrameLayout& l) {
  const float x0 = l.panel_x + l.px(16);
  const float col = (static_cast<float>(l.width) - x0 - l.px(14)) / 2;
  const float row = l.px(20);
  const float top = static_cast<float>(l.height) - l.px(12) - 4 * row;
  c.text(x0, top - l.px(6), "LEGEND", l.text_small, colors::kMuted);
  const float r = l.px(6);
  const auto at = [&](int i) { return Point{x0 + col * static_cast<float>(i % 2) + r, top + row * static_cast<float>(i / 2) + row / 2}; };
  const auto caption = [&](int i, const char* s) {
    const Point p = at(i);
    c.text(p.x + r + l.px(8), p.y + static_cast<float>(c.metrics(l.text_small).ascender) / 2 - 1, s, l.text_small, colors::kText);
  };
  c.disc(at(0), r, colors::kRobot);
  caption(0, "robot, battery");
  c.disc(at(1), r, colors::kHuman);
  caption(1, "human");
  Point p = at(2);
  c.fill_rounded_rect(p.x - r, p.y - r, p.x + r, p.y + r, l.px(2), colors::kDock);
  caption(2, "dock");
  p = at(3);
  c.fill_rect(p.x - r, p.y - r, p.x + r, p.y + r, colors::kApplianceOn);
  caption(3, "appliance on");
  p = at(4);
  c.disc(p, r * 1.6F, colors::kSensorLit.with_alpha(70));
  c.disc(p, r * 0.8F, colors::kSensorLit);
  caption(4, "sensor firing");
  c.disc(at(5), r * 0.8F, colors::kSensorOff);
  caption(5, "sensor quiet");
  p = at(6);
  for (int k = 0; k < 3; ++k)
    c.disc({p.x - r * 0.6F + static_cast<float>(k) * r * 0.6F, p.y + (k == 1 ? -r * 0.4F : r * 0.3F)}, l.px(1.8F), colors::kDirt);
  caption(6, "dirt");
  p = at(7);
  c.line({p.x - r, p.y}, {p.x + r, p.y}, l.px(3), colors::kDoor);
  caption(7, "door");
  return top - l.px(6) - static_cast<float>(c.metrics(l.text_small).ascender);
}

}  // namespace

FrameLayout frame_layout(int width, int height) {
  FrameLayout l;
  l.width = width;
  l.height = height;
  l.scale = std::min(static_cast<float>(width) / kReferenceWidth, static_cast<float>(height) / kReferenceHeight);
  const auto size = [&](float reference) { return std::max(7, static_cast<int>(std::lround(reference * l.scale))); };
  l.text_tiny = size(10);
  l.text_small = size(11);
  l.text_normal = size(13);
  l.text_large = size(16);
  l.text_clock = size(22);
  l.header = std::round(l.px(40));
  l.panel_x = std::round(static_cast<float>(width) - std::min(static_cast<float>(width) * 0.45F, l.px(kPanelWidth)));
  return l;
}

std::string clock_text(sim::SimTime ms) {
  const long long s = std::max<long long>(0, ms / 1000);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

void draw_header(Canvas& c, const Scene& scene, const FrameLayout& l) {
  c.fill_rect(0, 0, static_cast<float>(l.width), l.header, colors::kHeader);
  const LineMetrics m = c.metrics(l.text_large);
  const float baseline = std::round(l.header / 2 + static_cast<float>(m.ascender - m.descender) / 2);
  const std::string clock = clock_text(scene.clock_ms);
  const int clock_w = c.text(static_cast<float>(l.width) - l.px(16), baseline + l.px(2), clock, l.text_clock,
                             colors::kHeaderText, Align::right);
  const float label_right = static_cast<float>(l.width) - l.px(16) - static_cast<float>(clock_w) - l.px(8);
  c.text(label_right, baseline, "sim time", l.text_small, colors::kHeaderText.with_alpha(170), Align::right);
  const int title_room = static_cast<int>(label_right - l.px(80) - l.px(16));
  c.text(l.px(16), baseline, c.fit(scene.title, l.text_large, title_room), l.text_large, colors::kHeaderText);
}

void draw_panel(Canvas& c, const Scene& scene, const FrameLayout& l, const std::vector<std::string>& hidden_labels) {
  c.fill_rect(l.panel_x, l.header, static_cast<float>(l.width), static_cast<float>(l.height), colors::kPanel);
  c.fill_rect(l.panel_x, l.header, l.panel_x + 1, static_cast<float>(l.height), colors::kMuted.with_alpha(120));
  const float legend_top = draw_legend(c, l);
  PanelWriter w(c, l);

  // One line and battery bar per robot ("name: action" with several, render::robot_caption()).
  const std::size_t robots = robot_count(scene);
  w.section(robots == 1 ? "ROBOT" : "ROBOTS");
  // A long list of robots would push the human and the policy into the legend: the first few
  // are shown, the rest counted (they are all on the map).
  const std::size_t shown = robots <= kPanelRobots ? robots : kPanelRobots - 1;
  for (std::size_t k = 0; k < shown; ++k) {
    const RobotView& robot = robot_view(scene, k);
    // Two lines for one robot or a few, one each (ellipsized) when there are more.
    w.text(robot_caption(scene, k), colors::kText, robots <= 3 ? 2 : 1);
    const double battery = std::clamp(robot.battery, 0.0, 1.0);
    w.bar(battery, battery > 0.5 ? rgb(0x3BA55C) : battery > 0.2 ? rgb(0xE0A800) : rgb(0xD93025),
          "battery " + std::to_string(static_cast<int>(std::lround(battery * 100))) + "%");
  }
  if (shown < robots) w.text("and " + std::to_string(robots - shown) + " more robots on the map", colors::kMuted, 1);

  w.section("HUMAN");
  w.text(scene.human.activity.empty() ? "idle" : scene.human.activity, colors::kText);

  w.section("POLICY NODE");
  w.text(scene.panel.policy_node.empty() ? "none" : scene.panel.policy_node, colors::kText, 3);

  w.section("RECOGNIZED AGENDAS");
  if (scene.panel.agendas.empty()) {
    w.text(scene.panel.recognizer_status.empty() ? "none" : scene.panel.recognizer_status, colors::kMuted);
  } else {
    const float row = static_cast<float>(c.metrics(l.text_normal).height) + l.px(15);
    for (const auto& [name, p] : scene.panel.agendas) {
      if (w.y() + row > legend_top - l.px(40)) break;  // keep clear of the legend
      char value[16];
      std::snprintf(value, sizeof value, "%.2f", p);
      w.pair(name, value);
      w.bar(p, colors::kHuman, "");
    }
  }
  std::vector<std::string> notes = scene.panel.extra_lines;
  // Labels the map had no free spot for are named here rather than drawn over something.
  if (!hidden_labels.empty()) {
    std::string line = "not on the map:";
    for (const std::string& h : hidden_labels) line += " " + h + (&h == &hidden_labels.back() ? "" : ",");
    notes.push_back(line);
  }
  if (!notes.empty()) {
    w.section("NOTES");
    for (const std::string& line : notes) {
      if (w.y() + static_cast<float>(c.metrics(l.text_normal).height) > legend_top - l.px(8)) break;
      w.text(line, colors::kText, 2);
    }
  }
}

}  // namespace cohabit::render
