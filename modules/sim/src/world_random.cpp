// The random world generator and the per-frame placement of dynamic occluders.
// Only what crosses camera height (about 0.5 m) reaches the horizon the methods compare, so the
// generator mixes full-height panels, doors and shelves with posters above eye level and objects
// of every height: the colour sequence along the horizon then changes with the viewpoint
// (occlusion, reordering, parallax: source report, section 5).
#include <algorithm>
#include <cmath>

#include "natlm/core/error.hpp"
#include "natlm/sim/rng.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {
namespace {

Colour saturated(Rng& rng) {
  // A random hue at medium-high saturation, the posters/panels/boxes of a lab.
  const double h = rng.uniform(0.0, 6.0), s = rng.uniform(0.45, 0.9), v = rng.uniform(90.0, 230.0);
  const double c = v * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  return Colour::rgb(r + m, g + m, b + m);
}

Colour muted(Rng& rng) {
  // Browns, greys, off-whites: doors, desks, cardboard boxes.
  switch (rng.integer(0, 3)) {
    case 0:
      return Colour::rgb(rng.uniform(110, 170), rng.uniform(70, 110), rng.uniform(40, 70));  // wood
    case 1: {
      const double g = rng.uniform(60, 200);
      return Colour::rgb(g, g, g + rng.uniform(-8, 8));
    }
    case 2:
      return Colour::rgb(rng.uniform(160, 200), rng.uniform(120, 150), rng.uniform(80, 100));  // cardboard
    default:
      return Colour::rgb(rng.uniform(215, 245), rng.uniform(215, 245), rng.uniform(205, 240));
  }
}

void addSegments(World& w, WallSide side, double lo, double hi, int count, Rng& rng) {
  for (int i = 0; i < count; ++i) {
    WallSegment s;
    s.wall = side;
    const double len = rng.uniform(0.5, 2.6);
    s.from_m = rng.uniform(lo, std::max(lo, hi - len));
    s.to_m = std::min(hi, s.from_m + len);
    const int kind = rng.integer(0, 9);
    if (kind <= 3) {  // a full-height coloured panel or curtain
      s.kind = "panel", s.bottom_m = rng.uniform(0.0, 0.35),
      s.top_m = w.room.height_m - rng.uniform(0.0, 0.4);
      s.colour = saturated(rng);
    } else if (kind <= 5) {
      s.kind = "door", s.bottom_m = 0.0, s.top_m = rng.uniform(2.0, 2.2);
      s.to_m = std::min(hi, s.from_m + rng.uniform(0.8, 1.6));
      s.colour = muted(rng);
    } else if (kind == 6) {
      s.kind = "window", s.bottom_m = rng.uniform(0.8, 1.1), s.top_m = std::min(w.room.height_m, 2.3);
      s.colour = Colour::rgb(rng.uniform(150, 190), rng.uniform(190, 215), rng.uniform(220, 245));
    } else if (kind == 7) {
      s.kind = "shelf", s.bottom_m = 0.0, s.top_m = rng.uniform(0.9, 2.0);
      s.colour = muted(rng);
    } else {
      s.kind = "poster", s.bottom_m = rng.uniform(0.3, 1.3), s.top_m = s.bottom_m + rng.uniform(0.4, 1.2);
      s.top_m = std::min(s.top_m, w.room.height_m);
      s.colour = saturated(rng);
    }
    s.name = std::string(wallSideName(side)) + "_" + s.kind + "_" + std::to_string(i);
    w.segments.push_back(s);
  }
}

}  // namespace

World randomWorld(std::uint64_t seed, const RandomWorldParams& p) {
  Rng rng(seed);
  World w;
  w.name = "random-" + std::to_string(seed);
  const double cx = w.field.length_m / 2 + w.field.border_m, cy = w.field.width_m / 2 + w.field.border_m;
  auto gap = [&] { return rng.uniform(p.wall_distance_min_m, p.wall_distance_max_m); };
  w.room.x_min_m = -cx - gap(), w.room.x_max_m = cx + gap();
  w.room.y_min_m = -cy - gap(), w.room.y_max_m = cy + gap();
  w.room.height_m = rng.uniform(2.6, 3.4);
  const double g = rng.uniform(185, 225);
  w.room.wall = Colour::rgb(g + rng.uniform(-10, 10), g + rng.uniform(-10, 10), g + rng.uniform(-10, 10));
  w.room.floor = Colour::rgb(rng.uniform(90, 140), rng.uniform(90, 140), rng.uniform(90, 140));
  w.room.ceiling = Colour::rgb(rng.uniform(20, 50), rng.uniform(20, 50), rng.uniform(20, 50));
  for (const WallSide side : {WallSide::kNorth, WallSide::kSouth, WallSide::kEast, WallSide::kWest}) {
    const bool along_x = side == WallSide::kNorth || side == WallSide::kSouth;
    const double lo = along_x ? w.room.x_min_m : w.room.y_min_m,
                 hi = along_x ? w.room.x_max_m : w.room.y_max_m;
    const std::size_t first = w.segments.size();
    addSegments(w, side, lo, hi, rng.integer(p.segments_per_wall_min, p.segments_per_wall_max), rng);
    if (p.blank_wall_probability > 0.0 || p.repeat_wall_probability > 0.0) {
      // (a stream of its own per wall: the draws above are those of a world without these)
      Rng extra(seed * 0x9E3779B97F4A7C15ULL + 77 + static_cast<std::uint64_t>(side));
      if (extra.chance(p.blank_wall_probability)) {
        w.segments.resize(first);  // a bare wall
      } else if (w.segments.size() > first && extra.chance(p.repeat_wall_probability)) {
        // Copies of the wall's first segment, evenly spaced along it.
        const WallSegment model = w.segments[first];
        w.segments.resize(first);
        const double len = model.to_m - model.from_m, pitch = len + extra.uniform(0.4, 1.5);
        const int copies = std::max(2, static_cast<int>((hi - lo - 0.2) / pitch));
        const double start = lo + 0.5 * (hi - lo - (copies * pitch - (pitch - len)));
        for (int i = 0; i < copies; ++i) {
          WallSegment c = model;
          c.from_m = start + i * pitch;
          c.to_m = c.from_m + len;
          c.name = model.name + "_copy_" + std::to_string(i);
          w.segments.push_back(c);
        }
      }
    }
  }
  const int n_obj = rng.integer(p.objects_min, p.objects_max);
  for (int i = 0; i < n_obj; ++i) {
    StaticObject o;
    const int kind = rng.integer(0, 9);
    if (kind <= 3) {
      o.shape = Shape::kBox, o.size_x_m = rng.uniform(0.3, 1.2), o.size_y_m = rng.uniform(0.3, 1.2);
      o.height_m = rng.uniform(0.3, 1.6), o.colour = rng.chance(0.5) ? saturated(rng) : muted(rng);
    } else if (kind <= 5) {
      o.shape = Shape::kCylinder, o.radius_m = rng.uniform(0.08, 0.35);
      o.height_m = rng.chance(0.6) ? w.room.height_m : rng.uniform(0.6, 2.0);
      o.colour = rng.chance(0.5) ? muted(rng) : saturated(rng);
    } else if (kind <= 7) {
      o.shape = Shape::kDesk, o.size_x_m = rng.uniform(1.0, 1.8), o.size_y_m = rng.uniform(0.6, 0.9);
      o.height_m = rng.uniform(0.7, 0.78), o.colour = muted(rng);
    } else {
      o.shape = Shape::kChair, o.size_x_m = 0.45, o.size_y_m = 0.45, o.height_m = rng.uniform(0.8, 1.0);
      o.colour = rng.chance(0.5) ? saturated(rng) : muted(rng);
    }
    o.yaw_deg = rng.chance(0.5) ? 0.0 : rng.uniform(-45.0, 45.0);
    // Somewhere between the carpet edge and the walls (the carpet stays free for play).
    const double ext = o.shape == Shape::kCylinder ? o.radius_m : 0.5 * std::hypot(o.size_x_m, o.size_y_m);
    for (int attempt = 0; attempt < 50; ++attempt) {
      o.x_m = rng.uniform(w.room.x_min_m + ext, w.room.x_max_m - ext);
      o.y_m = rng.uniform(w.room.y_min_m + ext, w.room.y_max_m - ext);
      if (std::fabs(o.x_m) > cx + ext + 0.05 || std::fabs(o.y_m) > cy + ext + 0.05) break;
    }
    if (std::fabs(o.x_m) <= cx + ext + 0.05 && std::fabs(o.y_m) <= cy + ext + 0.05) continue;  // no room
    o.name = std::string(shapeName(o.shape)) + "_" + std::to_string(i);
    w.objects.push_back(o);
  }
  w.dynamic.robots_min = p.robots_min, w.dynamic.robots_max = std::max(p.robots_min, p.robots_max);
  w.dynamic.people_min = p.people_min, w.dynamic.people_max = std::max(p.people_min, p.people_max);
  w.dynamic.people_band_m = p.people_band_m;
  return w;
}

RandomWorldParams randomWorldStyle(const std::string& style) {
  RandomWorldParams p;
  if (style == "lab") return p;
  if (style == "lab-uncluttered") {
    p.segments_per_wall_min = 1, p.segments_per_wall_max = 3, p.objects_min = 2, p.objects_max = 5;
    p.robots_min = 0, p.robots_max = 2, p.people_max = 0;
    return p;
  }
  if (style == "venue") {
    p.segments_per_wall_min = 2, p.segments_per_wall_max = 5, p.objects_min = 3, p.objects_max = 8;
    p.robots_min = 3, p.robots_max = 7, p.people_min = 8, p.people_max = 25, p.people_band_m = 2.5;
    p.wall_distance_min_m = 3.0, p.wall_distance_max_m = 6.0;
    return p;
  }
  if (style == "blank") {
    p.segments_per_wall_min = 0, p.segments_per_wall_max = 1, p.objects_min = 0, p.objects_max = 1;
    p.robots_min = 0, p.robots_max = 2, p.people_max = 0;
    return p;
  }
  if (style == "hall") {  // a sports hall: far walls, bare or with rows of identical windows and panels
    p.segments_per_wall_min = 1, p.segments_per_wall_max = 4, p.objects_min = 2, p.objects_max = 6;
    p.robots_min = 2, p.robots_max = 5, p.people_min = 2, p.people_max = 10, p.people_band_m = 2.0;
    p.wall_distance_min_m = 2.0, p.wall_distance_max_m = 5.0;
    p.blank_wall_probability = 0.3, p.repeat_wall_probability = 0.6;
    return p;
  }
  throw ConfigError("unknown random-world style '" + style + "' (lab, lab-uncluttered, venue, blank, hall)");
}

std::vector<Occluder> placeOccluders(const World& world, Rng& rng, double x_m, double y_m,
                                     double keep_clear_m) {
  std::vector<Occluder> out;
  const DynamicSpec& d = world.dynamic;
  const int robots = rng.integer(d.robots_min, std::max(d.robots_min, d.robots_max));
  const int people = rng.integer(d.people_min, std::max(d.people_min, d.people_max));
  const double hx = world.field.length_m / 2, hy = world.field.width_m / 2;
  static const Colour kJerseys[] = {Colour::rgb(200, 30, 30), Colour::rgb(30, 60, 200),
                                    Colour::rgb(30, 30, 30), Colour::rgb(230, 200, 30),
                                    Colour::rgb(240, 240, 240)};
  auto clear = [&](double x, double y, double r) {
    if (std::hypot(x - x_m, y - y_m) < keep_clear_m + r) return false;
    return std::all_of(out.begin(), out.end(),
                       [&](const Occluder& o) { return std::hypot(o.x_m - x, o.y_m - y) > r + 0.25; });
  };
  for (int i = 0; i < robots; ++i) {
    Occluder o;
    o.kind = Occluder::Kind::kRobot;
    const double shell = rng.uniform(200, 240);
    o.body = Colour::rgb(shell, shell, shell + rng.uniform(-5, 5));
    o.accent = kJerseys[rng.integer(0, 4)];
    for (int a = 0; a < 30; ++a) {
      o.x_m = rng.uniform(-hx, hx), o.y_m = rng.uniform(-hy, hy);
      if (clear(o.x_m, o.y_m, 0.15)) {
        out.push_back(o);
        break;
      }
    }
  }
  const double cx = hx + world.field.border_m, cy = hy + world.field.border_m;
  for (int i = 0; i < people; ++i) {
    Occluder o;
    o.kind = Occluder::Kind::kPerson;
    o.body = Colour::rgb(rng.uniform(20, 230), rng.uniform(20, 230), rng.uniform(20, 230));
    o.accent = Colour::rgb(rng.uniform(20, 90), rng.uniform(20, 90), rng.uniform(40, 120));
    for (int a = 0; a < 30; ++a) {
      const double off = rng.uniform(0.25, std::max(0.3, d.people_band_m));
      const int side = rng.integer(0, 3);
      if (side < 2) {
        o.x_m = rng.uniform(-cx, cx), o.y_m = (side == 0 ? 1 : -1) * (cy + off);
      } else {
        o.y_m = rng.uniform(-cy, cy), o.x_m = (side == 2 ? 1 : -1) * (cx + off);
      }
      const RoomSpec& r = world.room;
      const bool inside = o.x_m > r.x_min_m + 0.25 && o.x_m < r.x_max_m - 0.25 && o.y_m > r.y_min_m + 0.25 &&
                          o.y_m < r.y_max_m - 0.25;
      if (inside && clear(o.x_m, o.y_m, 0.25)) {
        out.push_back(o);
        break;
      }
    }
  }
  return out;
}

}  // namespace natlm::sim
