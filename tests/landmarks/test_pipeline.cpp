// End to end on a flat synthetic world generated here: two robots at known poses see the same
// wall, bands are matched and triangulated; a third robot relocalises from the landmarks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/edit_distance.hpp"
#include "natlm/landmarks/relocalisation.hpp"
#include "natlm/landmarks/synthetic_world.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {
namespace {

// Radial error of a landmark: how far it lies from where the observing ray meets the world
// (the smallest over +-0.3 deg, since a ray at an edge may graze either side).
double radialError(const FlatWorld& w, const Pose2& p, const Landmark& l) {
  const double b = std::atan2(l.y_m - p.y_m, l.x_m - p.x_m) * kDegPerRad;
  const double r = std::hypot(l.x_m - p.x_m, l.y_m - p.y_m);
  double best = 1e9;
  for (double d : {-0.3, 0.0, 0.3}) best = std::min(best, std::fabs(w.cast(p.x_m, p.y_m, b + d) - r));
  return best;
}

TEST(Pipeline, TwoRobotsTriangulateTheWall) {
  FlatWorld world = randomFlatWorld(3, 6.5, 5.0, 0);
  FlatCamera cam;
  cam.noise_sigma = 2.0;
  std::uint64_t rng = 99;
  const Pose2 a{-1.0, -1.0, 90.0}, b{1.5, -1.0, 95.0};
  HorizonScan sa, sb;
  renderFlatScan(world, cam, a, rng, sa);
  renderFlatScan(world, cam, b, rng, sb);
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> ba, bb;
  ex.extract(sa, ba);
  ex.extract(sb, bb);
  ASSERT_GE(ba.size(), 3u);
  TriangulationParams tp;
  BandMatcher matcher(MatchParams{});
  const MatchResult& m = matcher.match(ba, bb, triangulationGate(a, ba, b, bb, tp));
  ASSERT_GE(m.pairs.size(), 3u);
  std::vector<Landmark> lms;
  triangulatePairs(a, ba, b, bb, m.pairs, tp, true, lms);
  ASSERT_GE(lms.size(), 5u);
  std::vector<double> err;
  for (const Landmark& l : lms) err.push_back(std::max(radialError(world, a, l), radialError(world, b, l)));
  std::sort(err.begin(), err.end());
  EXPECT_LT(err[err.size() / 2], 0.15);
}

TEST(Pipeline, RelocalisesFromTriangulatedLandmarks) {
  FlatWorld world = randomFlatWorld(5, 6.5, 5.0, 0);
  FlatCamera cam;
  cam.noise_sigma = 2.0;
  std::uint64_t rng = 7;
  BandExtractor ex(BandParams{});
  TriangulationParams tp;
  BandMatcher matcher(MatchParams{});
  std::vector<Landmark> map;
  // Map the room: two robots 2.5 m apart look at it in eight directions.
  for (int k = 0; k < 8; ++k) {
    const Pose2 a{-1.25, 0.0, 45.0 * k}, b{1.25, 0.0, 45.0 * k};
    HorizonScan sa, sb;
    std::vector<ColourBand> ba, bb;
    renderFlatScan(world, cam, a, rng, sa);
    renderFlatScan(world, cam, b, rng, sb);
    ex.extract(sa, ba);
    ex.extract(sb, bb);
    const MatchResult& m = matcher.match(ba, bb, triangulationGate(a, ba, b, bb, tp));
    triangulatePairs(a, ba, b, bb, m.pairs, tp, true, map);
  }
  ASSERT_GE(map.size(), 20u);
  const Pose2 lost{2.0, 1.5, 60.0};
  HorizonScan s;
  std::vector<ColourBand> bands;
  renderFlatScan(world, cam, lost, rng, s);
  ex.extract(s, bands);
  std::vector<Observation> obs;
  observationsFromBands(bands, true, obs);
  const RelocResult r = relocaliseWithHeading(obs, map, {{60.0, 1.0}}, RelocParams{});
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_LT(std::hypot(r.clusters[0].x_m - lost.x_m, r.clusters[0].y_m - lost.y_m), 0.3);
}

}  // namespace
}  // namespace natlm::landmarks
