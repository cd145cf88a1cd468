#pragma once
// A landmark map as a file: what a survey (the team's, before kick-off) hands to the landmarks
// module for relocalisation. CSV, one landmark per row:
//   x_m,y_m,kind,y,u,v,y2,u2,v2,cov_xx,cov_xy,cov_yy,support
// kind: centre | left_edge | right_edge (triangulation.hpp); colours 0..255; cov in m^2.
#include <string>
#include <vector>

#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

/// Writes `map` to `path` (AtomicFile: a temporary file renamed over it once complete and synced).
/// Throws WriteError naming the file when it cannot be written; an old file stays as it was.
void saveLandmarkMap(const std::vector<Landmark>& map, const std::string& path);

/// Reads a map written by saveLandmarkMap. Throws InputError naming the file and line of a missing
/// file, a wrong header or a malformed row.
std::vector<Landmark> loadLandmarkMap(const std::string& path);

}  // namespace natlm::landmarks
