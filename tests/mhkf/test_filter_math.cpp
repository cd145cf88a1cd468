// Filter maths on hand-computed cases: one EKF step against the closed-form Kalman update, heading
// wrap-around, moment-matching merge, covariance repair, the centre-heading model.
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/feature_model.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {
namespace {

MhkfParams plainParams() {
  MhkfParams p;
  p.range_sigma_per_m = 0.0;  // R exactly the stated sigmas
  p.min_range_sigma_m = 0.001;
  p.min_bearing_sigma_deg = 0.01;
  return p;
}

TEST(FilterMath, SingleFeatureUpdateMatchesClosedFormKalmanStep) {
  // State (-2, 0, 0), P = diag(0.04, 0.09, 0.01); the centre circle (unique) at (0, 0) measured at
  // range 2.1 m, bearing 0.05 rad; R = diag(0.1^2, 0.05^2).
  // Prediction (2, 0); H = [[-1, 0, 0], [0, -0.5, -1]]; S = diag(0.05, 0.035);
  // K = [[-0.8, 0], [0, -9/7], [0, -2/7]]; nu = (0.1, 0.05):
  // mu' = (-2.08, -0.45/7, -0.1/7); P'xx = 0.008, P'yy = 0.09 - 0.405/7, P'tt = 0.05/7, P'yt = -0.09/7.
  const MhkfParams params = plainParams();
  Mhkf f(params);
  f.reset({-2.0, 0.0, 0.0}, Eigen::Vector3d(0.04, 0.09, 0.01).asDiagonal());
  const FieldFeature obs{FeatureKind::kCentreCircle, 2.1, 0.05 * kDegPerRad, 0.1, 0.05 * kDegPerRad};
  const Status st = f.updateFeatures(std::span(&obs, 1));
  EXPECT_TRUE(st.ok());
  ASSERT_EQ(f.size(), 1);
  const Hypothesis& h = f.best();
  EXPECT_NEAR(h.mean.x(), -2.08, 1e-9);
  EXPECT_NEAR(h.mean.y(), -0.45 / 7.0, 1e-9);
  EXPECT_NEAR(h.mean.z(), -0.1 / 7.0, 1e-9);
  EXPECT_NEAR(h.cov(0, 0), 0.008, 1e-9);
  EXPECT_NEAR(h.cov(1, 1), 0.09 - 0.405 / 7.0, 1e-9);
  EXPECT_NEAR(h.cov(2, 2), 0.05 / 7.0, 1e-9);
  EXPECT_NEAR(h.cov(1, 2), -0.09 / 7.0, 1e-9);
  EXPECT_NEAR(h.cov(0, 1), 0.0, 1e-12);
  // The association's likelihood: exp(-d2/2) / (2 pi sqrt(det S)), d2 = 0.01/0.05 + 0.0025/0.035.
  const FeatureModel model(params, obs);
  Association a;
  ASSERT_TRUE(model.evaluate({-2.0, 0.0, 0.0}, Eigen::Vector3d(0.04, 0.09, 0.01).asDiagonal(), 0, a));
  const double d2 = 0.2 + 0.0025 / 0.035;
  EXPECT_NEAR(a.d2, d2, 1e-12);
  EXPECT_NEAR(a.likelihood, std::exp(-0.5 * d2) / (2.0 * std::numbers::pi * std::sqrt(0.05 * 0.035)), 1e-9);
}

TEST(FilterMath, PredictionMovesInRobotFrameAndGrowsWithMotion) {
  MhkfParams p = plainParams();
  p.process_xy_sigma_m_per_sqrt_s = 0.0;
  p.process_theta_sigma_deg_per_sqrt_s = 0.0;
  Mhkf f(p);
  const Eigen::Matrix3d p0 = Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal();
  f.reset({1.0, 2.0, std::numbers::pi / 2.0}, p0);
  f.predict({0.0, 0.0, 0.0}, 0);
  // Facing +y: 0.5 m forward and 0.1 m left go to (-0.1, +0.5) in the field frame.
  f.predict({0.5, 0.1, 10.0}, 100000);
  const Hypothesis& h = f.best();
  EXPECT_NEAR(h.mean.x(), 0.9, 1e-9);
  EXPECT_NEAR(h.mean.y(), 2.5, 1e-9);
  EXPECT_NEAR(h.headingDeg(), 100.0, 1e-9);
  // F = [[1, 0, -0.5], [0, 1, -0.1], [0, 0, 1]] (theta = 90 deg); Q: sigma_xy = 0.1 * |d|,
  // sigma_theta = 0.1 * 10 deg + 0.05 * |d| rad, |d| = sqrt(0.26).
  const double d = std::sqrt(0.26);
  const double q_xy = std::pow(0.1 * d, 2), q_t = std::pow(0.1 * 10.0 * kRadPerDeg + 0.05 * d, 2);
  EXPECT_NEAR(h.cov(0, 0), 0.01 + 0.25 * 0.001 + q_xy, 1e-12);
  EXPECT_NEAR(h.cov(1, 1), 0.01 + 0.01 * 0.001 + q_xy, 1e-12);
  EXPECT_NEAR(h.cov(0, 1), 0.05 * 0.001, 1e-12);
  EXPECT_NEAR(h.cov(2, 2), 0.001 + q_t, 1e-12);
  EXPECT_NEAR(h.cov(0, 2), -0.5 * 0.001, 1e-12);
}

TEST(FilterMath, HeadingWrapsAroundInPredictionAndUpdate) {
  Mhkf f(plainParams());
  f.reset({1.0, 0.0, 179.0 * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  f.predict({0.0, 0.0, 0.0}, 0);
  f.predict({0.0, 0.0, 3.0}, 100000);
  EXPECT_NEAR(f.best().headingDeg(), 182.0, 1e-9);
  // At (1, 0) facing 182 deg the centre circle lies at bearing -2 deg. Measured as 358.5 deg (= -1.5):
  // the innovation is +0.5 deg, so theta moves down by a fraction of a degree, not by ~360.
  const FieldFeature obs{FeatureKind::kCentreCircle, 1.0, 358.5, 0.05, 1.0};
  f.updateFeatures(std::span(&obs, 1));
  const double th = f.best().headingDeg();
  EXPECT_GT(th, 180.0);
  EXPECT_LT(th, 182.0);
}

TEST(FilterMath, MergeOfTwoIdenticalHypothesesKeepsMeanAndCovariance) {
  Mhkf f(plainParams());
  const Eigen::Matrix3d p = Eigen::Vector3d(0.04, 0.02, 0.01).asDiagonal();
  const Hypothesis a{0.5, {1.0, -1.0, 0.5}, p, 0};
  const std::array<Hypothesis, 2> two{a, a};
  f.setHypotheses(two);
  ASSERT_EQ(f.size(), 1);
  EXPECT_NEAR(f.best().weight, 1.0, 1e-12);
  EXPECT_TRUE(f.best().mean.isApprox(a.mean, 1e-12));
  EXPECT_TRUE(f.best().cov.isApprox(p, 1e-12));
  EXPECT_EQ(f.diagnostics().merges, 1u);
}

TEST(FilterMath, MergeAcrossTheWrapIsMomentMatched) {
  // Weights 0.75 / 0.25 at headings +1 and -1 deg (359): mean +0.5 deg, not 180; the spread adds
  // w_a w_b d^2 = 0.1875 * (2 deg)^2 to the heading variance.
  Mhkf f(plainParams());
  const Eigen::Matrix3d p = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  const std::array<Hypothesis, 2> two{Hypothesis{0.75, {0.0, 0.0, 1.0 * kRadPerDeg}, p, 0},
                                      Hypothesis{0.25, {0.0, 0.0, 359.0 * kRadPerDeg}, p, 0}};
  f.setHypotheses(two);
  ASSERT_EQ(f.size(), 1);
  EXPECT_NEAR(f.best().headingDeg(), 0.5, 1e-9);
  EXPECT_NEAR(f.best().cov(2, 2), 0.01 + 0.1875 * std::pow(2.0 * kRadPerDeg, 2), 1e-12);
}

TEST(FilterMath, DistantHypothesesAreNotMerged) {
  Mhkf f(plainParams());
  const Eigen::Matrix3d p = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  const std::array<Hypothesis, 2> twins{Hypothesis{0.5, {2.0, 1.0, 0.3}, p, 0},
                                        Hypothesis{0.5, {-2.0, -1.0, 0.3 + std::numbers::pi}, p, 0}};
  f.setHypotheses(twins);
  EXPECT_EQ(f.size(), 2);
}

TEST(FilterMath, NonPositiveDefiniteCovarianceIsRepairedWithAStatus) {
  Mhkf f(plainParams());
  Eigen::Matrix3d bad;
  bad << 0.01, 0.02, 0.0, 0.02, 0.01, 0.0, 0.0, 0.0, -0.001;  // eigenvalues 0.03, -0.01, -0.001
  const std::array<Hypothesis, 1> one{Hypothesis{1.0, {0.0, 0.0, 0.0}, bad, 0}};
  const Status st = f.setHypotheses(one);
  EXPECT_TRUE(st.has(kRepairedCovariance));
  Eigen::LLT<Eigen::Matrix3d> llt(f.best().cov);
  EXPECT_EQ(llt.info(), Eigen::Success);
  EXPECT_EQ(f.diagnostics().repaired_covariances, 1u);
}

TEST(FilterMath, NonFiniteHypothesisIsDroppedNotFollowed) {
  Mhkf f(plainParams());
  const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() * 0.01;
  const std::array<Hypothesis, 2> two{Hypothesis{0.5, {1.0, 1.0, 0.0}, p, 0},
                                      Hypothesis{0.5, {std::nan(""), 1.0, 0.0}, p, 0}};
  const Status st = f.setHypotheses(two);
  EXPECT_TRUE(st.has(kDroppedHypothesis));
  ASSERT_EQ(f.size(), 1);
  EXPECT_DOUBLE_EQ(f.best().mean.x(), 1.0);
}

TEST(CentreHeading, ConstantRoomHandComputed) {
  // Room radius 5 m, robot at (3, 0) facing +y: the ray meets the circle at (3, 4), bearing 53.13 deg.
  const SurroundDistance s = SurroundDistance::constant(5.0);
  EXPECT_NEAR(s.centreHeadingDeg(3.0, 0.0, std::numbers::pi / 2.0), std::atan2(4.0, 3.0) * kDegPerRad, 1e-9);
  // At the centre the centre-heading is the heading itself.
  EXPECT_NEAR(s.centreHeadingDeg(0.0, 0.0, 1.0), 1.0 * kDegPerRad, 1e-9);
  // The mirrored twin (-x, -y, theta + 180) predicts the centre-heading + 180.
  const double c = s.centreHeadingDeg(2.0, 1.0, 0.4), tw = s.centreHeadingDeg(-2.0, -1.0, 0.4 + std::numbers::pi);
  EXPECT_NEAR(angularDistance(c + 180.0, tw), 0.0, 1e-9);
}

TEST(CentreHeading, TableOfDistancesEqualToConstantAgrees) {
  const SurroundDistance c = SurroundDistance::constant(6.0);
  const SurroundDistance t = SurroundDistance::table(std::vector<double>(72, 6.0));
  for (double th = 0.0; th < 6.2; th += 0.7) EXPECT_NEAR(c.centreHeadingDeg(1.5, -2.0, th), t.centreHeadingDeg(1.5, -2.0, th), 1e-9);
  // A square-ish outline: distance 4 m towards +x, 8 m elsewhere; from (1, 0) facing +x it meets at (4, 0).
  std::vector<double> d(36, 8.0);
  d[0] = 4.0;
  d[1] = 4.0;
  d[35] = 4.0;
  const SurroundDistance sq = SurroundDistance::table(d);
  EXPECT_NEAR(sq.distanceAt(5.0), 4.0, 1e-12);
  EXPECT_NEAR(sq.distanceAt(15.0), 6.0, 1e-12);  // halfway between bins 1 (4 m) and 2 (8 m)
  EXPECT_NEAR(sq.centreHeadingDeg(1.0, 0.0, 0.0), 0.0, 1e-9);
}

TEST(CentreHeading, JacobianMatchesTheAnalyticOneAtTheCentre) {
  // At the origin facing theta with a room of radius R: c = theta exactly, and moving sideways by dy
  // shifts the hit point's bearing by dy / R (radians): dc/dy = cos(theta) / R * 180/pi.
  MhkfParams p;
  p.surround = SurroundDistance::constant(8.0);
  const Mhkf f(p);
  const Eigen::RowVector3d j = f.centreHeadingJacobian({0.0, 0.0, 0.0});
  EXPECT_NEAR(j(0), 0.0, 1e-2);
  EXPECT_NEAR(j(1), kDegPerRad / 8.0, 1e-2);
  EXPECT_NEAR(j(2), kDegPerRad, 1e-2);
}

}  // namespace
}  // namespace natlm::mhkf
