#pragma once
// SurroundDistance: how far the static surroundings are from the field centre, per bearing, and the
// predicted centre-heading of a pose that follows from it.
//
// Centre-heading (dataset-format.md; source report 3.1 "the heading of a robot if it was placed on
// the centre of the field", made exact): the bearing, seen from the field centre, of the point P of
// the surroundings that the optical axis meets at camera height. For a robot at p = (x, y) facing
// theta, P = p + t * u with u = (cos theta, sin theta) and t > 0 the distance along the ray to the
// surroundings, so the prediction is atan2(P_y, P_x). Far surroundings make it tend to theta; near
// ones make it differ (parallax, report 5.3).
#include <span>
#include <vector>

namespace natlm::mhkf {

class SurroundDistance {
 public:
  /// Surroundings on a circle of `distance_m` around the field centre (a room of that size).
  static SurroundDistance constant(double distance_m);
  /// Surroundings at distance_m[k] from the centre at bearing k * 360 / N degrees (e.g. the ring's
  /// per-bin distances from the landmarks module), linearly interpolated between bins.
  static SurroundDistance table(std::vector<double> distance_m);
  /// The model for a ring that knows distances (ring::Ring::distance_m: bin k at bearing
  /// k * 360 / N, as the landmarks module or `natlm ring build --distances` fill it). A bin the ring
  /// does not know (<= 0.5 m, NaN) takes `fallback`'s distance at its bearing (the configured model).
  /// With no known bin (or an empty vector) the result is `fallback` itself. `known_bins`, when not
  /// null, receives how many bins came from the ring.
  static SurroundDistance fromRing(std::span<const float> distance_m, const SurroundDistance& fallback,
                                   int* known_bins = nullptr);

  /// Distance of the surroundings from the field centre at bearing `bearing_deg` (from the centre).
  [[nodiscard]] double distanceAt(double bearing_deg) const;
  /// Predicted centre-heading (degrees, [0, 360)) of a robot at (x_m, y_m) facing theta_rad.
  [[nodiscard]] double centreHeadingDeg(double x_m, double y_m, double theta_rad) const;
  [[nodiscard]] bool isConstant() const { return table_.empty(); }
  /// Bins of the table (0 for a constant model).
  [[nodiscard]] int bins() const { return static_cast<int>(table_.size()); }

 private:
  double constant_m_ = 8.0;
  std::vector<double> table_;  // empty: constant
  double bin_deg_ = 1.0;
};

}  // namespace natlm::mhkf
