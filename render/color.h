// Colours the renderer paints with: one struct, a few named constants, soft floor colours for
// rooms and a palette of well-separated colours for kinds of things (activities, actions).
//
// Kinds of activities and actions get their colours from render/kind_colors.h, by name.
#pragma once

#include <array>
#include <cstdint>
#include <cstddef>

namespace cohabit::render {

/// A colour with 8 bits per channel and straight (not premultiplied) alpha.
struct Color {
  std::uint8_t r = 0;    ///< red
  std::uint8_t g = 0;    ///< green
  std::uint8_t b = 0;    ///< blue
  std::uint8_t a = 255;  ///< opacity (255: opaque)

  /// The same colour with opacity `alpha`.
  [[nodiscard]] constexpr Color with_alpha(std::uint8_t alpha) const noexcept { return {r, g, b, alpha}; }

  /// This colour moved towards `other` by `t` (0: this, 1: other).
  [[nodiscard]] constexpr Color mix(Color other, double t) const noexcept {
    const auto m = [t](std::uint8_t x, std::uint8_t y) {
      return static_cast<std::uint8_t>(static_cast<double>(x) + (static_cast<double>(y) - x) * t + 0.5);
    };
    return {m(r, other.r), m(g, other.g), m(b, other.b), m(a, other.a)};
  }
  friend constexpr bool operator==(Color, Color) noexcept = default;
};

/// An opaque colour from 0xRRGGBB.
[[nodiscard]] constexpr Color rgb(std::uint32_t hex) noexcept {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8), static_cast<std::uint8_t>(hex), 255};
}

/// The colours every picture shares.
namespace colors {
inline constexpr Color kBackground = rgb(0xF4F1EA);  ///< behind the map
inline constexpr Color kHeader = rgb(0x2B3440);      ///< the title bar
inline constexpr Color kHeaderText = rgb(0xF4F1EA);  ///< text on the title bar
inline constexpr Color kPanel = rgb(0xE6E9EE);       ///< the side panel
inline constexpr Color kText = rgb(0x1E2329);        ///< ordinary text
inline constexpr Color kMuted = rgb(0x6B7480);       ///< secondary text, section titles
inline constexpr Color kWall = rgb(0x2F3337);        ///< walls
inline constexpr Color kDoor = rgb(0xB08850);        ///< door openings
inline constexpr Color kDirt = rgb(0x7A5230);        ///< dirt specks and counts
inline constexpr Color kRobot = rgb(0xE8702A);       ///< the robot's disc
inline constexpr Color kHuman = rgb(0x3C6FD8);       ///< the human's disc
inline constexpr Color kDock = rgb(0x2E8B57);        ///< the docking station
inline constexpr Color kSensorOff = rgb(0x9AA3AD);   ///< a sensor that is quiet
inline constexpr Color kSensorLit = rgb(0xFF2D2D);   ///< a sensor that fires
inline constexpr Color kApplianceOn = rgb(0xFFD21F); ///< an appliance switched on
inline constexpr Color kMarker = rgb(0xC62828);      ///< branch markers on the timeline
inline constexpr Color kWhite = rgb(0xFFFFFF);       ///< white
}  // namespace colors

/// Soft colours for room floors, cycled by room index.
inline constexpr std::array<Color, 6> kRoomFloors = {rgb(0xDCE8D4), rgb(0xD6E2EE), rgb(0xEFE3CE),
                                                      rgb(0xE9D8E4), rgb(0xD9E9E6), rgb(0xEDE7C8)};

/// Well-separated colours (Tableau 10 and lighter kin) for kinds of things, cycled.
inline constexpr std::array<Color, 12> kPalette = {
    rgb(0x4E79A7), rgb(0xF28E2B), rgb(0x59A14F), rgb(0xB07AA1), rgb(0xEDC948), rgb(0x76B7B2),
    rgb(0x9C755F), rgb(0xFF9DA7), rgb(0x8CD17D), rgb(0x86BCB6), rgb(0xD4A6C8),
    rgb(0xE15759)};  // red last: it is close to the branch markers' colour

/// The `i`-th palette colour (cycling after twelve).
[[nodiscard]] constexpr Color palette(std::size_t i) noexcept { return kPalette[i % kPalette.size()]; }

}  // namespace cohabit::render
