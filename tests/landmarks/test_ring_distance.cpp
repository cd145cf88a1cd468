// Distances of ring bins from triangulated landmarks, the warped ring and the centre-heading.
#include <gtest/gtest.h>

#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/landmarks/ring_distance.hpp"

namespace natlm::landmarks {
namespace {

Landmark at(double bearing_deg, double range_m, double sigma_m = 0.05) {
  Landmark l;
  l.x_m = range_m * std::cos(bearing_deg * kRadPerDeg);
  l.y_m = range_m * std::sin(bearing_deg * kRadPerDeg);
  l.cov = {sigma_m * sigma_m, 0.0, sigma_m * sigma_m};
  return l;
}

TEST(RingDistance, InterpolatesBetweenLandmarksAndLeavesGapsUnknown) {
  RingDistanceParams p;
  p.max_gap_deg = 20.0;
  const auto d = ringDistances({at(0.0, 5.0), at(10.0, 6.0), at(180.0, 4.0)}, 360, 1.0, p);
  ASSERT_EQ(d.size(), 360u);
  EXPECT_NEAR(d[0], 5.0f, 1e-5f);
  EXPECT_NEAR(d[5], 5.5f, 1e-5f);
  EXPECT_NEAR(d[10], 6.0f, 1e-5f);
  // 10 -> 180 is too wide a gap: held for half the allowed gap (10 deg), then unknown (0).
  EXPECT_NEAR(d[20], 6.0f, 1e-5f);
  EXPECT_EQ(d[21], 0.0f);
  EXPECT_EQ(d[100], 0.0f);
  EXPECT_NEAR(d[171], 4.0f, 1e-5f);
  EXPECT_NEAR(d[180], 4.0f, 1e-5f);
  EXPECT_NEAR(d[350], 5.0f, 1e-5f);  // wraps: 180 -> 360 (0) too wide, held 10 deg before 0
  EXPECT_EQ(d[349], 0.0f);
}

TEST(RingDistance, CombinesLandmarksInOneBinByVariance) {
  const RingDistanceParams p;
  // Same bin (bearing 90): 5 m with sigma 0.1 and 6 m with sigma 0.2 -> (5/0.01 + 6/0.04)/(1/0.01 + 1/0.04) = 5.2.
  const auto d = ringDistances({at(90.0, 5.0, 0.1), at(90.0, 6.0, 0.2)}, 360, 1.0, p);
  EXPECT_NEAR(d[90], 5.2f, 1e-4f);
}

TEST(RingDistance, IgnoresNearAndUncertainLandmarks) {
  const RingDistanceParams p;  // min 1 m, max sigma 0.5 m
  const auto d = ringDistances({at(90.0, 0.5), at(45.0, 5.0, 2.0)}, 360, 1.0, p);
  for (float v : d) EXPECT_EQ(v, 0.0f);
}

TEST(WarpRing, BearingsFromAnotherPosition) {
  std::vector<float> d(360, 5.0f);
  d[200] = 0.0f;  // unknown: treated as infinitely far
  const auto w0 = warpRingBearing(d, 1.0, 0.0, 0.0);
  EXPECT_NEAR(w0[90], 90.0f, 1e-4f);
  const auto w = warpRingBearing(d, 1.0, 1.0, 0.0);
  // Bin 90 sees (0, 5) from the centre; from (1, 0) it lies at atan2(5, -1) = 101.31 deg.
  EXPECT_NEAR(w[90], static_cast<float>(std::atan2(5.0, -1.0) * kDegPerRad), 1e-4f);
  EXPECT_NEAR(w[0], 0.0f, 1e-4f);
  EXPECT_NEAR(w[200], 200.0f, 1e-4f);
}

TEST(CentreHeading, InvertsTheWarp) {
  std::vector<float> d(360, 5.0f);
  const double h = std::atan2(5.0, -1.0) * kDegPerRad;
  EXPECT_NEAR(centreHeadingFromPose(d, 1.0, 1.0, 0.0, h), 90.0, 1e-3);
  // At the centre the centre-heading is the heading.
  EXPECT_NEAR(centreHeadingFromPose(d, 1.0, 0.0, 0.0, 123.4), 123.4, 1e-3);
  // No distances and no fallback: infinitely far, the heading itself.
  std::vector<float> unknown(360, 0.0f);
  EXPECT_NEAR(centreHeadingFromPose(unknown, 1.0, 2.0, 1.0, 77.0), 77.0, 1.0);
  // Fallback distance of 5 m behaves like the known ring.
  EXPECT_NEAR(centreHeadingFromPose(unknown, 1.0, 1.0, 0.0, h, 5.0), 90.0, 1e-3);
}

}  // namespace
}  // namespace natlm::landmarks
