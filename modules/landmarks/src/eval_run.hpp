#pragma once
// The measurements of `natlm landmarks eval` (docs/landmarks.md, "Figures").
#include <cstdint>
#include <vector>

#include "eval_scene.hpp"
#include "natlm/landmarks/params.hpp"

namespace natlm::landmarks::eval {

struct EvalOptions {
  int mapping_pairs = 32;          ///< pairs of robots at known poses that map the scene
  int map_views = 1;               ///< headings per mapping pair (the pair turns together)
  double map_pan_deg = 40.0;       ///< between those headings, degrees
  int trials = 100;                ///< relocalisation trials from random field poses
  std::uint64_t seed = 1;
  double heading_sigma_deg = 3.0;  ///< error of the heading hypothesis relocalisation is given
  double pose_noise_m = 0.0;       ///< error of the mapping robots' "known" positions (1-sigma)
  double pose_noise_deg = 0.0;     ///< and headings
  int views = 1;                   ///< frames per relocalisation (1; 3: head panned +-40 deg; 5: also +-80)
  double near_m = 6.0;             ///< landmark errors are scored within this distance of both robots
  bool no_heading = true;          ///< also run the circle (no-heading) relocalisation
  bool verbose = false;            ///< per pair / trial lines on stderr
};

struct SceneStats {
  std::vector<double> err_clean, err_clean_centres, err_clean_edges, err_report;  ///< m, within near_m
  std::vector<double> err_clean_all;   ///< m, any distance
  int map_size = 0;
  int trials = 0, ok = 0, ok_noheading = 0, dominant = 0, no_candidates = 0;
  int ok_when_dominant = 0;
  std::vector<int> raw_candidates;
  double ring_coverage = 0.0;          ///< share of ring bins with a distance
  double ring_median_error_m = 0.0;    ///< |estimated - true| distance from the centre, known bins
  // Centre-heading of poses > 2 m from the centre: |predicted - true|, degrees.
  std::vector<double> ch_err_distances, ch_err_constant, ch_err_heading;
};

SceneStats runScene(Scene& scene, const LandmarksParams& params, const EvalOptions& opt);

}  // namespace natlm::landmarks::eval
