#include "app/home_summary.h"

#include <cmath>
#include <cstdio>

#include "sim/navigation.h"

namespace cohabit::app {

namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

}  // namespace

std::string describe_home(const sim::FloorPlan& plan) {
  std::string out = "home " + plan.name + "\n\nrooms (" + std::to_string(plan.rooms.size()) + ")\n";
  for (const sim::Room& r : plan.rooms) {
    const sim::Vec2 c = sim::interior_point(r.outline);
    out += "  " + r.name + fmt("  %.2f m2, a point inside (%.2f, %.2f)\n", std::fabs(sim::signed_area(r.outline)), c.x, c.y);
  }
  out += "\ndoors (" + std::to_string(plan.doors.size()) + ")\n";
  for (const sim::Door& d : plan.doors)
    out += "  " + d.name + "  " + d.rooms[0] + " <-> " + d.rooms[1] +
           fmt("  at (%.2f, %.2f), %.2f m wide\n", d.center.x, d.center.y, d.width);
  out += "\nitems (" + std::to_string(plan.items.size()) + ")\n";
  for (const sim::Item& i : plan.items) {
    const int room = sim::room_at(plan, i.position);
    out += "  " + i.name + "  " + std::string(sim::to_string(i.kind)) + "  in " +
           (room >= 0 ? plan.rooms[static_cast<std::size_t>(room)].name : std::string("?")) + "\n";
  }
  if (plan.dock) out += "\ndock  at" + fmt(" (%.2f, %.2f)", plan.dock->position.x, plan.dock->position.y) + " in " + plan.dock->room + "\n";
  out += "\nwalls: " + std::to_string(sim::walls(plan).size()) + " segments (room outlines less door openings)\n";

  // Travel between points inside the rooms (and from the dock), as the planner's move durations would be.
  const sim::Navigator nav(plan);
  std::vector<std::pair<std::string, sim::Vec2>> places;
  if (plan.dock) places.emplace_back("dock", plan.dock->position);
  for (const sim::Room& r : plan.rooms) places.emplace_back(r.name, sim::interior_point(r.outline));
  out += fmt("\nrobot travel at %.2f m/s (metres / whole minutes), from row to column\n", kSummaryRobotSpeed);
  std::size_t width = 6;
  for (const auto& p : places) width = std::max(width, p.first.size() + 2);
  auto pad = [&](const std::string& s) { return s + std::string(width > s.size() ? width - s.size() : 1, ' '); };
  out += "  " + pad("");
  for (const auto& p : places) out += pad(p.first);
  out += "\n";
  for (const auto& from : places) {
    out += "  " + pad(from.first);
    for (const auto& to : places) {
      const auto path = nav.plan(from.second, to.second);
      if (!path) {
        out += pad("-");
        continue;
      }
      const double minutes = std::ceil(static_cast<double>(sim::travel_time_ms(path->length, kSummaryRobotSpeed)) / 60000.0);
      out += pad(fmt("%.1f/%g", path->length, minutes));
    }
    out += "\n";
  }
  return out;
}

}  // namespace cohabit::app
