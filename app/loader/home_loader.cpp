#include "app/loader/home_loader.h"


#include "app/loader/yaml_reader.h"

namespace cohabit::app {

using planner::Diagnostics;
using planner::SourceLoc;

namespace {

using yaml::Entry;
using yaml::Fields;
using yaml::FileReader;


/// Reads the sections of a home file.
class HomeReader {
 public:
  explicit HomeReader(FileReader& reader) : r_(reader) {}

  void read(const YAML::Node& root, sim::FloorPlan& plan) {
    const SourceLoc top{r_.path(), 1, 1};
    if (!r_.expect_map(root, "the home file", top, false)) return;
    Fields f(r_, root, "in the home file", {"name", "rooms", "doors", "items", "dock"});
    if (auto name = f.optional_text("name")) plan.name = name->text;
    if (const Entry* e = f.require("rooms")) {
      rooms(*e, plan);
      // Reported here, where the list is written; sim::validate() would know no line for it.
      if (plan.rooms.empty() && (!e->value.IsSequence() || e->value.size() == 0))
        r_.error(r_.loc(e->value, e->key.loc), "'rooms' is empty: a home needs at least one room");
    }
    if (const Entry* e = f.find("doors")) doors(*e, plan);
    if (const Entry* e = f.find("items")) items(*e, plan);
    if (const Entry* e = f.find("dock")) dock(*e, plan);
  }

 private:
  /// `[x, y]`.
  std::optional<sim::Vec2> point(const YAML::Node& node, std::string_view what, const SourceLoc& where) {
    if (!node.IsSequence() || node.size() != 2) {
      r_.error(r_.loc(node, where), "expected a point [x, y] for '" + std::string(what) + "', got " +
                                        yaml::describe_node(node));
      return std::nullopt;
    }
    auto x = r_.number_in(node[0], what, where, -sim::kMaxCoordinate, sim::kMaxCoordinate);
    auto y = r_.number_in(node[1], what, where, -sim::kMaxCoordinate, sim::kMaxCoordinate);
    if (!x || !y) return std::nullopt;
    return sim::Vec2{x->value, y->value};
  }

  void rooms(const Entry& e, sim::FloorPlan& plan) {
    if (!r_.expect_list(e.value, "rooms", e.key.loc) || !r_.at_most(e.value, "rooms", e.key.loc, sim::kMaxRooms, "rooms"))
      return;
    for (const YAML::Node& n : e.value) {
      if (!r_.expect_map(n, "a room", r_.loc(n, e.key.loc), false)) continue;
      Fields f(r_, n, "in room", {"name", "rect", "polygon"});
      sim::Room room;
      room.line = f.loc().line;
      room.col = f.loc().col;
      if (auto name = f.required_text("name")) room.name = name->text;
      const Entry* rect = f.find("rect");
      const Entry* poly = f.find("polygon");
      if ((rect != nullptr) == (poly != nullptr)) {
        r_.error(f.loc(), "a room needs exactly one of 'rect' [x0, y0, x1, y1] or 'polygon' [[x, y], ...]");
        continue;
      }
      if (rect) {
        if (!rect->value.IsSequence() || rect->value.size() != 4) {
          r_.error(r_.loc(rect->value, rect->key.loc),
                   "expected [x0, y0, x1, y1] for 'rect', got " + yaml::describe_node(rect->value));
          continue;
        }
        double v[4];
        bool ok = true;
        for (std::size_t i = 0; i < 4; ++i) {
          auto num = r_.number_in(rect->value[i], "rect", rect->key.loc, -sim::kMaxCoordinate, sim::kMaxCoordinate);
          ok = ok && num.has_value();
          v[i] = num ? num->value : 0.0;
        }
        if (!ok) continue;
        room.outline.vertices = {{v[0], v[1]}, {v[2], v[1]}, {v[2], v[3]}, {v[0], v[3]}};
      } else {
        if (!r_.expect_list(poly->value, "polygon", poly->key.loc, false) ||
            !r_.at_most(poly->value, "polygon", poly->key.loc, sim::kMaxRoomVertices, "vertices"))
          continue;
        for (const YAML::Node& p : poly->value)
          if (auto v = point(p, "polygon", poly->key.loc)) room.outline.vertices.push_back(*v);
      }
      plan.rooms.push_back(std::move(room));
    }
  }

  void doors(const Entry& e, sim::FloorPlan& plan) {
    if (!r_.expect_list(e.value, "doors", e.key.loc) || !r_.at_most(e.value, "doors", e.key.loc, sim::kMaxDoors, "doors"))
      return;
    for (const YAML::Node& n : e.value) {
      if (!r_.expect_map(n, "a door", r_.loc(n, e.key.loc), false)) continue;
      Fields f(r_, n, "in door", {"name", "rooms", "at", "width"});
      sim::Door door;
      door.line = f.loc().line;
      door.col = f.loc().col;
      if (auto name = f.required_text("name")) door.name = name->text;
      if (const Entry* rs = f.require("rooms")) {
        auto names = r_.text_list(rs->value, "rooms", rs->key.loc);
        if (names.size() != 2) {
          r_.error(r_.loc(rs->value, rs->key.loc), "a door joins exactly two rooms: 'rooms: [a, b]'");
        } else {
          door.rooms = {names[0].text, names[1].text};
        }
      }
      if (const Entry* at = f.require("at"))
        if (auto p = point(at->value, "at", at->key.loc)) door.center = *p;
      if (auto w = f.optional_in("width", 0.0, sim::kMaxCoordinate, true)) door.width = w->value;
      plan.doors.push_back(std::move(door));
    }
  }

  void items(const Entry& e, sim::FloorPlan& plan) {
    if (!r_.expect_list(e.value, "items", e.key.loc) || !r_.at_most(e.value, "items", e.key.loc, sim::kMaxItems, "items"))
      return;
    for (const YAML::Node& n : e.value) {
      if (!r_.expect_map(n, "an item", r_.loc(n, e.key.loc), false)) continue;
      Fields f(r_, n, "in item", {"name", "kind", "at", "size"});
      sim::Item item;
      item.line = f.loc().line;
      item.col = f.loc().col;
      if (auto name = f.required_text("name")) item.name = name->text;
      if (auto kind = f.required_text("kind")) {
        if (auto k = sim::item_kind_from_string(kind->text)) {
          item.kind = *k;
        } else {
          std::string all;
          for (sim::ItemKind k2 : sim::kItemKinds) all += (all.empty() ? "" : ", ") + std::string(sim::to_string(k2));
          r_.error(kind->loc, "unknown item kind '" + kind->text + "' (expected one of: " + all + ")");
        }
      }
      if (const Entry* at = f.require("at"))
        if (auto p = point(at->value, "at", at->key.loc)) item.position = *p;
      if (const Entry* size = f.find("size"))
        if (auto p = point(size->value, "size", size->key.loc)) item.size = *p;
      plan.items.push_back(std::move(item));
    }
  }

  void dock(const Entry& e, sim::FloorPlan& plan) {
    if (!r_.expect_map(e.value, "dock", e.key.loc, false)) return;
    Fields f(r_, e.value, "in dock", {"at", "room"});
    sim::Dock d;
    d.line = f.loc().line;
    d.col = f.loc().col;
    if (const Entry* at = f.require("at"))
      if (auto p = point(at->value, "at", at->key.loc)) d.position = *p;
    if (auto room = f.optional_text("room")) d.room = room->text;
    plan.dock = d;
  }

  FileReader& r_;
};

}  // namespace

std::optional<sim::FloorPlan> load_home_file(const std::string& path, Diagnostics& diags) {
  const auto source = yaml::read_file(path);
  if (!source) {
    diags.error({path, 0, 0}, "cannot open file '" + path + "'");
    return std::nullopt;
  }
  return load_home_text(path, *source, diags);
}

std::optional<sim::FloorPlan> load_home_text(const std::string& path, const std::string& source, Diagnostics& diags) {
  const std::size_t before = diags.items().size();
  FileReader reader(path, source, diags);
  sim::FloorPlan plan;
  const std::optional<YAML::Node> root = yaml::load_document(reader, source, "a home: rooms, doors, items, dock");
  if (!root) return std::nullopt;
  try {
    HomeReader(reader).read(*root, plan);
  } catch (const YAML::Exception& e) {
    diags.error(e.mark.is_null() ? SourceLoc{path, 1, 1} : SourceLoc{path, e.mark.line + 1, e.mark.column + 1},
                "cannot read yaml: " + e.msg);
    return std::nullopt;
  }
  if (diags.items().size() != before) return std::nullopt;
  for (const sim::PlanError& pe : sim::validate(plan))
    diags.error({path, pe.line, pe.col}, pe.message);
  if (diags.items().size() != before) return std::nullopt;
  return plan;
}

FileKind sniff_file(const std::string& path) {
  const auto source = yaml::read_file(path);
  if (!source) return FileKind::Unreadable;
  if (source->size() > yaml::kMaxFileBytes) return FileKind::Problem;  // refused there, at 1:1
  try {
    const YAML::Node root = YAML::Load(*source);
    if (root.IsMap() && root["rooms"]) return FileKind::Home;
    // A problem has `problem:` too (its name), but never `home:` or `human:`.
    if (root.IsMap() && (root["home"] || root["human"])) return FileKind::Scenario;
    if (root.IsMap() && root["domain"] && !root["problem"]) return FileKind::Domain;
  } catch (const YAML::Exception&) {
  }
  return FileKind::Problem;
}

}  // namespace cohabit::app
