#pragma once
// Ground truth exactly as dataset-format.md defines it.
#include <vector>

#include "natlm/sim/camera_model.hpp"
#include "natlm/sim/scene.hpp"
#include "natlm/sim/world.hpp"

namespace natlm::sim {

/// Caches the static primitives of a world so that truth queries are cheap.
class StaticWorld {
 public:
  explicit StaticWorld(const World& world);
  /// Centre-heading: cast the optical axis's horizontal direction from (x, y) at camera height into
  /// the static world (walls + static objects, not robots or people) and take the bearing of the hit
  /// point from the field centre (0, 0). Degrees in [0, 360). Falls back to the heading if nothing
  /// is hit (an open world).
  [[nodiscard]] double centreHeading(const RobotPose& pose) const;
  /// Distance (m) from the field centre to the static world along `bearing_deg`, at height z_m.
  [[nodiscard]] double rangeFromCentre(double bearing_deg, double z_m = 0.5) const;
  /// The hit point (x, y) of a horizontal ray at height z_m; false if none.
  bool hitPoint(double x_m, double y_m, double bearing_deg, double z_m, double& hx_m, double& hy_m) const;
  [[nodiscard]] const std::vector<Prim>& prims() const { return prims_; }

 private:
  std::vector<Prim> prims_;
};

/// One-shot conveniences over StaticWorld (build the primitives each call).
double centreHeading(const World& world, const RobotPose& pose, double camera_height_m = 0.5);
double staticRangeFromCentre(const World& world, double bearing_deg, double z_m = 0.5);

}  // namespace natlm::sim
