// World files: YAML read with natlm::Config so that every error names the
// file and the key, e.g. "lab.yml: key 'objects.desk_1.height_m' is missing". Keys: docs/sim.md.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "natlm/core/atomic_file.hpp"
#include "natlm/core/config.hpp"
#include "natlm/core/install_dirs.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {
namespace {

Colour readColour(const Config& c, const std::string& key) {
  const std::vector<double> v = c.numbers(key);
  if (v.size() != 3) throw ConfigError(c.origin() + ": key '" + key + "' must be [r, g, b]");
  for (const double x : v)
    if (x < 0.0 || x > 255.0) throw ConfigError(c.origin() + ": key '" + key + "' channels must be in [0, 255]");
  return Colour::rgb(v[0], v[1], v[2]);
}

WallSide readWall(const Config& c, const std::string& item) {
  const std::string s = c.string("wall");
  for (const WallSide w : {WallSide::kNorth, WallSide::kSouth, WallSide::kEast, WallSide::kWest})
    if (s == wallSideName(w)) return w;
  throw ConfigError(c.origin() + ": key 'segments." + item + ".wall' = '" + s +
                    "' is not one of north, south, east, west");
}

Shape readShape(const Config& c, const std::string& item) {
  const std::string s = c.string("shape");
  for (const Shape sh : {Shape::kBox, Shape::kCylinder, Shape::kDesk, Shape::kChair})
    if (s == shapeName(sh)) return sh;
  throw ConfigError(c.origin() + ": key 'objects." + item + ".shape' = '" + s +
                    "' is not one of box, cylinder, desk, chair");
}

std::string col(const Colour& c) {
  std::ostringstream s;
  s << "[" << std::lround(c.r) << ", " << std::lround(c.g) << ", " << std::lround(c.b) << "]";
  return s.str();
}

}  // namespace

const char* wallSideName(WallSide side) {
  switch (side) {
    case WallSide::kNorth: return "north";
    case WallSide::kSouth: return "south";
    case WallSide::kEast: return "east";
    case WallSide::kWest: return "west";
  }
  return "?";
}

const char* shapeName(Shape shape) {
  switch (shape) {
    case Shape::kBox: return "box";
    case Shape::kCylinder: return "cylinder";
    case Shape::kDesk: return "desk";
    case Shape::kChair: return "chair";
  }
  return "?";
}

World loadWorld(const std::string& path) {
  const Config cfg = Config::load(path);
  World w;
  w.name = cfg.stringOr("name", std::filesystem::path(path).stem().string());
  const Config f = cfg.section("field");
  FieldSpec& fs = w.field;
  fs.length_m = f.number("length_m", 1.0, 20.0);
  fs.width_m = f.number("width_m", 1.0, 15.0);
  fs.border_m = f.number("border_m", 0.0, 3.0);
  fs.line_width_m = f.number("line_width_m", 0.01, 0.2);
  fs.centre_circle_diameter_m = f.number("centre_circle_diameter_m", 0.0, 5.0);
  fs.penalty_area_length_m = f.number("penalty_area_length_m", 0.0, 5.0);
  fs.penalty_area_width_m = f.number("penalty_area_width_m", 0.0, 10.0);
  fs.goal_area_length_m = f.number("goal_area_length_m", 0.0, 3.0);
  fs.goal_area_width_m = f.number("goal_area_width_m", 0.0, 8.0);
  fs.penalty_mark_distance_m = f.number("penalty_mark_distance_m", 0.0, 5.0);
  fs.penalty_mark_size_m = f.number("penalty_mark_size_m", 0.0, 0.5);
  fs.goals = f.boolean("goals");
  fs.goal_width_m = f.number("goal_width_m", 0.2, 5.0);
  fs.goal_height_m = f.number("goal_height_m", 0.1, 3.0);
  fs.goal_post_diameter_m = f.number("goal_post_diameter_m", 0.01, 0.5);
  fs.goal_depth_m = f.number("goal_depth_m", 0.05, 2.0);
  fs.carpet = readColour(f, "carpet_colour");
  fs.line = readColour(f, "line_colour");
  fs.goal = readColour(f, "goal_colour");

  const Config r = cfg.section("room");
  RoomSpec& rs = w.room;
  const double cx = fs.length_m / 2 + fs.border_m, cy = fs.width_m / 2 + fs.border_m;
  rs.x_min_m = r.number("x_min_m", -100.0, -cx);
  rs.x_max_m = r.number("x_max_m", cx, 100.0);
  rs.y_min_m = r.number("y_min_m", -100.0, -cy);
  rs.y_max_m = r.number("y_max_m", cy, 100.0);
  rs.height_m = r.number("height_m", 0.7, 50.0);
  rs.baseboard_height_m = r.number("baseboard_height_m", 0.0, 1.0);
  rs.wall = readColour(r, "wall_colour");
  rs.floor = readColour(r, "floor_colour");
  rs.ceiling = readColour(r, "ceiling_colour");
  rs.baseboard = readColour(r, "baseboard_colour");

  if (cfg.has("segments")) {
    const Config segs = cfg.section("segments");
    for (const std::string& key : segs.keys()) {
      const Config s = segs.section(key);
      WallSegment seg;
      seg.name = key;
      seg.kind = s.stringOr("kind", "poster");
      seg.wall = readWall(s, key);
      seg.from_m = s.number("from_m", -100.0, 100.0);
      seg.to_m = s.number("to_m", seg.from_m, 100.0);
      seg.bottom_m = s.number("bottom_m", 0.0, rs.height_m);
      seg.top_m = s.number("top_m", seg.bottom_m, rs.height_m);
      seg.colour = readColour(s, "colour");
      w.segments.push_back(seg);
    }
  }
  if (cfg.has("objects")) {
    const Config objs = cfg.section("objects");
    for (const std::string& key : objs.keys()) {
      const Config o = objs.section(key);
      StaticObject ob;
      ob.name = key;
      ob.shape = readShape(o, key);
      ob.x_m = o.number("x_m", rs.x_min_m, rs.x_max_m);
      ob.y_m = o.number("y_m", rs.y_min_m, rs.y_max_m);
      ob.yaw_deg = o.numberOr("yaw_deg", 0.0, -360.0, 360.0);
      if (ob.shape == Shape::kCylinder) {
        ob.radius_m = o.number("radius_m", 0.005, 5.0);
      } else {
        ob.size_x_m = o.number("size_x_m", 0.01, 20.0);
        ob.size_y_m = o.number("size_y_m", 0.01, 20.0);
      }
      ob.bottom_m = o.numberOr("bottom_m", 0.0, 0.0, rs.height_m);
      ob.height_m = o.number("height_m", 0.01, rs.height_m);
      ob.colour = readColour(o, "colour");
      w.objects.push_back(ob);
    }
  }
  const Config d = cfg.section("dynamic");
  w.dynamic.robots_min = d.integer("robots_min", 0, 14);
  w.dynamic.robots_max = d.integer("robots_max", w.dynamic.robots_min, 14);
  w.dynamic.people_min = d.integer("people_min", 0, 100);
  w.dynamic.people_max = d.integer("people_max", w.dynamic.people_min, 100);
  w.dynamic.people_band_m = d.number("people_band_m", 0.1, 20.0);
  cfg.rejectUnknownKeys();
  return w;
}

void saveWorld(const World& w, const std::string& path) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << std::fixed << std::setprecision(4);
  const FieldSpec& f = w.field;
  const RoomSpec& r = w.room;
  out << "%YAML:1.0\n---\n# natlm simulator world (keys, units and ranges: docs/sim.md). Colours [r, g, b] 0..255.\n"
      << "name: \"" << w.name << "\"\n"
      << "field:                       # SPL field, metres\n"
      << "   length_m: " << f.length_m << "\n   width_m: " << f.width_m << "\n   border_m: " << f.border_m
      << "\n   line_width_m: " << f.line_width_m << "\n   centre_circle_diameter_m: " << f.centre_circle_diameter_m
      << "\n   penalty_area_length_m: " << f.penalty_area_length_m
      << "\n   penalty_area_width_m: " << f.penalty_area_width_m << "\n   goal_area_length_m: " << f.goal_area_length_m
      << "\n   goal_area_width_m: " << f.goal_area_width_m
      << "\n   penalty_mark_distance_m: " << f.penalty_mark_distance_m
      << "\n   penalty_mark_size_m: " << f.penalty_mark_size_m << "\n   goals: " << (f.goals ? 1 : 0)
      << "\n   goal_width_m: " << f.goal_width_m << "\n   goal_height_m: " << f.goal_height_m
      << "\n   goal_post_diameter_m: " << f.goal_post_diameter_m << "\n   goal_depth_m: " << f.goal_depth_m
      << "\n   carpet_colour: " << col(f.carpet) << "\n   line_colour: " << col(f.line)
      << "\n   goal_colour: " << col(f.goal) << "\n"
      << "room:                        # wall planes (field frame, m) and ceiling height\n"
      << "   x_min_m: " << r.x_min_m << "\n   x_max_m: " << r.x_max_m << "\n   y_min_m: " << r.y_min_m
      << "\n   y_max_m: " << r.y_max_m << "\n   height_m: " << r.height_m
      << "\n   baseboard_height_m: " << r.baseboard_height_m << "\n   wall_colour: " << col(r.wall)
      << "\n   floor_colour: " << col(r.floor) << "\n   ceiling_colour: " << col(r.ceiling)
      << "\n   baseboard_colour: " << col(r.baseboard) << "\n";
  if (!w.segments.empty()) {
    out << "segments:                    # coloured wall rectangles; from/to along the wall (x on north/south, y on east/west)\n";
    for (const WallSegment& s : w.segments)
      out << "   " << s.name << ": { wall: \"" << wallSideName(s.wall) << "\", kind: \"" << s.kind
          << "\", from_m: " << s.from_m << ", to_m: " << s.to_m << ", bottom_m: " << s.bottom_m
          << ", top_m: " << s.top_m << ", colour: " << col(s.colour) << " }\n";
  }
  if (!w.objects.empty()) {
    out << "objects:                     # static objects outside the carpet\n";
    for (const StaticObject& o : w.objects) {
      out << "   " << o.name << ": { shape: \"" << shapeName(o.shape) << "\", x_m: " << o.x_m << ", y_m: " << o.y_m
          << ", yaw_deg: " << o.yaw_deg;
      if (o.shape == Shape::kCylinder) {
        out << ", radius_m: " << o.radius_m;
      } else {
        out << ", size_x_m: " << o.size_x_m << ", size_y_m: " << o.size_y_m;
      }
      out << ", bottom_m: " << o.bottom_m << ", height_m: " << o.height_m << ", colour: " << col(o.colour)
          << " }\n";
    }
  }
  const DynamicSpec& d = w.dynamic;
  out << "dynamic:                     # occluders placed anew in every frame\n"
      << "   robots_min: " << d.robots_min << "\n   robots_max: " << d.robots_max
      << "\n   people_min: " << d.people_min << "\n   people_max: " << d.people_max
      << "\n   people_band_m: " << d.people_band_m << "\n";
  file.commit();
}

std::string defaultConfigDir() { return natlm::defaultConfigDir(); }

World presetWorld(const std::string& name, const std::string& config_dir) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(config_dir) / "sim" / "worlds";
  const fs::path file = dir / (name + ".yml");
  if (!fs::exists(file)) {
    std::string known;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".yml") known += (known.empty() ? "" : ", ") + e.path().stem().string();
    throw ConfigError("unknown world preset '" + name + "' (no " + file.string() + "); known: " +
                      (known.empty() ? "none" : known));
  }
  return loadWorld(file.string());
}

World presetWorld(const std::string& name) { return presetWorld(name, defaultConfigDir()); }

}  // namespace natlm::sim
