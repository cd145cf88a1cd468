// Geometry with hand-computed answers: rays, horizon lines, centre-heading.
#include <cmath>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/sim/ground_truth.hpp"
#include "sim_fixtures.hpp"

namespace natlm::sim {
namespace {

TEST(SimGeometry, RayMeetsWallAtKnownDistance) {
  const World w = test::emptyRoom(6.5, 5.0);
  const StaticWorld s(w);
  EXPECT_NEAR(s.rangeFromCentre(0.0), 6.5, 1e-5);
  EXPECT_NEAR(s.rangeFromCentre(90.0), 5.0, 1e-5);
  EXPECT_NEAR(s.rangeFromCentre(180.0), 6.5, 1e-5);
  // Towards the corner region: the 5 m walls are hit first, at 5 / sin(60 deg).
  EXPECT_NEAR(s.rangeFromCentre(60.0), 5.0 / std::sin(60.0 * kRadPerDeg), 1e-5);
  // From off-centre: (1, 2) looking along +y meets y = 5 after 3 m.
  EXPECT_NEAR(castStatic(s.prims(), 1.0, 2.0, 90.0, 0.5), 3.0, 1e-5);
  EXPECT_NEAR(staticRangeFromCentre(w, 270.0), 5.0, 1e-5);
}

TEST(SimGeometry, RayMeetsTallObjectButPassesOverLowOne) {
  World w = test::emptyRoom(6.5, 5.0);
  StaticObject box;
  box.shape = Shape::kBox, box.x_m = 6.0, box.y_m = 0.0, box.size_x_m = 0.6, box.size_y_m = 0.6;
  box.height_m = 1.0;
  w.objects.push_back(box);
  EXPECT_NEAR(staticRangeFromCentre(w, 0.0, 0.5), 5.7, 1e-5);  // near face at x = 6 - 0.3
  w.objects[0].height_m = 0.3;                                  // below camera height: the wall counts
  EXPECT_NEAR(staticRangeFromCentre(w, 0.0, 0.5), 6.5, 1e-5);
  StaticObject pillar;
  pillar.shape = Shape::kCylinder, pillar.x_m = 0.0, pillar.y_m = 4.0, pillar.radius_m = 0.25;
  pillar.height_m = 3.0;
  w.objects.push_back(pillar);
  EXPECT_NEAR(staticRangeFromCentre(w, 90.0), 3.75, 1e-5);
}

TEST(SimGeometry, RobotsAndPeopleAreNotStatic) {
  const World w = test::emptyRoom(6.5, 5.0);
  std::vector<Prim> prims = buildStaticPrims(w);
  Occluder robot;
  robot.x_m = 2.0, robot.y_m = 0.0;
  appendOccluderPrims({robot}, prims);
  EXPECT_NEAR(castStatic(prims, 0.0, 0.0, 0.0, 0.5), 6.5, 1e-5);
}

TEST(SimGeometry, CentreHeadingEqualsHeadingOnTheCentreSpot) {
  const World w = test::emptyRoom(6.5, 5.0);
  const StaticWorld s(w);
  for (const double h : {0.0, 13.0, 90.0, 181.5, 300.0, 359.0}) {
    RobotPose p;
    p.heading_deg = h, p.height_m = 0.5, p.pitch_deg = 12.0, p.roll_deg = -3.0;
    EXPECT_NEAR(s.centreHeading(p), h, 1e-6) << "heading " << h;
  }
}

TEST(SimGeometry, CentreHeadingOfKnownHitPoint) {
  const World w = test::emptyRoom(6.5, 5.0);
  RobotPose p;
  p.x_m = 0.0, p.y_m = 2.0, p.heading_deg = 0.0, p.height_m = 0.5;
  // The axis meets the east wall at (6.5, 2): seen from the centre at atan2(2, 6.5) = 17.10 deg.
  EXPECT_NEAR(centreHeading(w, p), std::atan2(2.0, 6.5) * kDegPerRad, 1e-6);
  p.x_m = 3.0, p.y_m = -1.0, p.heading_deg = 90.0;  // hits (3, 5): 59.04 deg
  EXPECT_NEAR(centreHeading(w, p), std::atan2(5.0, 3.0) * kDegPerRad, 1e-6);
}

TEST(SimGeometry, LevelCameraHorizonIsTheMiddleRow) {
  const CameraModel cam = CameraModel::fromFov(320, 240, 56.3, 0.5);
  EXPECT_NEAR(cam.intr.fx, 160.0 / std::tan(28.15 * kRadPerDeg), 1e-9);
  EXPECT_DOUBLE_EQ(cam.intr.cy, 119.5);
  RobotPose p;
  p.heading_deg = 77.0;
  const HorizonLine h = trueHorizon(cam, p);
  EXPECT_DOUBLE_EQ(h.u0, 0.0);
  EXPECT_DOUBLE_EQ(h.u1, 319.0);
  EXPECT_NEAR(h.v0, 119.5, 1e-9);
  EXPECT_NEAR(h.v1, 119.5, 1e-9);
}

TEST(SimGeometry, PitchingDownMovesTheHorizonUp) {
  const CameraModel cam = CameraModel::fromFov(320, 240, 56.3, 0.5);
  RobotPose p;
  p.pitch_deg = 10.0;
  const HorizonLine h = trueHorizon(cam, p);
  const double expect = 119.5 - cam.intr.fy * std::tan(10.0 * kRadPerDeg);  // 66.78
  EXPECT_NEAR(h.v0, expect, 1e-9);
  EXPECT_NEAR(h.v1, expect, 1e-9);
  p.pitch_deg = -5.0;  // looking up: the horizon moves down
  EXPECT_GT(trueHorizon(cam, p).v0, 119.5);
}

TEST(SimGeometry, PositiveRollRaisesTheRightEnd) {
  const CameraModel cam = CameraModel::fromFov(320, 240, 56.3, 0.5);
  RobotPose p;
  p.roll_deg = 4.0;
  const HorizonLine h = trueHorizon(cam, p);
  EXPECT_LT(h.v1, h.v0);
  EXPECT_NEAR((h.v1 - h.v0) / (h.u1 - h.u0), -std::tan(4.0 * kRadPerDeg), 1e-9);
  EXPECT_NEAR((h.v0 + h.v1) / 2, 119.5, 1e-9);  // the line turns about the principal point
}

TEST(SimGeometry, HorizonPixelsLookAlongTheHorizontalPlane) {
  // Any pixel on the true horizon has a ray with zero vertical component, for any pitch and roll.
  const CameraModel cam = CameraModel::fromFov(320, 240, 56.3, 0.5);
  RobotPose p;
  p.heading_deg = 33.0, p.pitch_deg = 14.0, p.roll_deg = -4.5;
  const HorizonLine h = trueHorizon(cam, p);
  const CameraAxes ax = cameraAxes(p);
  for (const double t : {0.0, 0.3, 1.0}) {
    const double u = h.u0 + t * (h.u1 - h.u0), v = h.v0 + t * (h.v1 - h.v0);
    const double a = (u - cam.intr.cx) / cam.intr.fx, b = (v - cam.intr.cy) / cam.intr.fy;
    EXPECT_NEAR(ax.fwd[2] + a * ax.right[2] + b * ax.down[2], 0.0, 1e-12);
  }
}

TEST(SimGeometry, KinematicHorizonIsCloseButNotEqual) {
  const CameraModel cam = CameraModel::fromFov(320, 240, 56.3, 0.5);
  RobotPose p;
  p.pitch_deg = 6.0;
  Rng rng(5);
  const HorizonLine t = trueHorizon(cam, p);
  EXPECT_NEAR(kinematicHorizon(cam, p, 0.0, 0.0, rng).v0, t.v0, 1e-12);
  int differs = 0;
  for (int i = 0; i < 200; ++i) {
    const HorizonLine k = kinematicHorizon(cam, p, 0.7, 0.7, rng);
    // 0.7 deg sigma: beyond 5 sigma (3.5 deg ~ 18 px + roll 10 px) is not expected.
    EXPECT_LT(std::fabs(k.v0 - t.v0), 30.0);
    differs += std::fabs(k.v0 - t.v0) > 0.01 ? 1 : 0;
  }
  EXPECT_GT(differs, 190);
}

TEST(SimGeometry, CameraAxesAreOrthonormal) {
  RobotPose p;
  p.heading_deg = 210.0, p.pitch_deg = 17.0, p.roll_deg = 5.0;
  const CameraAxes a = cameraAxes(p);
  auto dot = [](const double* x, const double* y) { return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]; };
  EXPECT_NEAR(dot(a.right, a.right), 1.0, 1e-12);
  EXPECT_NEAR(dot(a.down, a.down), 1.0, 1e-12);
  EXPECT_NEAR(dot(a.fwd, a.fwd), 1.0, 1e-12);
  EXPECT_NEAR(dot(a.right, a.down), 0.0, 1e-12);
  EXPECT_NEAR(dot(a.right, a.fwd), 0.0, 1e-12);
  EXPECT_NEAR(dot(a.down, a.fwd), 0.0, 1e-12);
  // The optical axis projects onto the heading and dips by the pitch.
  EXPECT_NEAR(std::atan2(a.fwd[1], a.fwd[0]) * kDegPerRad, 210.0 - 360.0, 1e-9);
  EXPECT_NEAR(std::asin(-a.fwd[2]) * kDegPerRad, 17.0, 1e-9);
}

}  // namespace
}  // namespace natlm::sim
