#include "natlm/sim/ground_truth.hpp"

#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::sim {

StaticWorld::StaticWorld(const World& world) : prims_(buildStaticPrims(world)) {}

bool StaticWorld::hitPoint(double x_m, double y_m, double bearing_deg, double z_m, double& hx_m,
                           double& hy_m) const {
  const double rho = castStatic(prims_, x_m, y_m, bearing_deg, z_m);
  if (!std::isfinite(rho)) return false;
  hx_m = x_m + rho * std::cos(bearing_deg * kRadPerDeg);
  hy_m = y_m + rho * std::sin(bearing_deg * kRadPerDeg);
  return true;
}

double StaticWorld::centreHeading(const RobotPose& pose) const {
  const double z = pose.height_m > 0.0 ? pose.height_m : 0.5;
  double hx = 0, hy = 0;
  if (!hitPoint(pose.x_m, pose.y_m, pose.heading_deg, z, hx, hy)) return wrap360(pose.heading_deg);
  return wrap360(std::atan2(hy, hx) * kDegPerRad);
}

double StaticWorld::rangeFromCentre(double bearing_deg, double z_m) const {
  return castStatic(prims_, 0.0, 0.0, bearing_deg, z_m);
}

double centreHeading(const World& world, const RobotPose& pose, double camera_height_m) {
  RobotPose p = pose;
  if (p.height_m <= 0.0) p.height_m = camera_height_m;
  return StaticWorld(world).centreHeading(p);
}

double staticRangeFromCentre(const World& world, double bearing_deg, double z_m) {
  return StaticWorld(world).rangeFromCentre(bearing_deg, z_m);
}

}  // namespace natlm::sim
