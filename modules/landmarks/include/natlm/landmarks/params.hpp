#pragma once
// All parameters of the landmarks module, read from config/landmarks.yml (every key required).
#include <string>

#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/edit_distance.hpp"
#include "natlm/landmarks/landmark_map.hpp"
#include "natlm/landmarks/relocalisation.hpp"
#include "natlm/landmarks/ring_distance.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm {
class Config;
}

namespace natlm::landmarks {

struct LandmarksParams {
  BandParams bands;
  MatchParams matching;
  bool use_gate = true;    ///< matchBands with the triangulation gate
  bool use_edges = true;   ///< triangulate and relocalise from band edges as well as centres
  TriangulationParams triangulation;
  RelocParams relocalisation;
  RingDistanceParams ring_distance;
  MapParams map;
};

/// Reads every section; a missing key or a value out of range throws ConfigError naming it.
LandmarksParams loadParams(const Config& cfg);
LandmarksParams loadParams(const std::string& path);

}  // namespace natlm::landmarks
