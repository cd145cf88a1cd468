// A landmark map from a team's survey views (survey_map.hpp).
#include "natlm/landmarks/survey_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "natlm/core/angles.hpp"
#include "natlm/landmarks/edit_distance.hpp"
#include "natlm/landmarks/landmark_map.hpp"
#include "natlm/landmarks/ring_distance.hpp"

namespace natlm::landmarks {

SurveyMap buildSurveyMap(std::vector<SurveyView> views, const LandmarksParams& params, const SurveyPairing& pairing,
                         int ring_bins, double ring_resolution_deg) {
  std::sort(views.begin(), views.end(), [](const SurveyView& a, const SurveyView& b) {
    return a.player != b.player ? a.player < b.player : a.view < b.view;
  });
  SurveyMap map;
  BandMatcher matcher(params.matching);
  std::vector<Landmark> found;
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (std::size_t j = i + 1; j < views.size(); ++j) {
      const SurveyView& a = views[i];
      const SurveyView& b = views[j];
      // Two eyes must be two robots: one robot's own views share a position (no baseline).
      int offset = std::abs(a.view - b.view);
      if (pairing.directions > 0) {
        offset %= pairing.directions;
        offset = std::min(offset, pairing.directions - offset);
      }
      if (a.player == b.player || offset > pairing.max_view_offset) continue;
      if (a.bands.empty() || b.bands.empty()) continue;
      const double baseline = std::hypot(a.pose.x_m - b.pose.x_m, a.pose.y_m - b.pose.y_m);
      if (baseline < pairing.min_baseline_m || baseline > pairing.max_baseline_m) continue;
      const PairGate gate =
          params.use_gate ? triangulationGate(a.pose, a.bands, b.pose, b.bands, params.triangulation) : PairGate{};
      const MatchResult& m = matcher.match(a.bands, b.bands, gate);
      ++map.pairs;
      found.clear();
      triangulatePairs(a.pose, a.bands, b.pose, b.bands, m.pairs, params.triangulation, params.use_edges, found);
      for (const Landmark& l : found) {
        if (std::fabs(l.x_m) <= pairing.keep_out_half_length_m && std::fabs(l.y_m) <= pairing.keep_out_half_width_m)
          continue;
        map.sightings.push_back(l);
        map.sighting_poses.push_back({a.pose, b.pose});
        map.sighting_players.push_back({a.player, b.player});
        map.sighting_views.push_back({a.view, b.view});
      }
    }
  }
  // As the landmarks eval's ring map (eval_map.cpp, splitMaps): fuse everything, keep the
  // landmarks enough pairs saw.
  MapParams fuse_all = params.map;
  fuse_all.min_support = 1;
  for (const Landmark& l : fuseLandmarks(map.sightings, fuse_all))
    if (l.support >= params.map.min_support) map.landmarks.push_back(l);
  map.distance_m = ringDistances(map.landmarks, ring_bins, ring_resolution_deg, params.ring_distance);
  return map;
}

double radialError(const RangeFn& range, const Pose2& p, const Landmark& l) {
  const double b = std::atan2(l.y_m - p.y_m, l.x_m - p.x_m) * kDegPerRad;
  const double r = std::hypot(l.x_m - p.x_m, l.y_m - p.y_m);
  double best = INFINITY;
  for (const double d : {-0.3, 0.0, 0.3}) {
    const double t = range(p.x_m, p.y_m, b + d);
    if (std::isfinite(t)) best = std::min(best, std::fabs(t - r));
  }
  return best;
}

}  // namespace natlm::landmarks
