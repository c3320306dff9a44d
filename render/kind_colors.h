// One colour per kind of activity or action, the same in every picture of every run: the
// timeline's bars (render/timeline_view.h) and the policy pictures' nodes (app/policy_picture.h).
//
// Colours used to follow the order in which kinds first appeared, so "clean" was one colour in a
// run that cleaned first and another in a run that moved first. Now a kind's colour depends on its
// name alone: the robot's action kinds of the shipped domains have fixed colours, every other
// kind (the human's activities, robot actions of other domains) a colour picked by a hash of its
// name from a second palette that shares no colour with the fixed ones.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "render/color.h"

namespace cohabit::render {

/// The colour of bars and nodes of `kind`. A robot action kind is its schema name with the
/// `robot-` prefix (`robot-move`, `robot-clean`; the human's `sleep` is not the robot's
/// `robot-sleep`); `wait`, `idle` and every robot wait are light grey, `walk` (the human's
/// `go(...)`) grey-blue; anything else is hashed (FNV-1a) into a palette of its own.
[[nodiscard]] Color kind_color(std::string_view kind) noexcept;

/// `color` as `#rrggbb`, for Graphviz and HTML.
[[nodiscard]] std::string hex_color(Color color);

/// Whether text on `color` is better white than black.
[[nodiscard]] bool is_dark(Color color) noexcept;

/// 32-bit FNV-1a of `text`: a hash that is the same on every machine and in every run (unlike
/// std::hash), so colours picked with it are too.
[[nodiscard]] std::uint32_t fnv1a(std::string_view text) noexcept;

}  // namespace cohabit::render
