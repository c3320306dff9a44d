// Where everything on the map of a frame goes: the bodies (agents, furniture, sensors, dock)
// and every label, laid out so that no label covers another or a body.
//
// layout_map() measures each label's text, collects the bodies as the map draws them, and
// places the labels with render::LabelPlacer (render/label_layout.h) in order of importance:
// what the human is doing, what each robot is doing (the first, then Scene::more_robots), room
// names with their dirt, the names of firing sensors, the dock, furniture names. draw_map()
// paints exactly this layout, and the tests check this layout, so what is tested is what is
// drawn.
#pragma once

#include <string>
#include <vector>

#include "render/canvas.h"
#include "render/frame_layout.h"
#include "render/label_layout.h"
#include "render/scene.h"

namespace cohabit::render {

/// What a label says.
enum class MapLabelKind {
  activity,  ///< the human's activity, in a blue box
  action,    ///< a robot's action ("name: action" with several robots), in an orange-bordered box
  room,      ///< a room's name on a plate of its floor colour
  dirt,      ///< a room's dirt ("dirt 2", "clean")
  sensor,    ///< a firing sensor's name
  dock,      ///< "dock"
  item,      ///< a piece of furniture's name ("stove", "tv ON")
};

/// One label, placed.
struct MapLabel {
  MapLabelKind kind = MapLabelKind::item;
  std::string text;     ///< as drawn
  /// What it names: "human", a robot (render::robot_name(): "robot", or its name or "robot 2"
  /// with several robots), a room, item or sensor name, "dock".
  std::string names;
  int px = 0;           ///< text size as drawn (the smaller size when placed small)
  Box anchor;           ///< the box of what it names
  int room = -1;        ///< the room it belongs in (index into the plan's rooms; -1: none)
  int owner = -1;       ///< the body it names (index into MapLayout::bodies; -1: none)
  Placement where;      ///< its box, or not placed
};

/// What a body on the map is.
enum class BodyKind { human, robot, item, sensor, dock };

/// Something drawn on the map that no label may cover.
struct MapBody {
  BodyKind kind = BodyKind::item;
  std::string name;   ///< "human", render::robot_name() of a robot, the item's or sensor's name, "dock"
  Box box;            ///< everything drawn for it (a disc's ring, the robot's battery gauge)
  Point center;       ///< its centre, pixels
  float radius = 0;   ///< discs (human, robots): the outer radius drawn, else 0
};

/// The map of one frame.
struct MapLayout {
  bool has_map = false;       ///< false: no floor plan (nothing below is set)
  MapTransform transform;     ///< metres to pixels
  Box bounds;                 ///< where labels stay: the map part of the picture
  float wall_width = 0;       ///< walls' drawn width, pixels
  /// The human, the robots (the first at index 1, then Scene::more_robots in order: robot k at
  /// index 1 + k), items, sensors, the dock, in that order.
  std::vector<MapBody> bodies;
  std::vector<MapLabel> labels;  ///< in the order they were placed

  /// Labels no spot fitted, as "names: text" (listed in the panel instead of on the map).
  [[nodiscard]] std::vector<std::string> hidden() const;
};

/// Drawn sizes of the agents and symbols, pixels (shared by the layout and the painter).
struct MapSizes {
  float human = 0;   ///< the human's disc radius (its white ring adds ring)
  float robot = 0;   ///< the first robot's disc radius (its dark ring adds ring; robot_radius())
  float ring = 0;    ///< the ring around an agent's disc
  float sensor = 0;  ///< a sensor symbol's half size
  float dock = 0;    ///< the dock square's half side
  float pad = 0;     ///< padding inside an agent's label box
};

/// The drawn disc radius of `robot`, pixels (without its ring): its own radius, at least a few
/// pixels so a small frame still shows it. Each robot of several has its own.
[[nodiscard]] float robot_radius(const RobotView& robot, const FrameLayout& layout, const MapTransform& t);

/// The sizes of `scene`'s agents and symbols in a frame of `layout` mapped by `t`.
[[nodiscard]] MapSizes map_sizes(const Scene& scene, const FrameLayout& layout, const MapTransform& t);

/// Lays out the map of `scene` in a frame of `layout`, measuring text with `canvas`.
[[nodiscard]] MapLayout layout_map(Canvas& canvas, const Scene& scene, const FrameLayout& layout);

}  // namespace cohabit::render
