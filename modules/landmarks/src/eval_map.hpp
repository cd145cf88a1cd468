#pragma once
// Step 1 of `natlm landmarks eval` and all of `natlm landmarks distances`: a landmark map from
// simulated pairs of robots at known poses (appendix 8.1.1 steps 1-7), and how well the ring
// distances made from it match the scene's truth.
#include <vector>

#include "natlm/cli/options.hpp"

#include "eval_draw.hpp"
#include "eval_run.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks::eval {

/// Every landmark the mapping pairs triangulate (unfused), their errors written into `st`
/// (err_clean*, err_report). The mapping poses come from `draw` alone (never from a dataset).
std::vector<Landmark> mapScene(Scene& scene, const LandmarksParams& params, const EvalOptions& opt,
                               Draw& draw, SceneStats& st);

/// Fuses `sightings` (map.fuse_radius_m / colour_threshold) and splits them into the ring's map
/// (support >= map.min_support) and relocalisation's (support >= relocalisation.min_support).
void splitMaps(const std::vector<Landmark>& sightings, const LandmarksParams& params,
               std::vector<Landmark>& ring_map, std::vector<Landmark>& reloc_map);

struct RingAccuracy {
  double coverage = 0.0;        ///< share of bins with a distance, [0, 1]
  double median_error_m = 0.0;  ///< |estimated - true| over the known bins whose truth is finite
  int compared = 0;             ///< bins compared
};

/// Ring distances against the scene's true range from the field centre (Scene::rangeFromCentre).
/// The mapping options both `landmarks eval` and `landmarks distances` take: --pairs, --map-views,
/// --map-pan (defaults from `opt` as given).
void addMappingOptions(natlm::cli::po::options_description& desc, EvalOptions& opt);

RingAccuracy ringAccuracy(const Scene& scene, const std::vector<float>& distance_m, double resolution_deg);

}  // namespace natlm::landmarks::eval
