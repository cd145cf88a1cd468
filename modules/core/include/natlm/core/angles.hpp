#pragma once
// Angle helpers. Degrees CCW from +x, wrapped to [0, 360) unless a function says otherwise.
#include <cmath>
#include <numbers>

namespace natlm {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// Wrap to [0, 360).
inline double wrap360(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w < 0.0) w += 360.0;
  return w >= 360.0 ? 0.0 : w;
}
/// Wrap to [-180, 180).
inline double wrap180(double deg) { return wrap360(deg + 180.0) - 180.0; }
/// Smallest absolute difference of two angles, in [0, 180].
inline double angularDistance(double a_deg, double b_deg) { return std::fabs(wrap180(a_deg - b_deg)); }
/// Positive modulo for ring indices.
inline int wrapIndex(int i, int n) {
  const int m = i % n;
  return m < 0 ? m + n : m;
}

}  // namespace natlm
