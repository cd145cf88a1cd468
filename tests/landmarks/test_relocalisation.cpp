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

// Hypothesise and verify: a cluster with many votes that explains two observations loses to a
// cluster with three votes near the pose that explains all of them, once both are refined.
TEST(Relocalisation, VerificationPrefersThePoseThatExplainsAllObservations) {
  const auto obs = observe(kMap, 1.0, -0.5, 30.0);
  RelocResult r;
  r.clusters.push_back({-3.0, 2.0, 30.0, 0.9, 100, 0, 0.0});   // dense but wrong
  r.clusters.push_back({1.15, -0.4, 30.0, 0.1, 3, 0, 0.0});    // 0.18 m off
  RelocParams p;
  p.colour_threshold = 200.0;  // every landmark is a candidate for every observation
  refineClusters(obs, kMap, p, r, true);
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_NEAR(r.clusters[0].x_m, 1.0, 1e-4);
  EXPECT_NEAR(r.clusters[0].y_m, -0.5, 1e-4);
  EXPECT_EQ(r.clusters[0].inliers, 5);
  EXPECT_TRUE(r.dominant);
}

// A heading hypothesis 4 deg off: every candidate is displaced alike; the heading sweep and the
// joint fit of x, y and heading recover the pose (the prior only pulls by (sigma / 3 deg)^2).
TEST(Relocalisation, HeadingErrorIsUndoneByTheRefinement) {
  const auto obs = observe(kMap, -1.0, 1.5, 120.0);
  RelocParams p;
  p.heading_sigma_deg = 3.0;
  const RelocResult r = relocaliseWithHeading(obs, kMap, {{124.0, 1.0}}, p);
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_NEAR(r.clusters[0].x_m, -1.0, 0.01);
  EXPECT_NEAR(r.clusters[0].y_m, 1.5, 0.01);
  EXPECT_NEAR(r.clusters[0].heading_deg, 120.0, 0.1);
}

// An observation of nothing in the map, and one with a bearing 2 deg off (a wrong association
// within the first gate), do not move the verified pose: the fit is reweighted robustly.
TEST(Relocalisation, OutlierObservationsDoNotMoveThePose) {
  auto obs = observe(kMap, 0.5, 0.5, -45.0);
  obs[1].bearing_deg += 2.0;
  Observation stray = obs[0];
  stray.bearing_deg += 17.0;
  obs.push_back(stray);
  RelocParams p;
  const RelocResult r = relocaliseWithHeading(obs, kMap, {{-45.0, 1.0}}, p);
  ASSERT_FALSE(r.clusters.empty());
  EXPECT_NEAR(r.clusters[0].x_m, 0.5, 1e-3);
  EXPECT_NEAR(r.clusters[0].y_m, 0.5, 1e-3);
  EXPECT_EQ(r.clusters[0].inliers, 4);  // all but the shifted one; the stray explains nothing
}

// Negative evidence: of two poses that explain the same observations, the one that predicts an
// extra landmark in view which nobody saw scores one miss_penalty less.
TEST(Relocalisation, UnseenPredictedLandmarkCostsTheMissPenalty) {
  std::vector<Landmark> map = kMap;
  const auto obs = observe(map, 1.0, -0.5, 30.0);
  RelocParams p;
  p.miss_range_m = 100.0;
  p.miss_penalty = 0.0;
  RelocResult a;
  a.clusters.push_back({1.0, -0.5, 30.0, 1.0, 1, 0, 0.0});
  refineClusters(obs, map, p, a, true);
  // A landmark of an unseen colour between two seen bearings, straight ahead of the pose.
  Landmark extra = centreLandmark(1.0 + 3.0 * std::cos(30.0 * kRadPerDeg), -0.5 + 3.0 * std::sin(30.0 * kRadPerDeg), 250.0f);
  map.push_back(extra);
  p.miss_penalty = 0.25;
  RelocResult b;
  b.clusters.push_back({1.0, -0.5, 30.0, 1.0, 1, 0, 0.0});
  refineClusters(obs, map, p, b, true);
  ASSERT_EQ(a.clusters.size(), 1u);
  ASSERT_EQ(b.clusters.size(), 1u);
  EXPECT_NEAR(a.clusters[0].score, 5.0, 1e-6);  // five exact observations, equal colours
  EXPECT_NEAR(b.clusters[0].score, 5.0 - 0.25, 1e-6);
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
