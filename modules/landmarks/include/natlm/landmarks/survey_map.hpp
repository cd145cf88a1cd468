#pragma once
// A landmark map from a team's survey: every robot took views from a pose it knows, and every
// pair of views of two different robots that look at the same part of the surroundings is
// matched (BandMatcher with the triangulation gate), triangulated and fused (source report,
// appendix 8.1.1 steps 5-7: the stereo method with teammates as the two "eyes"). The result is
// a pure function of the set of views, whatever order they arrived in, so teammates that
// received the same views build the same map (docs/demo.md, "The survey").
#include <functional>
#include <vector>

#include "natlm/landmarks/params.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {

/// One view of the survey: the bands (relative bearings) player `player` saw in its view number
/// `view` from `pose`.
struct SurveyView {
  int player = 0;
  int view = 0;
  Pose2 pose;
  std::vector<ColourBand> bands;
};

struct SurveyMap {
  std::vector<Landmark> sightings;                     ///< every triangulated point, unfused
  std::vector<std::array<Pose2, 2>> sighting_poses;    ///< the two views' poses of each sighting
  std::vector<std::array<int, 2>> sighting_players;    ///< ... their players
  std::vector<std::array<int, 2>> sighting_views;      ///< ... and view numbers
  std::vector<Landmark> landmarks;                     ///< fused, support >= params.map.min_support
  std::vector<float> distance_m;                       ///< ring distances from `landmarks` (0 = unknown)
  int pairs = 0;                                       ///< view pairs matched
};

/// Which views make a pair.
struct SurveyPairing {
  int max_view_offset = 0;     ///< view numbers differ by at most this ...
  int directions = 0;          ///< ... counted circularly modulo this when > 0 (view v looks along direction v % directions)
  double min_baseline_m = 0.0; ///< the two poses at least this far apart (a short baseline: ill-conditioned)
  double max_baseline_m = 1e9; ///< ... and at most this far (a wide one sees different things in a different order)
  /// Sightings inside |x| <= this and |y| <= keep_out_half_width_m are dropped: the surroundings
  /// stand around the field, so a point on it is a teammate seen by both or a wrong match. 0 = off.
  double keep_out_half_length_m = 0.0, keep_out_half_width_m = 0.0;
};

/// Pairs views of different players as `pairing` says, triangulates (edges as params.use_edges
/// says), fuses (params.map) and computes ring distances for `ring_bins` bins of
/// `ring_resolution_deg` (params.ring_distance). Views are taken in (player, view) order, so the
/// map does not depend on the order of `views`.
SurveyMap buildSurveyMap(std::vector<SurveyView> views, const LandmarksParams& params, const SurveyPairing& pairing,
                         int ring_bins, double ring_resolution_deg);

/// Horizontal distance from (x, y) along a field bearing (deg) to the world's truth (+inf: none).
using RangeFn = std::function<double(double x_m, double y_m, double bearing_deg)>;

/// How far `l` lies from where the true ray from `from` towards it meets the world: the smallest
/// |range - distance| over bearings within +-0.3 deg (the ray through an edge may graze either
/// side of it); the measure of `natlm landmarks eval` (docs/landmarks.md). +inf when no ray hits.
double radialError(const RangeFn& range, const Pose2& from, const Landmark& l);

}  // namespace natlm::landmarks
