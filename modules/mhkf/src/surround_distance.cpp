#include "natlm/mhkf/surround_distance.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "natlm/core/angles.hpp"

namespace natlm::mhkf {

SurroundDistance SurroundDistance::constant(double distance_m) {
  if (!(distance_m > 0.5) || !std::isfinite(distance_m))
    throw std::invalid_argument("SurroundDistance: constant distance must be > 0.5 m, got " +
                                std::to_string(distance_m));
  SurroundDistance s;
  s.constant_m_ = distance_m;
  return s;
}

SurroundDistance SurroundDistance::table(std::vector<double> distance_m) {
  if (distance_m.size() < 4) throw std::invalid_argument("SurroundDistance: table needs at least 4 bins");
  for (std::size_t k = 0; k < distance_m.size(); ++k)
    if (!(distance_m[k] > 0.5) || !std::isfinite(distance_m[k]))
      throw std::invalid_argument("SurroundDistance: table bin " + std::to_string(k) + " must be > 0.5 m");
  SurroundDistance s;
  s.bin_deg_ = 360.0 / static_cast<double>(distance_m.size());
  s.table_ = std::move(distance_m);
  return s;
}

SurroundDistance SurroundDistance::fromRing(std::span<const float> distance_m, const SurroundDistance& fallback,
                                            int* known_bins) {
  int known = 0;
  std::vector<double> d(distance_m.size());
  const double bin_deg = distance_m.empty() ? 1.0 : 360.0 / static_cast<double>(distance_m.size());
  for (std::size_t k = 0; k < distance_m.size(); ++k) {
    const double v = static_cast<double>(distance_m[k]);
    // The same "unknown" as the heading module's PositionMatcher (<= 0), plus anything table() would
    // reject: a surroundings point inside the centre circle is no distance a ring can mean.
    if (std::isfinite(v) && v > 0.5) {
      d[k] = v;
      ++known;
    } else {
      d[k] = fallback.distanceAt(static_cast<double>(k) * bin_deg);
    }
  }
  if (known_bins) *known_bins = known;
  if (known == 0 || d.size() < 4) {
    if (known_bins) *known_bins = 0;
    return fallback;
  }
  return table(std::move(d));
}

double SurroundDistance::distanceAt(double bearing_deg) const {
  if (table_.empty()) return constant_m_;
  const int n = static_cast<int>(table_.size());
  const double f = wrap360(bearing_deg) / bin_deg_;
  const int k0 = static_cast<int>(std::floor(f));
  const double a = f - static_cast<double>(k0);
  const double d0 = table_[static_cast<std::size_t>(wrapIndex(k0, n))];
  const double d1 = table_[static_cast<std::size_t>(wrapIndex(k0 + 1, n))];
  return d0 + a * (d1 - d0);
}

namespace {
// Distance t >= 0 along the ray p + t u (|u| = 1) to the circle of radius r around the origin:
// |p + t u|^2 = r^2  ->  t = -p.u + sqrt((p.u)^2 - |p|^2 + r^2). A pose outside the circle (no
// sensible answer) clamps to a short positive distance rather than failing.
double rayToCircle(double px, double py, double ux, double uy, double r) {
  const double b = px * ux + py * uy;
  const double disc = b * b - (px * px + py * py) + r * r;
  const double t = -b + std::sqrt(disc > 0.0 ? disc : 0.0);
  return t > 0.1 ? t : 0.1;
}
}  // namespace

double SurroundDistance::centreHeadingDeg(double x_m, double y_m, double theta_rad) const {
  const double ux = std::cos(theta_rad), uy = std::sin(theta_rad);
  double r = table_.empty() ? constant_m_ : distanceAt(theta_rad * kDegPerRad);
  double t = rayToCircle(x_m, y_m, ux, uy, r);
  // A table is a star-shaped outline around the centre: fixed-point iteration on the bearing of the
  // hit point, re-reading the distance there (converges in a few steps for smooth outlines).
  for (int it = 0; it < 3 && !table_.empty(); ++it) {
    const double phi_deg = std::atan2(y_m + t * uy, x_m + t * ux) * kDegPerRad;
    r = distanceAt(phi_deg);
    t = rayToCircle(x_m, y_m, ux, uy, r);
  }
  return wrap360(std::atan2(y_m + t * uy, x_m + t * ux) * kDegPerRad);
}

}  // namespace natlm::mhkf
