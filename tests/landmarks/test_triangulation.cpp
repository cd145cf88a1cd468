// Triangulation of a known point from known poses, its covariance, and the rejected cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {
namespace {

TEST(Triangulation, KnownPointFromTwoPoses) {
  TriangulationParams p;
  p.bearing_sigma_deg = 1.0;
  // From (0,0) at 45 deg and from (2,0) at 135 deg the rays meet at (1,1), at right angles.
  const auto t = triangulateBearings(0.0, 0.0, 45.0, 2.0, 0.0, 135.0, p);
  ASSERT_EQ(t.status, TriangulationStatus::kOk);
  EXPECT_NEAR(t.x_m, 1.0, 1e-12);
  EXPECT_NEAR(t.y_m, 1.0, 1e-12);
  EXPECT_NEAR(t.range_a_m, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(t.range_b_m, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(t.intersection_angle_deg, 90.0, 1e-9);
  // J1 = r_a / (d_a x d_b) d_b = (-1, 1), J2 = -r_b / (d_a x d_b) d_a = (-1, -1): cov = s^2 [[2, 0], [0, 2]].
  const double s2 = std::pow(std::numbers::pi / 180.0, 2);
  EXPECT_NEAR(t.cov[0], 2.0 * s2, 1e-12);
  EXPECT_NEAR(t.cov[1], 0.0, 1e-12);
  EXPECT_NEAR(t.cov[2], 2.0 * s2, 1e-12);
}

TEST(Triangulation, NarrowAngleIsUncertainAlongTheRays) {
  TriangulationParams p;
  p.bearing_sigma_deg = 0.5;
  p.max_sigma_m = 100.0;
  // Landmark at (0, 6) seen from (-0.5, 0) and (0.5, 0): a 9.5 deg intersection angle.
  const double ba = std::atan2(6.0, 0.5) * 180.0 / std::numbers::pi, bb = std::atan2(6.0, -0.5) * 180.0 / std::numbers::pi;
  const auto t = triangulateBearings(-0.5, 0.0, ba, 0.5, 0.0, bb, p);
  ASSERT_EQ(t.status, TriangulationStatus::kOk);
  EXPECT_NEAR(t.x_m, 0.0, 1e-9);
  EXPECT_NEAR(t.y_m, 6.0, 1e-9);
  EXPECT_GT(t.cov[2], 20.0 * t.cov[0]);  // depth (y) much worse than lateral (x)
  p.max_sigma_m = 0.1;
  EXPECT_EQ(triangulateBearings(-0.5, 0.0, ba, 0.5, 0.0, bb, p).status, TriangulationStatus::kTooUncertain);
}

TEST(Triangulation, CollinearRaysAreRejected) {
  const TriangulationParams p;
  // Both robots on the x axis looking along it: parallel (same direction) and opposed rays.
  EXPECT_EQ(triangulateBearings(0.0, 0.0, 0.0, 2.0, 0.0, 0.0, p).status, TriangulationStatus::kParallel);
  EXPECT_EQ(triangulateBearings(0.0, 0.0, 0.0, 2.0, 0.0, 180.0, p).status, TriangulationStatus::kParallel);
  // 4 deg apart is below the 5 deg minimum.
  EXPECT_EQ(triangulateBearings(0.0, 0.0, 90.0, 2.0, 0.0, 94.0, p).status, TriangulationStatus::kParallel);
}

TEST(Triangulation, BehindAndTooFarAreRejected) {
  TriangulationParams p;
  // Lines meet at (1, 1) but the ray from (2, 0) points away from it (315 deg).
  EXPECT_EQ(triangulateBearings(0.0, 0.0, 45.0, 2.0, 0.0, 315.0, p).status, TriangulationStatus::kBehind);
  p.max_range_m = 1.0;
  EXPECT_EQ(triangulateBearings(0.0, 0.0, 45.0, 2.0, 0.0, 135.0, p).status, TriangulationStatus::kTooFar);
}

ColourBand closedBand(float left_deg, float right_deg) {
  ColourBand b;
  b.bearing_left_deg = left_deg;
  b.bearing_right_deg = right_deg;
  b.first_col = 10;
  b.last_col = 20;
  return b;
}

TEST(Triangulation, PairsGiveCentresAndEdges) {
  // A segment from (-0.5, 4) to (0.5, 4) seen from (-1, 0) and (1, 0), both looking along +y (90 deg).
  auto rel = [](double px, double x, double y) { return static_cast<float>(std::atan2(y, x - px) * 180.0 / std::numbers::pi - 90.0); };
  const Pose2 a{-1.0, 0.0, 90.0}, b{1.0, 0.0, 90.0};
  const std::vector<ColourBand> ba{closedBand(rel(-1.0, -0.5, 4.0), rel(-1.0, 0.5, 4.0))};
  const std::vector<ColourBand> bb{closedBand(rel(1.0, -0.5, 4.0), rel(1.0, 0.5, 4.0))};
  std::vector<Landmark> out;
  TriangulationParams p;
  p.consistent_edges = false;  // a lone band: no neighbours to check the edges against
  ASSERT_EQ(triangulatePairs(a, ba, b, bb, {{0, 0}}, p, true, out), 3);
  EXPECT_EQ(out[1].kind, FeatureKind::kLeftEdge);
  EXPECT_NEAR(out[1].x_m, -0.5, 1e-5);
  EXPECT_NEAR(out[1].y_m, 4.0, 1e-5);
  EXPECT_EQ(out[2].kind, FeatureKind::kRightEdge);
  EXPECT_NEAR(out[2].x_m, 0.5, 1e-5);
  EXPECT_NEAR(out[2].y_m, 4.0, 1e-5);
  // The centre of the bearing interval is not the bearing of the midpoint (perspective): the
  // centre lands near it, not on it.
  EXPECT_EQ(out[0].kind, FeatureKind::kCentre);
  EXPECT_NEAR(out[0].x_m, 0.0, 0.05);
  EXPECT_NEAR(out[0].y_m, 4.0, 0.1);  // 5.9 cm off here: why edges are triangulated too
  // An open (border-cut) band in one view gives no centre; its closed edge still counts.
  std::vector<ColourBand> bb_open = bb;
  bb_open[0].open_right = true;
  out.clear();
  ASSERT_EQ(triangulatePairs(a, ba, b, bb_open, {{0, 0}}, p, true, out), 1);
  EXPECT_EQ(out[0].kind, FeatureKind::kLeftEdge);
  out.clear();
  EXPECT_EQ(triangulatePairs(a, ba, b, bb_open, {{0, 0}}, p, false, out), 0);
}

TEST(Triangulation, ConsistentEdgesNeedMatchedNeighbours) {
  // Three adjacent bands in both views; only bands 0 and 1 are matched. The edge between 0 and 1
  // is the same colour change in both views; the edge 1|2 is not confirmed (band 2 unmatched).
  auto rel = [](double px, double x, double y) { return static_cast<float>(std::atan2(y, x - px) * 180.0 / std::numbers::pi - 90.0); };
  const Pose2 a{-1.0, 0.0, 90.0}, b{1.0, 0.0, 90.0};
  auto bands = [&](double px) {
    std::vector<ColourBand> v(3);
    const double xs[4] = {-1.5, -0.5, 0.5, 1.5};
    for (int k = 0; k < 3; ++k) {
      v[static_cast<std::size_t>(k)] = closedBand(rel(px, xs[k], 4.0), rel(px, xs[k + 1], 4.0));
      v[static_cast<std::size_t>(k)].first_col = 10 * k;
      v[static_cast<std::size_t>(k)].last_col = 10 * k + 9;
    }
    return v;
  };
  const auto ba = bands(-1.0), bb = bands(1.0);
  std::vector<Landmark> out;
  const TriangulationParams p;  // consistent_edges on
  ASSERT_EQ(triangulatePairs(a, ba, b, bb, {{0, 0}, {1, 1}}, p, true, out), 2);
  EXPECT_EQ(out[0].kind, FeatureKind::kRightEdge);  // band 0's right edge = band 1's left edge at x = -0.5
  EXPECT_NEAR(out[0].x_m, -0.5, 1e-5);
  EXPECT_EQ(out[1].kind, FeatureKind::kLeftEdge);
  EXPECT_NEAR(out[1].x_m, -0.5, 1e-5);
  // All three matched: band 1 has two confirmed edges and so a centre too.
  out.clear();
  EXPECT_EQ(triangulatePairs(a, ba, b, bb, {{0, 0}, {1, 1}, {2, 2}}, p, true, out), 5);
  // The report's mode ignores neighbours: the centre of every closed band.
  out.clear();
  EXPECT_EQ(triangulatePairs(a, ba, b, bb, {{0, 0}, {1, 1}}, p, false, out), 2);
}

}  // namespace
}  // namespace natlm::landmarks
