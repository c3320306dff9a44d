// The paper protocol's slicing of House A (Protocol::Paper in recognition/kasteren.h): the
// conventions of the authors' released code, as the data's README describes them. They differ
// from the strict protocol's (kasteren_protocol.cpp) in five places, each worth a little of the
// published figures, which is why both exist:
//   1. the timeline runs from the first activity's start to the last activity's end, and the grid
//      of slices starts at that first start (not at midnight); the unrecorded ends are not scored;
//   2. a start is marked in the slice it falls in (rounded down), an end - a sensor switching off,
//      an activity ending - in the slice its offset rounds up to: the slice after the one it falls
//      in, or the slice it opens when it falls exactly on a boundary;
//   3. overlapping activity rows: the later row in the file wins the slices they share;
//   4. several sensors changing in one slice: "last" is the highest sensor number among them,
//      whatever their order inside the slice;
//   5. events outside the timeline are not marked (a sensor active across an end is clipped).
// Leave-one-day-out needs days: the slices are cut at the calendar midnights their starts fall on,
// so the first and last day are partial.
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "recognition/kasteren.h"

namespace cohabit::recognition::kasteren {

namespace {

constexpr std::int64_t kDaySeconds = 86400;
/// More slices than this (about 19 years of minutes) is not a recording of a home: refused before
/// allocating, so a hostile file cannot ask for terabytes.
constexpr std::int64_t kMaxSlices = 10'000'000;

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

}  // namespace

Slices discretise_paper(const HouseData& data, int slice_seconds) {
  if (slice_seconds <= 0 || kDaySeconds % slice_seconds != 0)
    throw std::invalid_argument("the slice length must divide a day, got " + std::to_string(slice_seconds) + " s");
  if (data.activities.empty()) throw std::invalid_argument("the paper protocol needs at least one activity row");
  std::int64_t origin = data.activities.front().start;
  std::int64_t finish = data.activities.front().end;
  for (const Interval& iv : data.activities) {
    origin = std::min(origin, iv.start);
    finish = std::max(finish, iv.end);
  }
  // The last slice is the one the last end is marked in (rule 2). Times come from parse_time
  // (years 0-9999), so the difference cannot overflow; the count can be absurd, hence the cap.
  const std::int64_t count = ceil_div(finish - origin, slice_seconds) + 1;
  if (count > kMaxSlices)
    throw std::invalid_argument("the activities span " + std::to_string(count) + " slices, more than the " +
                                std::to_string(kMaxSlices) + " a recording of a home can have");
  const auto total = static_cast<Eigen::Index>(count);

  Slices s;
  s.start = origin;
  s.slice_seconds = slice_seconds;
  s.slices_per_day = static_cast<int>(kDaySeconds / slice_seconds);
  const auto first_slice = [&](std::int64_t t) { return floor_div(t - origin, slice_seconds); };
  const auto end_slice = [&](std::int64_t t) { return ceil_div(t - origin, slice_seconds); };
  const auto inside = [&](std::int64_t k) { return k >= 0 && k < count; };

  // Days: a new one wherever a slice's start crosses a midnight.
  std::int64_t day = std::numeric_limits<std::int64_t>::min();
  for (std::int64_t k = 0; k < count; ++k) {
    const std::int64_t d = floor_div(origin + k * slice_seconds, kDaySeconds);
    if (d != day) s.day_starts.push_back(static_cast<std::size_t>(k));
    day = d;
  }
  s.day_starts.push_back(static_cast<std::size_t>(count));
  s.days = static_cast<int>(s.day_starts.size()) - 1;

  const auto sensors = static_cast<Eigen::Index>(kSensorIds.size());
  s.raw = FeatureMatrix::Zero(total, sensors);
  s.changepoint = FeatureMatrix::Zero(total, sensors);
  s.last = FeatureMatrix::Zero(total, sensors);
  // Per slice, the highest feature index changing in it (feature order is sensor-number order).
  std::vector<int> changed(static_cast<std::size_t>(count), -1);
  const auto mark = [&](std::int64_t k, int sensor) {
    if (!inside(k)) return;
    s.changepoint(static_cast<Eigen::Index>(k), sensor) = 1.0;
    int& c = changed[static_cast<std::size_t>(k)];
    c = std::max(c, sensor);
  };
  for (const Interval& iv : data.sensors) {
    const int k = sensor_index(iv.id);
    if (k < 0) throw std::invalid_argument("unknown sensor ID " + std::to_string(iv.id));
    const std::int64_t on = first_slice(iv.start);
    const std::int64_t off = end_slice(iv.end);
    const std::int64_t from = std::max<std::int64_t>(on, 0);
    const std::int64_t to = std::min(off, count - 1);
    if (from <= to)
      s.raw.block(static_cast<Eigen::Index>(from), k, static_cast<Eigen::Index>(to - from + 1), 1).setOnes();
    mark(on, k);
    mark(off, k);
  }
  int current = -1;
  s.changes.assign(static_cast<std::size_t>(count), {});
  for (Eigen::Index k = 0; k < total; ++k) {
    if (changed[static_cast<std::size_t>(k)] >= 0) current = changed[static_cast<std::size_t>(k)];
    if (current >= 0) s.last(k, current) = 1.0;
    // The sensors changing here in rule 4's order: by sensor number, the highest last.
    for (Eigen::Index f = 0; f < sensors; ++f)
      if (s.changepoint(k, f) != 0.0) s.changes[static_cast<std::size_t>(k)].push_back(static_cast<int>(f));
  }

  s.labels.assign(static_cast<std::size_t>(count), 0);
  for (const Interval& iv : data.activities) {  // file order: a later row overwrites an earlier one
    const int c = class_of_activity(iv.id);
    if (c < 0) throw std::invalid_argument("unknown activity ID " + std::to_string(iv.id));
    const std::int64_t from = first_slice(iv.start);
    const std::int64_t to = std::min(end_slice(iv.end), count - 1);
    std::fill(s.labels.begin() + static_cast<std::ptrdiff_t>(from), s.labels.begin() + static_cast<std::ptrdiff_t>(to) + 1, c);
  }
  return s;
}

}  // namespace cohabit::recognition::kasteren
