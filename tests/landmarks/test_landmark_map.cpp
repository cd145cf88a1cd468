// Fusing repeated sightings of landmarks into a map.
#include <gtest/gtest.h>

#include "natlm/landmarks/landmark_map.hpp"

namespace natlm::landmarks {
namespace {

Landmark lm(double x, double y, double var, FeatureKind kind = FeatureKind::kCentre, float colour = 100.0f) {
  Landmark l;
  l.x_m = x;
  l.y_m = y;
  l.cov = {var, 0.0, var};
  l.kind = kind;
  l.y = colour;
  l.u = l.v = 128.0f;
  return l;
}

TEST(LandmarkMap, FusesCloseSightingsByInverseVariance) {
  MapParams p;  // 0.2 m, colour 30, min support 1
  // (1, 0) with variance 0.01 and (1.1, 0) with 0.03: weights 3 : 1 -> x = 1.025; variance 0.0075.
  const auto m = fuseLandmarks({lm(1.0, 0.0, 0.01), lm(1.1, 0.0, 0.03), lm(3.0, 0.0, 0.01)}, p);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].x_m, 1.025, 1e-12);
  EXPECT_EQ(m[0].support, 2);
  EXPECT_NEAR(m[0].cov[0], 0.0075, 1e-12);
  EXPECT_EQ(m[1].support, 1);
  p.min_support = 2;
  EXPECT_EQ(fuseLandmarks({lm(1.0, 0.0, 0.01), lm(1.1, 0.0, 0.03), lm(3.0, 0.0, 0.01)}, p).size(), 1u);
}

TEST(LandmarkMap, KindAndColourKeepLandmarksApart) {
  const MapParams p;
  EXPECT_EQ(fuseLandmarks({lm(1.0, 0.0, 0.01), lm(1.05, 0.0, 0.01, FeatureKind::kLeftEdge)}, p).size(), 2u);
  EXPECT_EQ(fuseLandmarks({lm(1.0, 0.0, 0.01), lm(1.05, 0.0, 0.01, FeatureKind::kCentre, 150.0f)}, p).size(), 2u);
  EXPECT_EQ(fuseLandmarks({lm(1.0, 0.0, 0.01), lm(1.5, 0.0, 0.01)}, p).size(), 2u);
}

}  // namespace
}  // namespace natlm::landmarks
