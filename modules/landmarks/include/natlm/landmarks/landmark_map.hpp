#pragma once
// A landmark map from many pairs of robots: repeated sightings of one landmark are fused, and
// landmarks seen by too few pairs (more often wrong matches) can be dropped before relocalisation.
#include <vector>

#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

struct MapParams {
  double fuse_radius_m = 0.2;      ///< landmarks of one kind closer than this are one landmark ...
  double colour_threshold = 30.0;  ///< ... when their colours differ by at most this (|dY|+|dU|+|dV|)
  int min_support = 1;             ///< keep only landmarks seen by at least this many pairs
};

/// Fuses `in` (inverse-variance weighted positions, support = number of sightings, written to
/// `Landmark::support`) and drops those below min_support.
std::vector<Landmark> fuseLandmarks(const std::vector<Landmark>& in, const MapParams& params);

}  // namespace natlm::landmarks
