#include "natlm/sim/scene.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::sim {
namespace {

// Horizontal light direction (unit), from the north-east: faces turned towards it are brighter.
constexpr double kLightX = 0.6, kLightY = 0.8;

float shadeFromNormal(double nx, double ny) {
  return static_cast<float>(0.84 + 0.16 * (nx * kLightX + ny * kLightY));
}

Colour scaled(const Colour& c, float k) { return {c.b * k, c.g * k, c.r * k}; }

Prim segment(double x0, double y0, double x1, double y1, double z0, double z1, const Colour& c,
             bool is_static, bool is_wall) {
  Prim p;
  p.type = Prim::Type::kSegment;
  p.x0 = x0, p.y0 = y0, p.x1 = x1, p.y1 = y1;
  p.z0_m = static_cast<float>(z0), p.z1_m = static_cast<float>(z1);
  p.side = p.top = c;
  p.bottom = scaled(c, 0.6F);
  p.is_static = is_static, p.is_wall = is_wall;
  return p;
}

Prim box(double cx, double cy, double sx, double sy, double yaw_deg, double z0, double z1, const Colour& c,
         bool is_static) {
  Prim p;
  p.type = Prim::Type::kBox;
  p.x0 = cx, p.y0 = cy, p.hx = sx / 2, p.hy = sy / 2;
  p.c = std::cos(yaw_deg * kRadPerDeg), p.s = std::sin(yaw_deg * kRadPerDeg);
  p.z0_m = static_cast<float>(z0), p.z1_m = static_cast<float>(z1);
  p.side = c;
  p.top = scaled(c, 1.08F);
  p.bottom = scaled(c, 0.55F);
  p.is_static = is_static;
  return p;
}

Prim circle(double cx, double cy, double r, double z0, double z1, const Colour& c, bool is_static) {
  Prim p;
  p.type = Prim::Type::kCircle;
  p.x0 = cx, p.y0 = cy, p.r = r;
  p.z0_m = static_cast<float>(z0), p.z1_m = static_cast<float>(z1);
  p.side = c;
  p.top = scaled(c, 1.08F);
  p.bottom = scaled(c, 0.55F);
  p.is_static = is_static;
  return p;
}

void addGoals(const FieldSpec& f, std::vector<Prim>& out) {
  const double hx = f.length_m / 2, hw = f.goal_width_m / 2, pr = f.goal_post_diameter_m / 2;
  const double top = f.goal_height_m;
  for (const double side : {-1.0, 1.0}) {
    const double gx = side * hx, bx = side * (hx + f.goal_depth_m);
    for (const double py : {-hw, hw}) {
      out.push_back(circle(gx, py, pr, 0.0, top, f.goal, false));
      out.push_back(circle(bx, py, pr / 2, 0.0, top, scaled(f.goal, 0.9F), false));
      // Side bar over the net's side, from front post to back post.
      out.push_back(box((gx + bx) / 2, py, f.goal_depth_m, pr, 0.0, top - pr, top, scaled(f.goal, 0.9F), false));
    }
    out.push_back(box(gx, 0.0, 2 * pr, f.goal_width_m, 0.0, top - 2 * pr, top, f.goal, false));
    out.push_back(box(bx, 0.0, pr, f.goal_width_m, 0.0, top - pr, top, scaled(f.goal, 0.9F), false));
  }
}

void addObject(const StaticObject& o, std::vector<Prim>& out) {
  const double top = o.bottom_m + o.height_m;
  switch (o.shape) {
    case Shape::kBox:
      out.push_back(box(o.x_m, o.y_m, o.size_x_m, o.size_y_m, o.yaw_deg, o.bottom_m, top, o.colour, true));
      break;
    case Shape::kCylinder:
      out.push_back(circle(o.x_m, o.y_m, o.radius_m, o.bottom_m, top, o.colour, true));
      break;
    case Shape::kDesk: {
      // A 4 cm top slab on four 5 cm legs: the camera (about 0.5 m) sees under it.
      out.push_back(box(o.x_m, o.y_m, o.size_x_m, o.size_y_m, o.yaw_deg, top - 0.04, top, o.colour, true));
      const double c = std::cos(o.yaw_deg * kRadPerDeg), s = std::sin(o.yaw_deg * kRadPerDeg);
      const double lx = o.size_x_m / 2 - 0.05, ly = o.size_y_m / 2 - 0.05;
      for (const double a : {-lx, lx})
        for (const double b : {-ly, ly})
          out.push_back(box(o.x_m + c * a - s * b, o.y_m + s * a + c * b, 0.05, 0.05, o.yaw_deg, 0.0, top - 0.04,
                            scaled(o.colour, 0.7F), true));
      break;
    }
    case Shape::kChair: {
      // Seat at 0.42-0.47 m, a backrest on the local -x edge up to the object's top, a pedestal.
      const double c = std::cos(o.yaw_deg * kRadPerDeg), s = std::sin(o.yaw_deg * kRadPerDeg);
      out.push_back(box(o.x_m, o.y_m, o.size_x_m, o.size_y_m, o.yaw_deg, 0.42, 0.47, o.colour, true));
      const double bx = -o.size_x_m / 2 + 0.02;
      out.push_back(box(o.x_m + c * bx, o.y_m + s * bx, 0.04, o.size_y_m, o.yaw_deg, 0.47, std::max(top, 0.6),
                        o.colour, true));
      out.push_back(circle(o.x_m, o.y_m, 0.03, 0.0, 0.42, Colour::rgb(50, 50, 50), true));
      break;
    }
  }
}

}  // namespace

bool intersect(const Prim& p, double px, double py, double dx, double dy, Hit& hit) {
  switch (p.type) {
    case Prim::Type::kSegment: {
      // Solve P + t d = A + u (B - A), t > 0, u in [0, 1].
      const double ex = p.x1 - p.x0, ey = p.y1 - p.y0;
      const double den = dx * ey - dy * ex;
      if (std::fabs(den) < 1e-12) return false;
      const double wx = p.x0 - px, wy = p.y0 - py;
      const double t = (wx * ey - wy * ex) / den;
      const double u = (wx * dy - wy * dx) / den;
      if (t <= 1e-6 || u < 0.0 || u > 1.0) return false;
      const double len = std::hypot(ex, ey);
      double nx = -ey / len, ny = ex / len;
      if (nx * dx + ny * dy > 0) nx = -nx, ny = -ny;  // the face towards the camera
      hit.rho_in_m = hit.rho_out_m = static_cast<float>(t);
      hit.shade = shadeFromNormal(nx, ny);
      return true;
    }
    case Prim::Type::kBox: {
      // Slab method in the box frame.
      const double rx = px - p.x0, ry = py - p.y0;
      const double ox = p.c * rx + p.s * ry, oy = -p.s * rx + p.c * ry;
      const double vx = p.c * dx + p.s * dy, vy = -p.s * dx + p.c * dy;
      double t0 = -kInfinity, t1 = kInfinity;
      int axis = 0;
      double sign = 1.0;
      const double o[2] = {ox, oy}, v[2] = {vx, vy}, h[2] = {p.hx, p.hy};
      for (int k = 0; k < 2; ++k) {
        if (std::fabs(v[k]) < 1e-12) {
          if (std::fabs(o[k]) > h[k]) return false;
          continue;
        }
        double ta = (-h[k] - o[k]) / v[k], tb = (h[k] - o[k]) / v[k];
        double sg = -1.0;  // entering through the -h face
        if (ta > tb) std::swap(ta, tb), sg = 1.0;
        if (ta > t0) t0 = ta, axis = k, sign = sg;
        t1 = std::min(t1, tb);
      }
      if (t0 > t1 || t0 <= 1e-6) return false;
      const double lnx = axis == 0 ? sign : 0.0, lny = axis == 1 ? sign : 0.0;
      hit.rho_in_m = static_cast<float>(t0);
      hit.rho_out_m = static_cast<float>(t1);
      hit.shade = shadeFromNormal(p.c * lnx - p.s * lny, p.s * lnx + p.c * lny);
      return true;
    }
    case Prim::Type::kCircle: {
      const double rx = px - p.x0, ry = py - p.y0;
      const double b = rx * dx + ry * dy, cc = rx * rx + ry * ry - p.r * p.r;
      const double disc = b * b - cc;
      if (disc < 0.0 || cc <= 0.0) return false;
      const double sq = std::sqrt(disc);
      const double t0 = -b - sq, t1 = -b + sq;
      if (t0 <= 1e-6) return false;
      const double nx = (rx + t0 * dx) / p.r, ny = (ry + t0 * dy) / p.r;
      hit.rho_in_m = static_cast<float>(t0);
      hit.rho_out_m = static_cast<float>(t1);
      hit.shade = shadeFromNormal(nx, ny);
      return true;
    }
  }
  return false;
}

std::vector<Prim> buildStaticPrims(const World& world) {
  std::vector<Prim> out;
  const RoomSpec& r = world.room;
  // Walls first; segments sit a few millimetres in front so that they win against the wall.
  out.push_back(segment(r.x_min_m, r.y_max_m, r.x_max_m, r.y_max_m, 0, r.height_m, r.wall, true, true));  // N
  out.push_back(segment(r.x_min_m, r.y_min_m, r.x_max_m, r.y_min_m, 0, r.height_m, r.wall, true, true));  // S
  out.push_back(segment(r.x_max_m, r.y_min_m, r.x_max_m, r.y_max_m, 0, r.height_m, r.wall, true, true));  // E
  out.push_back(segment(r.x_min_m, r.y_min_m, r.x_min_m, r.y_max_m, 0, r.height_m, r.wall, true, true));  // W
  auto onWall = [&](WallSide side, double from, double to, double z0, double z1, const Colour& c, double off) {
    switch (side) {
      case WallSide::kNorth: return segment(from, r.y_max_m - off, to, r.y_max_m - off, z0, z1, c, true, false);
      case WallSide::kSouth: return segment(from, r.y_min_m + off, to, r.y_min_m + off, z0, z1, c, true, false);
      case WallSide::kEast: return segment(r.x_max_m - off, from, r.x_max_m - off, to, z0, z1, c, true, false);
      case WallSide::kWest: return segment(r.x_min_m + off, from, r.x_min_m + off, to, z0, z1, c, true, false);
    }
    return segment(0, 0, 0, 0, 0, 0, c, true, false);
  };
  if (r.baseboard_height_m > 0.0) {
    out.push_back(onWall(WallSide::kNorth, r.x_min_m, r.x_max_m, 0, r.baseboard_height_m, r.baseboard, 0.002));
    out.push_back(onWall(WallSide::kSouth, r.x_min_m, r.x_max_m, 0, r.baseboard_height_m, r.baseboard, 0.002));
    out.push_back(onWall(WallSide::kEast, r.y_min_m, r.y_max_m, 0, r.baseboard_height_m, r.baseboard, 0.002));
    out.push_back(onWall(WallSide::kWest, r.y_min_m, r.y_max_m, 0, r.baseboard_height_m, r.baseboard, 0.002));
  }
  for (std::size_t i = 0; i < world.segments.size(); ++i) {
    const WallSegment& s = world.segments[i];
    // Later segments a little further forward: they cover earlier ones where they overlap.
    out.push_back(onWall(s.wall, s.from_m, s.to_m, s.bottom_m, s.top_m, s.colour,
                         0.005 + 0.0002 * static_cast<double>(i)));
  }
  if (world.field.goals) addGoals(world.field, out);
  for (const StaticObject& o : world.objects) addObject(o, out);
  return out;
}

namespace {
// The widest part and the top of each occluder kind (appendOccluderPrims, occluderExtent).
constexpr OccluderExtent kRobotExtent{0.13, 0.58}, kPersonExtent{0.20, 1.72};
}  // namespace

void appendOccluderPrims(const std::vector<Occluder>& occluders, std::vector<Prim>& prims) {
  for (const Occluder& o : occluders) {
    if (o.kind == Occluder::Kind::kRobot) {
      // A Nao, 0.58 m: legs and head in the shell colour, the jersey band in between.
      prims.push_back(circle(o.x_m, o.y_m, 0.11, 0.0, 0.30, o.body, false));
      prims.push_back(circle(o.x_m, o.y_m, kRobotExtent.radius_m, 0.30, 0.45, o.accent, false));
      prims.push_back(circle(o.x_m, o.y_m, 0.09, 0.45, kRobotExtent.height_m, o.body, false));
    } else {
      prims.push_back(circle(o.x_m, o.y_m, 0.15, 0.0, 0.85, o.accent, false));
      prims.push_back(circle(o.x_m, o.y_m, kPersonExtent.radius_m, 0.85, 1.50, o.body, false));
      prims.push_back(
          circle(o.x_m, o.y_m, 0.10, 1.50, kPersonExtent.height_m, Colour::rgb(205, 160, 130), false));
    }
  }
}

OccluderExtent occluderExtent(const Occluder& o) {
  return o.kind == Occluder::Kind::kRobot ? kRobotExtent : kPersonExtent;
}

double castStatic(const std::vector<Prim>& prims, double x_m, double y_m, double bearing_deg, double z_m) {
  const double dx = std::cos(bearing_deg * kRadPerDeg), dy = std::sin(bearing_deg * kRadPerDeg);
  double best = kInfinity;
  Hit h;
  for (const Prim& p : prims) {
    if (!p.is_static || z_m < p.z0_m || z_m > p.z1_m) continue;
    if (intersect(p, x_m, y_m, dx, dy, h) && h.rho_in_m < best) best = h.rho_in_m;
  }
  return best;
}

}  // namespace natlm::sim
