#pragma once
// The world as primitives for ray casting: vertical prisms over a 2D footprint (a wall segment, a
// rotated box, a circle) between two heights, each with side/top/bottom colours. A horizontal ray
// meets a footprint on an interval [rho_in, rho_out] of horizontal distance; a 3D ray with slope s
// (rise per metre) from height H is at H + s * rho there, which decides side, top, bottom or miss.
#include <limits>
#include <vector>

#include "natlm/sim/world.hpp"

namespace natlm::sim {

struct Prim {
  enum class Type : std::uint8_t { kSegment, kBox, kCircle } type = Type::kSegment;
  bool is_static = true;  ///< part of the static surroundings (walls, objects) for the centre-heading
  bool is_wall = false;   ///< a room wall: nothing behind it is visible
  float z0_m = 0.0F, z1_m = 1.0F;
  /// Segment: (x0, y0) -> (x1, y1). Box: centre (x0, y0), half sizes hx, hy, axis (c, s).
  /// Circle: centre (x0, y0), radius r.
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, hx = 0, hy = 0, c = 1, s = 0, r = 0;
  Colour side, top, bottom;
};

/// Where a horizontal ray meets a primitive: horizontal distances (m) and the side face's shading.
struct Hit {
  float rho_in_m = 0.0F, rho_out_m = 0.0F;
  float shade = 1.0F;
  int prim = -1;
};

/// Intersects the horizontal ray from (px, py) along the unit vector (dx, dy) with `p`. False when
/// it misses or starts inside the footprint. The side shading is a fixed directional light, so each
/// face of a box and the curve of a pillar read as distinct tones.
bool intersect(const Prim& p, double px, double py, double dx, double dy, Hit& hit);

/// Walls, wall segments, baseboards, goals and static objects of `world`.
std::vector<Prim> buildStaticPrims(const World& world);
/// Appends the prisms of dynamic occluders (not static: the centre-heading ignores them).
void appendOccluderPrims(const std::vector<Occluder>& occluders, std::vector<Prim>& prims);
/// The cylinder that bounds an occluder's prisms (what a detector's box outlines), metres.
struct OccluderExtent {
  double radius_m, height_m;
};
OccluderExtent occluderExtent(const Occluder& o);

/// Horizontal distance (m) from (x_m, y_m) along `bearing_deg` to the first static primitive that
/// spans height `z_m`; +inf if none. Dataset-format.md: the static world is walls + static objects.
double castStatic(const std::vector<Prim>& prims, double x_m, double y_m, double bearing_deg, double z_m);

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace natlm::sim
