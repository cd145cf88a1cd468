// The renderer puts things where the pinhole model says: wall bottom rows, column bearings, bands.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/sim/renderer.hpp"
#include "natlm/sim/sim_config.hpp"
#include "sim_fixtures.hpp"

namespace natlm::sim {
namespace {

// Dominant channel of a pixel: 0 blue, 1 green, 2 red (fixture colours are pure-ish).
int dominant(const cv::Mat& img, int v, int u) {
  const cv::Vec3b p = img.at<cv::Vec3b>(v, u);
  return p[0] > p[1] && p[0] > p[2] ? 0 : (p[1] > p[2] ? 1 : 2);
}

TEST(SimRender, WallBottomAppearsWhereThePinholeModelPutsIt) {
  // Level camera at the centre facing the east wall 6.5 m away: the wall's foot is at
  // v = cy + fy * H / D = 59.5 + 149.5 * 0.5 / 6.5 = 71.0; red wall above, blue room floor below.
  const World w = test::emptyRoom(6.5, 5.0);
  const CameraModel cam = CameraModel::fromFov(160, 120, 56.3, 0.5);
  Renderer r(w, cam);
  Rng rng(1);
  RobotPose p;
  const cv::Mat img = r.render(p, Effects{}, rng);
  const double v_foot = cam.intr.cy + cam.intr.fy * 0.5 / 6.5;
  const int u = 80;
  EXPECT_EQ(dominant(img, static_cast<int>(v_foot) - 2, u), 2);
  EXPECT_EQ(dominant(img, static_cast<int>(v_foot) + 2, u), 0);
  // The carpet (green) starts where the floor ray reaches x = 4.5 + 0.7: v = cy + fy * H / 5.2.
  const double v_carpet = cam.intr.cy + cam.intr.fy * 0.5 / 5.2;
  EXPECT_EQ(dominant(img, static_cast<int>(v_carpet) + 2, u), 1);
  EXPECT_EQ(dominant(img, static_cast<int>(std::lround((v_foot + v_carpet) / 2)), u), 0);
}

TEST(SimRender, ColumnLooksAlongHeadingPlusAtanOfOffset) {
  // A thin pillar at bearing +10 deg appears at u = cx - fx tan(10 deg) for a level camera.
  World w = test::emptyRoom(6.5, 5.0);
  StaticObject pillar;
  pillar.shape = Shape::kCylinder, pillar.radius_m = 0.03, pillar.height_m = 3.0;
  pillar.x_m = 4.0 * std::cos(10.0 * kRadPerDeg), pillar.y_m = 4.0 * std::sin(10.0 * kRadPerDeg);
  pillar.colour = Colour::rgb(20, 20, 230);
  w.objects.push_back(pillar);
  const CameraModel cam = CameraModel::fromFov(320, 240, 56.3, 0.5);
  Renderer r(w, cam);
  Rng rng(1);
  const cv::Mat img = r.render(RobotPose{}, Effects{}, rng);
  const int u = static_cast<int>(std::lround(cam.intr.cx - cam.intr.fx * std::tan(10.0 * kRadPerDeg)));
  EXPECT_EQ(dominant(img, 60, u), 0);      // the blue pillar, above the horizon
  EXPECT_EQ(dominant(img, 60, u - 4), 2);  // red wall beside it
  EXPECT_EQ(dominant(img, 60, u + 4), 2);
}

TEST(SimRender, OccludersHideTheWall) {
  const World w = test::emptyRoom(6.5, 5.0);
  const CameraModel cam = CameraModel::fromFov(160, 120, 56.3, 0.5);
  Renderer r(w, cam);
  Occluder robot;
  robot.x_m = 1.0, robot.body = Colour::rgb(250, 250, 250), robot.accent = robot.body;
  r.setOccluders({robot});
  Rng rng(1);
  const cv::Mat img = r.render(RobotPose{}, Effects{}, rng);
  const cv::Vec3b p = img.at<cv::Vec3b>(60, 80);  // straight ahead at camera height: the robot
  EXPECT_GT(p[0], 150);  // white shell, shaded (its lit side faces away from the camera)
  EXPECT_GT(p[1], 150);
  r.setOccluders({});
  const cv::Vec3b q = r.render(RobotPose{}, Effects{}, rng).at<cv::Vec3b>(60, 80);
  EXPECT_LT(q[1], 100);  // the red wall again
}

TEST(SimRender, BandRenderingMatchesTheFullFrameInsideTheBand) {
  const World w = randomWorld(11);
  const CameraModel cam = CameraModel::fromFov(160, 120, 56.3, 0.5);
  Renderer r(w, cam);
  RobotPose p;
  p.x_m = 1.0, p.y_m = -1.0, p.heading_deg = 123.0, p.pitch_deg = 9.0, p.roll_deg = 3.0;
  Rng a(3), b(3);
  const cv::Mat full = r.render(p, Effects{}, a).clone();
  const cv::Mat band = r.renderRows(p, 40, 60, Effects{}, b).clone();
  EXPECT_EQ(cv::norm(full.rowRange(40, 61), band.rowRange(40, 61), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::countNonZero(band.rowRange(0, 40).reshape(1)), 0);
}

TEST(SimRender, EffectsChangeTheImageAsDescribed) {
  const World w = test::emptyRoom(6.5, 5.0);
  const CameraModel cam = CameraModel::fromFov(160, 120, 56.3, 0.5);
  Renderer r(w, cam);
  Rng rng(1);
  const cv::Mat clean = r.render(RobotPose{}, Effects{}, rng).clone();
  Effects dark;
  dark.gain = 0.5;
  const cv::Mat half = r.render(RobotPose{}, dark, rng).clone();
  // Gain 0.5 halves every channel (to rounding).
  EXPECT_NEAR(half.at<cv::Vec3b>(30, 80)[2], clean.at<cv::Vec3b>(30, 80)[2] / 2.0, 1.0);
  Effects vig;
  vig.vignetting = 0.5;
  const cv::Mat v = r.render(RobotPose{}, vig, rng).clone();
  // 1 - 0.5 r^2 with r^2 = (du^2 + dv^2) / (cx^2 + cy^2): at (u 0, v 30) r^2 = 7190.5 / 9860.5.
  const double r2 = (79.5 * 79.5 + 29.5 * 29.5) / (79.5 * 79.5 + 59.5 * 59.5);
  EXPECT_NEAR(v.at<cv::Vec3b>(30, 0)[2], clean.at<cv::Vec3b>(30, 0)[2] * (1 - 0.5 * r2), 1.0);
  EXPECT_NEAR(v.at<cv::Vec3b>(59, 79)[2], clean.at<cv::Vec3b>(59, 79)[2], 1.0);
  Effects noisy;
  noisy.noise_sigma = 5.0;
  const cv::Mat n = r.render(RobotPose{}, noisy, rng).clone();
  cv::Mat diff;
  cv::subtract(n.rowRange(10, 60), clean.rowRange(10, 60), diff, cv::noArray(),
               CV_32F);  // the wall: no clipping
  cv::Scalar mean, sd;
  cv::meanStdDev(diff.reshape(1), mean, sd);
  EXPECT_NEAR(sd[0], 5.0, 0.5);
  EXPECT_NEAR(mean[0], 0.0, 0.3);
}

// The camera effects real frames have: a barrel lens pulls the wall's foot towards the centre at the
// image's sides (and leaves the centre alone); a soft lens and a walk's bob blur the foot's edge
// vertically; the lighting since calibration darkens and warms the frames, not the ring frames.
TEST(SimRender, LensDistortionBlurAndDriftChangeTheImageAsDescribed) {
  const World w = test::emptyRoom(6.5, 5.0);
  const CameraModel cam = CameraModel::fromFov(160, 120, 56.3, 0.5);
  Renderer r(w, cam);
  Rng rng(1);
  RobotPose pitched;
  pitched.pitch_deg = -5.0;  // looking up a little: the wall's foot well below the centre row
  auto footRow = [](const cv::Mat& img, int u) {  // the row below the red wall's lowest, from the bottom up
    for (int v = img.rows - 1; v >= 0; --v)
      if (dominant(img, v, u) == 2) return v + 1;
    return 0;
  };
  const cv::Mat pin = r.render(pitched, Effects{}, rng).clone();
  r.setDistortion(-0.1);
  const cv::Mat barrel = r.render(pitched, Effects{}, rng).clone();
  r.setDistortion(0.0);
  EXPECT_LT(footRow(barrel, 2), footRow(pin, 2));  // (image corner: pulled towards the centre)
  EXPECT_NEAR(footRow(barrel, 80), footRow(pin, 80),
              1);  // (centre column: the foot below the centre moves little)
  // A vertical blur spreads the foot's edge over rows; a horizontal one does not.
  Effects bob;
  bob.blur_v_px = 6;
  const cv::Mat b = r.render(pitched, bob, rng).clone();
  const int foot = footRow(pin, 80);
  EXPECT_NE(b.at<cv::Vec3b>(foot - 2, 80)[2], pin.at<cv::Vec3b>(foot - 2, 80)[2]);
  EXPECT_EQ(b.at<cv::Vec3b>(10, 80), pin.at<cv::Vec3b>(10, 80));  // (far from the edge: the same)
  Effects soft;
  soft.lens_blur_sigma_px = 1.5;
  const cv::Mat sb = r.render(pitched, soft, rng).clone();
  EXPECT_NE(sb.at<cv::Vec3b>(foot - 1, 80)[2], pin.at<cv::Vec3b>(foot - 1, 80)[2]);
  // The drift: frames at the drift's gain and warmer, the ring frames as drawn.
  EffectsParams ep;
  ep.gain_min = ep.gain_max = 1.0;
  ep.white_balance_sigma = 0.0;
  ep.drift_gain = 0.8;
  ep.drift_white_balance = 0.05;
  Rng r1(3), r2(3);
  const Effects frame = drawEffects(ep, r1), ring = drawEffects(ep, r2, true);
  EXPECT_DOUBLE_EQ(frame.gain, 0.8);
  EXPECT_DOUBLE_EQ(frame.wb_r, 1.05);
  EXPECT_DOUBLE_EQ(frame.wb_b, 0.95);
  EXPECT_DOUBLE_EQ(ring.gain, 1.0);
  EXPECT_DOUBLE_EQ(ring.wb_r, 1.0);
}

}  // namespace
}  // namespace natlm::sim
