#include "render/kind_colors.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <utility>

namespace cohabit::render {

namespace {

// The robot's action kinds in the shipped domains (vacuum, PEIS-Home, moving table), each its
// own colour, the commonest (move, clean) the strongest.
constexpr std::array<std::pair<std::string_view, std::uint32_t>, 7> kRobotKinds = {{
    {"move", 0x4E79A7},       // blue
    {"clean", 0xF28E2B},      // orange
    {"stay", 0x76B7B2},       // teal
    {"sleep", 0x9C755F},      // brown
    {"get-drink", 0xB07AA1},  // purple
    {"deliver", 0x59A14F},    // green
    {"look", 0xEDC948},       // yellow
}};

// For everything else: colours distinguishable from each other, from the fixed ones above, from
// the greys of waits and walks and from the branch markers' red. Seventeen, a prime, so that the
// remainder of the hash depends on all its bits (the PEIS-Home morning's seven activities get
// seven colours; in general two kinds may share one, their labels still tell them apart).
constexpr std::array<std::uint32_t, 17> kHashed = {
    0xA0CBE8, 0xFFBE7D, 0x8CD17D, 0xB6992D, 0xF1CE63, 0x499894, 0xFF9DA7, 0xD37295, 0xFABFD2,
    0xD4A6C8, 0xD7B5A6, 0x6B9AC4, 0xC5B0D5, 0x9ACD9A, 0xE8A87C, 0x7FC6A4, 0xBCBD22,
};

constexpr Color kWait = rgb(0xD5D9DF);
constexpr Color kWalk = rgb(0xB8C7D9);

}  // namespace

std::uint32_t fnv1a(std::string_view text) noexcept {
  std::uint32_t h = 2166136261U;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619U;
  }
  return h;
}

Color kind_color(std::string_view kind) noexcept {
  if (kind == "walk") return kWalk;
  if (kind == "idle") return kWait;
  std::string_view robot = kind;
  if (robot.rfind("robot-", 0) == 0) robot.remove_prefix(6);
  // robot-wait, robot-wait-long and the timeline's merged "wait": the robot doing nothing.
  if (robot == "wait" || robot.rfind("wait-", 0) == 0) return kWait;
  for (const auto& [name, hex] : kRobotKinds)
    if (robot == name && robot.size() != kind.size()) return rgb(hex);
  return rgb(kHashed[fnv1a(kind) % kHashed.size()]);
}

std::string hex_color(Color color) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", color.r, color.g, color.b);
  return buf;
}

bool is_dark(Color c) noexcept { return 0.299 * c.r + 0.587 * c.g + 0.114 * c.b < 140.0; }

}  // namespace cohabit::render
