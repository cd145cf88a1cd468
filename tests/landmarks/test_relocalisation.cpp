// Relocalisation from known landmarks: line intersections with a heading, circle intersections
// without, and the clustering of candidates with outliers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "natlm/core/angles.hpp"
#include "natlm/landmarks/relocalisation.hpp"

namespace natlm::landmarks {
namespace {

Landmark centreLandmark(double x, double y, float colour_y) {
  Landmark l;
  l.x_m = x;
  l.y_m = y;
  l.y = l.y2 = colour_y;
  l.u = l.u2 = l.v = l.v2 = 128.0f;
  return l;
}

// Relative bearings of every landmark from a pose, as the robot's observations.
std::vector<Observation> observe(const std::vector<Landmark>& map, double x, double y, double heading) {
  std::vector<Observation> obs;
  for (const Landmark& l : map) {
    Observation o;
    o.bearing_deg = wrap180(std::atan2(l.y_m - y, l.x_m - x) * kDegPerRad - heading);
    o.y = o.y2 = l.y;
    o.u = o.u2 = o.v = o.v2 = 128.0f;
    obs.push_back(o);
  }
  return obs;
}

const std::vector<Landmark> kMap{centreLandmark(6.0, 4.0, 40.0f), centreLandmark(6.0, -3.0, 90.0f),
                                 centreLandmark(-6.0, 3.5, 140.0f), centreLandmark(2.0, 5.0, 190.0f),
                                 centreLandmark(-2.0, -5.0, 240.0f)};

TEST(Relocalisation, WithHeadingFindsThePose) {
  const auto obs = observe(kMap, 1.0, -0.5, 30.0);
  const RelocParams p;
  const RelocResult r = relocaliseWithHeading(obs, kMap, {{30.0, 1.0}}, p);
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_NEAR(r.clusters[0].x_m, 1.0, 1e-6);
  EXPECT_NEAR(r.clusters[0].y_m, -0.5, 1e-6);
  EXPECT_NEAR(r.clusters[0].heading_deg, 30.0, 1e-9);
  EXPECT_TRUE(r.dominant);
  // Colours are unique: every pair of observations with a wide enough angle gives the same point.
  EXPECT_EQ(r.clusters[0].votes, r.raw_candidates);
}

TEST(Relocalisation, WrongHeadingHypothesisLosesToTheRightOne) {
  const auto obs = observe(kMap, -2.0, 1.0, 200.0);
  RelocParams p;
  // Two modes, as a symmetric field gives: the true one and the one 180 deg away.
  const RelocResult r = relocaliseWithHeading(obs, kMap, {{20.0, 0.5}, {200.0, 0.5}}, p);
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_NEAR(r.clusters[0].x_m, -2.0, 1e-6);
  EXPECT_NEAR(r.clusters[0].y_m, 1.0, 1e-6);
  EXPECT_NEAR(r.clusters[0].heading_deg, 200.0, 1e-9);
}

TEST(Relocalisation, WithoutHeadingIntersectsCircles) {
  const auto obs = observe(kMap, 1.5, 0.5, 75.0);
  const RelocResult r = relocaliseWithoutHeading(obs, kMap, RelocParams{});
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_NEAR(r.clusters[0].x_m, 1.5, 1e-6);
  EXPECT_NEAR(r.clusters[0].y_m, 0.5, 1e-6);
  EXPECT_NEAR(r.clusters[0].heading_deg, 75.0, 1e-6);
  EXPECT_TRUE(r.dominant);
}

TEST(Relocalisation, NoAssociationNoCandidates) {
  auto obs = observe(kMap, 0.0, 0.0, 0.0);
  for (Observation& o : obs) o.y = o.y2 = 0.0f;  // colours no landmark has... except 40 - 0 = 40 > 30
  const RelocResult r = relocaliseWithHeading(obs, kMap, {{0.0, 1.0}}, RelocParams{});
  EXPECT_EQ(r.raw_candidates, 0);
  EXPECT_TRUE(r.clusters.empty());
  EXPECT_FALSE(r.dominant);
}

TEST(Clustering, DominantClusterDespiteOutliers) {
  std::vector<PoseCandidate> raw;
  // 20 candidates within 5 cm of (1, 1), 5 near (-2, 2), 10 scattered outliers.
  for (int i = 0; i < 20; ++i) raw.push_back({1.0 + 0.05 * std::cos(i), 1.0 + 0.05 * std::sin(i), 90.0, 1.0, 1});
  for (int i = 0; i < 5; ++i) raw.push_back({-2.0 + 0.02 * i, 2.0, 90.0, 1.0, 1});
  for (int i = 0; i < 10; ++i) raw.push_back({-4.0 + 0.8 * i, -2.5 + 0.5 * (i % 3), 90.0, 1.0, 1});
  const RelocResult r = clusterCandidates(raw, RelocParams{});
  ASSERT_GE(r.clusters.size(), 2u);
  EXPECT_EQ(r.raw_candidates, 35);
  EXPECT_EQ(r.clusters[0].votes, 20);
  EXPECT_NEAR(r.clusters[0].x_m, 1.0, 0.01);
  EXPECT_NEAR(r.clusters[0].y_m, 1.0, 0.01);
  EXPECT_EQ(r.clusters[1].votes, 5);
  EXPECT_NEAR(r.clusters[1].x_m, -1.96, 0.01);
  EXPECT_TRUE(r.dominant);
  double total = 0.0;
  for (const auto& c : r.clusters) total += c.weight;
  EXPECT_NEAR(total, 1.0, 1e-12);
}

TEST(Clustering, TwoEqualClustersAreNotDominant) {
  std::vector<PoseCandidate> raw;
  for (int i = 0; i < 6; ++i) raw.push_back({1.0 + 0.01 * i, 1.0, 0.0, 1.0, 1});
  for (int i = 0; i < 6; ++i) raw.push_back({-1.0 + 0.01 * i, -1.0, 0.0, 1.0, 1});
  const RelocResult r = clusterCandidates(raw, RelocParams{});
  ASSERT_EQ(r.clusters.size(), 2u);
  EXPECT_NEAR(r.clusters[0].weight, 0.5, 1e-12);
  EXPECT_FALSE(r.dominant);
}

TEST(Clustering, HeadingSeparatesClustersAtOnePosition) {
  std::vector<PoseCandidate> raw;
  for (int i = 0; i < 4; ++i) raw.push_back({0.0, 0.0, 10.0, 1.0, 1});
  for (int i = 0; i < 3; ++i) raw.push_back({0.0, 0.0, 190.0, 1.0, 1});
  const RelocResult r = clusterCandidates(raw, RelocParams{});
  ASSERT_EQ(r.clusters.size(), 2u);
  EXPECT_EQ(r.clusters[0].votes, 4);
  EXPECT_NEAR(r.clusters[0].heading_deg, 10.0, 1e-9);
}

}  // namespace
}  // namespace natlm::landmarks
