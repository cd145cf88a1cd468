// A ring that knows distances drives the centre-heading model (issues #6 and #7): the table built
// from the ring's bins, the configured model in its unknown bins, the switch, and a filter whose
// prediction (and so its heading update) follows the table rather than the configured constant.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"
#include "natlm/mhkf/params.hpp"
#include "natlm/mhkf/simulated_heading.hpp"

namespace natlm::mhkf {
namespace {

// Robot at (3, 0) facing +y. Surroundings 5 m away: the ray meets them at (3, 4), centre-heading
// atan2(4, 3) = 53.13 deg. The configured room of 8 m: (3, sqrt(64 - 9)), atan2(7.416, 3) = 67.98 deg.
const double kTableDeg = std::atan2(4.0, 3.0) * kDegPerRad;
const double kConstantDeg = std::atan2(std::sqrt(55.0), 3.0) * kDegPerRad;

MhkfParams configured() {
  MhkfParams p;
  p.surround = SurroundDistance::constant(8.0);
  p.use_ring_distances = true;
  return p;
}

TEST(RingDistances, KnownBinsComeFromTheRingUnknownOnesFromTheConfiguredModel) {
  std::vector<float> ring(1440, 5.0f);  // 0.25-degree bins
  for (int k = 400; k < 480; ++k) ring[static_cast<std::size_t>(k)] = 0.0f;  // 100..120 deg unknown
  ring[1000] = std::nanf("");
  int known = -1;
  const SurroundDistance s = SurroundDistance::fromRing(ring, SurroundDistance::constant(8.0), &known);
  EXPECT_EQ(known, 1440 - 80 - 1);
  EXPECT_FALSE(s.isConstant());
  EXPECT_EQ(s.bins(), 1440);
  EXPECT_NEAR(s.distanceAt(45.0), 5.0, 1e-6);
  EXPECT_NEAR(s.distanceAt(110.0), 8.0, 1e-6);   // unknown: the configured constant
  EXPECT_NEAR(s.distanceAt(250.0), 8.0, 1e-6);   // bin 1000 (NaN)
  EXPECT_NEAR(s.distanceAt(250.125), 6.5, 1e-6); // halfway to its known neighbour
}

TEST(RingDistances, ARingWithoutDistancesKeepsTheConfiguredModel) {
  int known = -1;
  const SurroundDistance none = SurroundDistance::fromRing({}, SurroundDistance::constant(7.0), &known);
  EXPECT_EQ(known, 0);
  EXPECT_TRUE(none.isConstant());
  EXPECT_DOUBLE_EQ(none.distanceAt(10.0), 7.0);
  const std::vector<float> blank(360, 0.0f);
  EXPECT_TRUE(SurroundDistance::fromRing(blank, SurroundDistance::constant(7.0), &known).isConstant());
  EXPECT_EQ(known, 0);
}

TEST(RingDistances, ThePredictedCentreHeadingIsTheTablesWhenTheRingKnowsDistances) {
  const std::vector<float> ring(1440, 5.0f);
  const Eigen::Vector3d pose(3.0, 0.0, std::numbers::pi / 2.0);

  MhkfParams with = configured();
  const std::string log = applyRingDistances(with, ring);
  EXPECT_NE(log.find("ring's distances"), std::string::npos) << log;
  EXPECT_NE(log.find("1440 of 1440"), std::string::npos) << log;
  EXPECT_NEAR(Mhkf(with).centreHeadingDeg(pose), kTableDeg, 1e-6);

  MhkfParams off = configured();
  off.use_ring_distances = false;
  const std::string off_log = applyRingDistances(off, ring);
  EXPECT_NE(off_log.find("use_ring_distances: 0"), std::string::npos) << off_log;
  EXPECT_NEAR(Mhkf(off).centreHeadingDeg(pose), kConstantDeg, 1e-6);

  MhkfParams unknown = configured();
  const std::string unknown_log = applyRingDistances(unknown, {});
  EXPECT_NE(unknown_log.find("knows no distances"), std::string::npos) << unknown_log;
  EXPECT_NEAR(Mhkf(unknown).centreHeadingDeg(pose), kConstantDeg, 1e-6);
  ASSERT_GT(kConstantDeg - kTableDeg, 14.0);  // the case tells the two models apart
}

// One confident likelihood peaked at the true centre-heading (surroundings 5 m away) of a robot that
// really is at (3, 0) facing +y. With the ring's distances the prediction matches: the heading stays.
// With the constant 8 m room the filter explains the 14.9-degree innovation by turning the robot.
double headingAfterOneUpdate(MhkfParams p) {
  p.heading_ekf_gate_deg = 20.0;
  Mhkf f(p);
  f.reset({3.0, 0.0, std::numbers::pi / 2.0}, Eigen::Vector3d(0.01, 0.01, 0.01).asDiagonal());
  f.predict({}, 1000000);
  SimulatedHeadingParams shp;
  shp.sigma_deg = 2.0;
  shp.flat_prob = shp.wrong_mode_prob = shp.second_mode_prob = 0.0;
  SimulatedHeading sh(shp);
  HeadingLikelihood h;
  sh.make(kTableDeg, 1000000, 1, h);
  EXPECT_TRUE(f.updateHeading(h).ok());
  return f.best().headingDeg();
}

TEST(RingDistances, AFilterWithTheRingsDistancesKeepsTheTrueHeading) {
  MhkfParams with = configured();
  applyRingDistances(with, std::vector<float>(1440, 5.0f));
  const double table_heading = headingAfterOneUpdate(with);
  const double constant_heading = headingAfterOneUpdate(configured());
  EXPECT_LT(angularDistance(table_heading, 90.0), 1.0) << table_heading;
  EXPECT_GT(angularDistance(constant_heading, 90.0), 3.0) << constant_heading;  // pulled towards 75 deg
  EXPECT_LT(constant_heading, 90.0);
}

}  // namespace
}  // namespace natlm::mhkf
