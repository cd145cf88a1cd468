#pragma once
// A ring that knows distances: triangulated landmarks give, for ring bins, the distance of the
// surroundings from the field centre. With it a view from any position can be predicted (the ring
// "warped" into the view from (x, y)), which removes parallax, the report's main error source away
// from the centre (section 5), and the centre-heading of a pose can be computed instead of assumed.
#include <vector>

#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

struct RingDistanceParams {
  double max_gap_deg = 25.0;     ///< interpolate between landmarks at most this far apart (seen from the centre)
  double min_distance_m = 1.0;   ///< landmarks nearer the centre than this are ignored (on the field, not surroundings)
  double max_sigma_m = 0.5;      ///< landmarks with a larger position sigma are ignored
};

/// Distance from the field centre for each of `bins` ring bins at `resolution_deg` (bin k at
/// bearing k * resolution_deg): linear interpolation in bearing between the landmarks (as seen from
/// the centre), 0 = unknown (no landmark within max_gap_deg / 2 on either side). Several landmarks
/// in one bin are combined by inverse-variance weighting.
std::vector<float> ringDistances(const std::vector<Landmark>& landmarks, int bins, double resolution_deg,
                                 const RingDistanceParams& params);

/// For a hypothesised robot position (x, y): for each ring bin, the field bearing (deg, [0, 360))
/// from (x, y) of the surroundings point the bin sees from the centre. Unknown bins (0) are
/// treated as infinitely far: the bearing is the bin's own bearing. Writes into `out` (resized).
void warpRingBearing(const std::vector<float>& distance_m, double resolution_deg, double x_m, double y_m,
                     std::vector<float>& out);
std::vector<float> warpRingBearing(const std::vector<float>& distance_m, double resolution_deg, double x_m,
                                   double y_m);

/// The centre-heading (dataset-format.md) of a robot at (x, y) looking along `heading_deg`: the
/// bearing from the centre of the surroundings point its optical axis meets, using the ring's
/// distances (where unknown: `fallback_distance_m`, <= 0 meaning infinitely far, i.e. the heading).
double centreHeadingFromPose(const std::vector<float>& distance_m, double resolution_deg, double x_m, double y_m,
                             double heading_deg, double fallback_distance_m = 0.0);

}  // namespace natlm::landmarks
