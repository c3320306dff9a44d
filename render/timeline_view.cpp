#include "render/timeline_view.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "render/frame_layout.h"  // clock_text()
#include "render/kind_colors.h"

namespace cohabit::render {

namespace {

constexpr float kGutter = 150.0F;     // lane names, pixels
constexpr float kRightMargin = 40.0F;
constexpr float kLabelGap = 8.0F;     // between two labels in a row
constexpr int kMaxLabelRows = 8;

/// Rows of occupied horizontal intervals; place() finds the first row with room.
class RowPacker {
 public:
  explicit RowPacker(int max_rows) : max_rows_(max_rows) {}

  /// The row [x0, x1] fits in (and now occupies), or -1 if none of the max_rows does.
  int place(float x0, float x1) {
    for (int r = 0; r < max_rows_; ++r) {
      if (static_cast<std::size_t>(r) == rows_.size()) rows_.emplace_back();
      auto& row = rows_[static_cast<std::size_t>(r)];
      const bool free = std::none_of(row.begin(), row.end(), [&](const auto& iv) {
        return x0 < iv.second + kLabelGap && iv.first < x1 + kLabelGap;
      });
      if (free) {
        row.emplace_back(x0, x1);
        return r;
      }
    }
    return -1;
  }

  /// Rows used so far.
  [[nodiscard]] int used() const noexcept {
    int n = 0;
    for (std::size_t r = 0; r < rows_.size(); ++r)
      if (!rows_[r].empty()) n = static_cast<int>(r) + 1;
    return n;
  }

 private:
  int max_rows_;
  std::vector<std::vector<std::pair<float, float>>> rows_;
};

/// Minutes between two ticks: a round step giving at most `max_ticks` ticks over the span.
double tick_minutes(double span_minutes, int max_ticks) {
  static constexpr std::array<double, 12> kSteps = {1, 2, 5, 10, 15, 20, 30, 60, 120, 180, 360, 720};
  for (const double s : kSteps)
    if (span_minutes / s <= max_ticks) return s;
  return std::ceil(span_minutes / max_ticks / 720.0) * 720.0;
}

}  // namespace

std::map<std::string, Color> timeline_colors(const Timeline& timeline) {
  std::map<std::string, Color> out{{"wait", kind_color("wait")}, {"idle", kind_color("idle")}, {"walk", kind_color("walk")}};
  for (const TimelineLane& lane : timeline.lanes)
    for (const TimelineBar& bar : lane.bars) out.emplace(bar.kind, kind_color(bar.kind));
  return out;
}

TimelineLayout layout_timeline(Canvas& c, const Timeline& timeline, int width) {
  TimelineLayout l;
  l.width = width;
  l.axis_x0 = kGutter;
  l.axis_x1 = static_cast<float>(width) - kRightMargin;
  sim::SimTime span = timeline.span_ms;
  if (span <= 0)
    for (const TimelineLane& lane : timeline.lanes)
      for (const TimelineBar& bar : lane.bars) span = std::max(span, bar.end_ms);
  for (const TimelineMarker& m : timeline.markers) span = std::max(span, m.time_ms);
  l.span_ms = std::max<double>(1.0, static_cast<double>(span));
  const LineMetrics label = c.metrics(l.text_label);
  const float row_h = static_cast<float>(label.height) + 3.0F;
  l.bar_height = std::round(static_cast<float>(label.height) * 1.9F);

  float y = 16.0F + static_cast<float>(c.metrics(l.text_title).height) + 10.0F;  // below the title
  // Marker texts, stacked above the lanes: measure the rows first to know where the lanes begin.
  RowPacker marker_rows(kMaxLabelRows);
  std::vector<int> marker_row;
  for (const TimelineMarker& m : timeline.markers) {
    const float w = static_cast<float>(c.text_width(m.text, l.text_label));
    const float x0 = std::clamp(l.x_of(static_cast<double>(m.time_ms)) - w / 2, 4.0F, static_cast<float>(width) - 4.0F - w);
    marker_row.push_back(marker_rows.place(x0, x0 + w));
    l.marker_labels.push_back({x0, 0.0F, l.x_of(static_cast<double>(m.time_ms)), false, marker_row.back() >= 0});
  }
  y += row_h * static_cast<float>(marker_rows.used()) + (timeline.markers.empty() ? 0.0F : 16.0F);
  l.lanes_top = y;
  for (std::size_t i = 0; i < l.marker_labels.size(); ++i)
    l.marker_labels[i].baseline = l.lanes_top - 14.0F - static_cast<float>(label.descender) -
                                  row_h * static_cast<float>(std::max(0, marker_row[i]));

  for (const TimelineLane& lane : timeline.lanes) {
    l.lane_top.push_back(y);
    RowPacker rows(kMaxLabelRows);
    std::vector<PlacedLabel> placed;
    std::vector<int> row_of;
    for (const TimelineBar& bar : lane.bars) {
      const float x0 = l.x_of(static_cast<double>(bar.start_ms)), x1 = l.x_of(static_cast<double>(bar.end_ms));
      const float w = static_cast<float>(c.text_width(bar.label, l.text_label));
      PlacedLabel p;
      p.anchor_x = (x0 + x1) / 2;
      if (w + 8.0F <= x1 - x0) {
        p.inside = true;
        p.x = p.anchor_x - w / 2;
        p.baseline = y + l.bar_height / 2 + static_cast<float>(label.ascender - label.descender) / 2;
        row_of.push_back(-1);
      } else {
        const float lx = std::clamp(p.anchor_x - w / 2, 4.0F, static_cast<float>(width) - 4.0F - w);
        const int r = bar.label.empty() ? -1 : rows.place(lx, lx + w);
        p.x = lx;
        p.shown = r >= 0;
        row_of.push_back(r);
      }
      placed.push_back(p);
    }
    const float below = y + l.bar_height + 4.0F;
    for (std::size_t b = 0; b < placed.size(); ++b)
      if (row_of[b] >= 0)
        placed[b].baseline = below + row_h * static_cast<float>(row_of[b]) + static_cast<float>(label.ascender);
    l.bar_labels.push_back(std::move(placed));
    y = below + row_h * static_cast<float>(rows.used()) + 14.0F;
  }
  l.axis_y = y;
  l.height = static_cast<int>(std::ceil(y + 8.0F + static_cast<float>(c.metrics(l.text_axis).height) + 14.0F));
  return l;
}

void draw_timeline_view(Canvas& c, const Timeline& timeline, const TimelineLayout& l) {
  const LineMetrics title = c.metrics(l.text_title);
  c.text(16.0F, 16.0F + static_cast<float>(title.ascender), timeline.title, l.text_title, colors::kText);

  // Grid and axis first, so that bars and labels are drawn over them.
  const double span_min = l.span_ms / 60000.0;
  const double step = tick_minutes(span_min, static_cast<int>((l.axis_x1 - l.axis_x0) / 70.0F));
  const float grid_top = l.lanes_top - 4.0F;
  for (double t = 0; t <= span_min + 1e-9; t += step) {
    const float x = std::round(l.x_of(t * 60000.0));
    c.fill_rect(x, grid_top, x + 1, l.axis_y, rgb(0xECEEF1));
    c.fill_rect(x, l.axis_y, x + 1, l.axis_y + 5, colors::kMuted);
    const std::string text = clock_text(static_cast<sim::SimTime>(t * 60000.0));
    c.text(x, l.axis_y + 7.0F + static_cast<float>(c.metrics(l.text_axis).ascender), text.substr(0, text.size() - 3),
           l.text_axis, colors::kMuted, Align::center);
  }
  c.fill_rect(l.axis_x0, l.axis_y, l.axis_x1 + 1, l.axis_y + 1, colors::kMuted);
  c.text(l.axis_x0 - 24.0F, l.axis_y + 7.0F + static_cast<float>(c.metrics(l.text_axis).ascender), "h:mm", l.text_axis,
         colors::kMuted, Align::right);

  const LineMetrics label = c.metrics(l.text_label);
  // Text outside the bars sits on a white plate, so leader and marker lines pass behind it.
  const auto plated = [&](float x, float baseline, const std::string& text, Color color) {
    const float w = static_cast<float>(c.text_width(text, l.text_label));
    c.fill_rect(x - 2.0F, baseline - static_cast<float>(label.ascender) - 1.0F, x + w + 2.0F,
                baseline + static_cast<float>(label.descender) + 1.0F, colors::kWhite);
    c.text(x, baseline, text, l.text_label, color);
  };
  const std::size_t lanes = std::min(timeline.lanes.size(), l.lane_top.size());
  const std::map<std::string, Color> kind_colors = timeline_colors(timeline);
  // Bars, lane names and the leader lines of the labels below the bars.
  for (std::size_t i = 0; i < lanes; ++i) {
    const TimelineLane& lane = timeline.lanes[i];
    const float top = l.lane_top[i];
    c.text(16.0F, top + l.bar_height / 2 + static_cast<float>(label.ascender - label.descender) / 2,
           c.fit(lane.name, l.text_label, static_cast<int>(l.axis_x0) - 28), l.text_label, colors::kText);
    c.fill_rect(l.axis_x0, top + l.bar_height / 2, l.axis_x1, top + l.bar_height / 2 + 1, rgb(0xD5D9DF));
    for (std::size_t b = 0; b < lane.bars.size() && b < l.bar_labels[i].size(); ++b) {
      const TimelineBar& bar = lane.bars[b];
      const PlacedLabel& p = l.bar_labels[i][b];
      const float x0 = std::round(l.x_of(static_cast<double>(bar.start_ms)));
      const float x1 = std::max(x0 + 1, std::round(l.x_of(static_cast<double>(bar.end_ms))));
      const Color fill = kind_colors.at(bar.kind);
      c.fill_rect(x0, top, x1, top + l.bar_height, fill.mix(rgb(0x000000), 0.25));
      if (x1 - x0 > 2) c.fill_rect(x0 + 1, top + 1, x1 - 1, top + l.bar_height - 1, fill);
      if (p.inside)
        c.text(p.x, p.baseline, bar.label, l.text_label, is_dark(fill) ? colors::kWhite : colors::kText);
      else if (p.shown && !bar.label.empty())
        c.line({p.anchor_x, top + l.bar_height}, {p.anchor_x, p.baseline - static_cast<float>(label.ascender)}, 1.0F,
               colors::kMuted);
    }
  }
  // Markers: a dashed line down across every lane, behind the labels.
  for (std::size_t i = 0; i < timeline.markers.size() && i < l.marker_labels.size(); ++i) {
    const PlacedLabel& p = l.marker_labels[i];
    const float x = std::round(p.anchor_x) + 0.5F;
    c.dashed_line({x, p.shown ? p.baseline + static_cast<float>(label.descender) + 1.0F : l.lanes_top - 8.0F},
                  {x, l.axis_y}, 2.0F, 5.0F, colors::kMarker);
  }
  for (std::size_t i = 0; i < lanes; ++i)
    for (std::size_t b = 0; b < timeline.lanes[i].bars.size() && b < l.bar_labels[i].size(); ++b) {
      const PlacedLabel& p = l.bar_labels[i][b];
      if (!p.inside && p.shown && !timeline.lanes[i].bars[b].label.empty())
        plated(p.x, p.baseline, timeline.lanes[i].bars[b].label, colors::kText);
    }
  for (std::size_t i = 0; i < timeline.markers.size() && i < l.marker_labels.size(); ++i) {
    const PlacedLabel& p = l.marker_labels[i];
    const float x = std::round(p.anchor_x) + 0.5F;
    if (p.shown) plated(p.x, p.baseline, timeline.markers[i].text, colors::kMarker);
    const float d = 6.0F, cy = l.lanes_top - 5.0F;
    c.triangle({x, cy - d}, {x + d, cy}, {x, cy + d}, colors::kMarker);
    c.triangle({x, cy - d}, {x - d, cy}, {x, cy + d}, colors::kMarker);
  }
}

}  // namespace cohabit::render
