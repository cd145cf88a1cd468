// Horizon sampling: bearings, sloped lines, bilinear values, masks, YUYV input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/horizon/yuv.hpp"
#include "refusals.hpp"

using namespace natlm;

namespace {
CameraIntrinsics cam() { return {320, 240, 299.0, 299.0, 159.5, 119.5, 0.5}; }

// B = u, G = v, R = 100: bilinear interpolation reproduces a linear image exactly.
cv::Mat rampImage() {
  cv::Mat m(240, 320, CV_8UC3);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u)
      m.at<cv::Vec3b>(v, u) = cv::Vec3b(static_cast<uchar>(u * 255 / 319), static_cast<uchar>(v), 100);
  return m;
}
}  // namespace

TEST(Bearing, LevelCameraMatchesAtan) {
  // d = 0: atan2(s, f) with s = cx - u.
  EXPECT_NEAR(horizon::bearingAlongHorizon(159.5, 0.0, 299.0), std::atan2(159.5, 299.0) * kDegPerRad, 1e-12);
  EXPECT_NEAR(horizon::bearingAlongHorizon(0.0, 50.0, 299.0), 0.0, 1e-12);
  // Pitched camera: the horizon lies d px from the principal point; bearings shrink by sqrt(f^2+d^2).
  EXPECT_NEAR(horizon::bearingAlongHorizon(100.0, 80.0, 299.0),
              std::atan2(100.0, std::hypot(299.0, 80.0)) * kDegPerRad, 1e-12);
}

TEST(HorizonSampler, LevelLineSamplesTheRowAndItsBearings) {
  const cv::Mat img = rampImage();
  horizon::HorizonSampler s({3, 2.0, 1.0, 1024, {}});
  HorizonScan scan;
  s.sample(horizon::frameFromMat(img, {0, 119.5, 319, 119.5}, cam()), scan);
  ASSERT_EQ(scan.cols, 320);
  ASSERT_EQ(scan.rows, 3);
  EXPECT_FLOAT_EQ(scan.row_offset_px[0], -2.0f);
  EXPECT_NEAR(scan.bearing_deg[0], std::atan2(159.5, 299.0) * kDegPerRad, 1e-4);
  EXPECT_NEAR(scan.bearing_deg[319], -std::atan2(159.5, 299.0) * kDegPerRad, 1e-4);
  // Middle row at v = 119.5: G = 119.5 (bilinear between rows 119 and 120); B = u*255/319 at u = 10.
  const auto yuv = horizon::bgrToYuv(static_cast<float>(10 * 255 / 319), 119.5f, 100.0f);
  EXPECT_NEAR(scan.y[scan.at(1, 10)], yuv.y, 0.6);
  EXPECT_NEAR(scan.u[scan.at(1, 10)], yuv.u, 0.6);
  EXPECT_EQ(scan.valid[scan.at(0, 10)], 1);
}

TEST(HorizonSampler, SlopedLineFollowsTheLineAndMasksWhatLeavesTheImage) {
  const cv::Mat img = rampImage();
  horizon::HorizonSampler s({5, 4.0, 1.0, 1024, {}});
  HorizonScan scan;
  // A steep line from (0, 2) to (319, 60): the upper band rows leave the image on the left.
  s.sample(horizon::frameFromMat(img, {0, 2, 319, 60}, cam()), scan);
  const double len = std::hypot(319.0, 58.0);
  EXPECT_EQ(scan.cols, static_cast<int>(std::floor(len)) + 1);
  EXPECT_EQ(scan.valid[scan.at(0, 0)], 0);  // 8 px above (0, 2) is outside
  EXPECT_EQ(scan.valid[scan.at(2, 0)], 1);
  // The centre row at sample c lies at (c * 319/len, 2 + c * 58/len): G equals v there.
  const int c = 150;
  const double v = 2 + c * 58.0 / len, u = c * 319.0 / len;
  const auto want = horizon::bgrToYuv(static_cast<float>(u * 255.0 / 319.0), static_cast<float>(v), 100.0f);
  EXPECT_NEAR(scan.y[scan.at(2, c)], want.y, 1.0);
  // Bearings still decrease left to right and are zero at the foot of the principal point.
  EXPECT_GT(scan.bearing_deg[0], scan.bearing_deg[static_cast<std::size_t>(scan.cols - 1)]);
}

TEST(HorizonSampler, YuyvInputGivesTheSameColours) {
  const cv::Mat img = rampImage();
  // Pack the BGR ramp into YUYV with the same conversion; chroma shared per pixel pair.
  std::vector<std::uint8_t> yuyv(320 * 240 * 2);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; u += 2) {
      const auto a = img.at<cv::Vec3b>(v, u), b = img.at<cv::Vec3b>(v, u + 1);
      const auto ya = horizon::bgrToYuv(a[0], a[1], a[2]), yb = horizon::bgrToYuv(b[0], b[1], b[2]);
      std::uint8_t* p = &yuyv[static_cast<std::size_t>(v * 640 + u * 2)];
      p[0] = static_cast<std::uint8_t>(std::lround(ya.y));
      p[1] = static_cast<std::uint8_t>(std::lround(0.5f * (ya.u + yb.u)));
      p[2] = static_cast<std::uint8_t>(std::lround(yb.y));
      p[3] = static_cast<std::uint8_t>(std::lround(0.5f * (ya.v + yb.v)));
    }
  CameraFrame f;
  f.image = {yuyv.data(), 320, 240, 640, PixelFormat::kYuyv};
  f.horizon = {0, 100.5, 319, 100.5};
  f.intrinsics = cam();
  horizon::HorizonSampler s({1, 1.0, 1.0, 1024, {}});
  HorizonScan a, b;
  s.sample(f, a);
  s.sample(horizon::frameFromMat(img, f.horizon, cam()), b);
  for (int c = 0; c < 320; c += 37) {
    EXPECT_NEAR(a.y[a.at(0, c)], b.y[b.at(0, c)], 1.5) << c;
    EXPECT_NEAR(a.u[a.at(0, c)], b.u[b.at(0, c)], 2.0) << c;
  }
}

TEST(HorizonSampler, RejectsBadLines) {
  const cv::Mat img = rampImage();
  horizon::HorizonSampler s({3, 2.0, 1.0, 1024, {}});
  HorizonScan scan;
  EXPECT_THROW(s.sample(horizon::frameFromMat(img, {0, NAN, 319, 100}, cam()), scan), std::invalid_argument);
  EXPECT_THROW(s.sample(horizon::frameFromMat(img, {10, 10, 10.2, 10.2}, cam()), scan),
               std::invalid_argument);
  EXPECT_THROW(s.sample(horizon::frameFromMat(img, {0, -500, 319, -500}, cam()), scan),
               std::invalid_argument);
  EXPECT_FALSE(scan.finite);  // a frame that failed leaves no promise behind
  auto infinite = cam();
  infinite.fx = INFINITY;
  EXPECT_THROW(s.sample(horizon::frameFromMat(img, {0, 100, 319, 100}, infinite), scan),
               std::invalid_argument);
}

// trySample: the same checks without exceptions (the per-frame path), the horizon out of view told
// apart from a broken frame; sample() throws what trySample() returns.
TEST(HorizonSampler, TrySampleNamesTheProblemWithoutThrowing) {
  const cv::Mat img = rampImage();
  horizon::HorizonSampler s({3, 2.0, 1.0, 1024, {}});
  HorizonScan scan;
  bool no_horizon = true;
  EXPECT_EQ(s.trySample(horizon::frameFromMat(img, {0, 100, 319, 100}, cam()), scan, &no_horizon), nullptr);
  EXPECT_FALSE(no_horizon);
  EXPECT_TRUE(scan.finite);
  const auto above = horizon::frameFromMat(img, {0, -500, 319, -500}, cam());
  EXPECT_STREQ(s.trySample(above, scan, &no_horizon), "horizon line lies outside the image");
  EXPECT_TRUE(no_horizon);
  EXPECT_FALSE(scan.finite);
  EXPECT_THROW(s.sample(above, scan), horizon::NoHorizonInView);
  const auto broken = horizon::frameFromMat(img, {0, NAN, 319, 100}, cam());
  EXPECT_STREQ(s.trySample(broken, scan, &no_horizon), "horizon line is not finite");
  EXPECT_FALSE(no_horizon);
  auto boxed = horizon::frameFromMat(img, {0, 100, 319, 100}, cam());
  boxed.n_occluders = 1;
  boxed.occluders[0] = {50.0f, 10.0f, 20.0f, 30.0f};  // u1 < u0
  EXPECT_EQ(s.trySample(boxed, scan), horizon::HorizonSampler::kBadOccluders);
  try {
    s.sample(boxed, scan);
    ADD_FAILURE() << "no exception for a bad box";
  } catch (const std::invalid_argument& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("occluder box 0"), std::string::npos) << e.what();
  }
}

namespace {
// A scene that depends only on the viewing direction: the same picture at any resolution.
cv::Mat angularScene(int w, int h, double f) {
  cv::Mat m(h, w, CV_8UC3);
  const double cx = 0.5 * (w - 1), cy = 0.5 * (h - 1);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const double az = std::atan2(cx - u, f) * kDegPerRad, el = std::atan2(cy - v, f) * kDegPerRad;
      m.at<cv::Vec3b>(v, u) =
          cv::Vec3b(static_cast<uchar>(128 + 100 * std::sin(az / 7.0)), static_cast<uchar>(128 + 6 * el), 90);
    }
  return m;
}
}  // namespace

TEST(HorizonSampler, ReferencePixelsMakeTheBandIndependentOfTheResolution) {
  // With reference_focal_px the band covers the same angles, with the same samples, at 320x240 and at
  // 640x480: row offsets are written in reference pixels, columns are stepped in them.
  horizon::SamplerParams p{9, 2.0, 1.0, 1024, {}};
  p.reference_focal_px = 300.0;
  const horizon::HorizonSampler s(p);
  HorizonScan small, large;
  s.sample(horizon::frameFromMat(angularScene(320, 240, 300.0), {0, 119.5, 319, 119.5},
                                 {320, 240, 300.0, 300.0, 159.5, 119.5, 0.5}),
           small);
  s.sample(horizon::frameFromMat(angularScene(640, 480, 600.0), {0, 239.5, 639, 239.5},
                                 {640, 480, 600.0, 600.0, 319.5, 239.5, 0.5}),
           large);
  ASSERT_EQ(small.rows, large.rows);
  EXPECT_NEAR(small.cols, large.cols, 1);
  EXPECT_FLOAT_EQ(large.row_offset_px.front(), -8.0f);  // reference pixels, not image pixels (-16)
  // The same bearings and the same colours at every sample (the scene depends on angles only).
  for (int c = 0; c < std::min(small.cols, large.cols); c += 17) {
    EXPECT_NEAR(small.bearing_deg[static_cast<std::size_t>(c)],
                large.bearing_deg[static_cast<std::size_t>(c)], 0.1);
    for (int r = 0; r < small.rows; r += 4) {
      EXPECT_NEAR(small.y[small.at(r, c)], large.y[large.at(r, c)], 2.0) << "row " << r << " col " << c;
      EXPECT_NEAR(small.u[small.at(r, c)], large.u[large.at(r, c)], 2.0) << "row " << r << " col " << c;
    }
  }
  // Without it (0), the band is in image pixels: at 640x480 it covers half the angle.
  const horizon::HorizonSampler plain({9, 2.0, 1.0, 1024, {}});
  plain.sample(horizon::frameFromMat(angularScene(640, 480, 600.0), {0, 239.5, 639, 239.5},
                                     {640, 480, 600.0, 600.0, 319.5, 239.5, 0.5}),
               large);
  EXPECT_EQ(large.cols, 640);
  EXPECT_FLOAT_EQ(large.row_offset_px.front(), -8.0f);
}

TEST(HorizonSampler, ConstantElevationRowsKeepOneHeightAcrossTheImage) {
  // A scene whose colour depends on the elevation only: with constant_elevation every band row has
  // one colour from the image's centre to its edge; with fixed pixel offsets the outer rows do not.
  const double f = 300.0;
  cv::Mat m(240, 320, CV_8UC3);
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u) {
      const double el = std::atan2(119.5 - v, std::hypot(f, u - 159.5)) * kDegPerRad;
      m.at<cv::Vec3b>(v, u) = cv::Vec3b(90, static_cast<uchar>(std::clamp(128 + 12 * el, 0.0, 255.0)), 90);
    }
  const CameraIntrinsics k{320, 240, f, f, 159.5, 119.5, 0.5};
  horizon::SamplerParams p{9, 4.0, 1.0, 1024, {}};
  HorizonScan flat, elev;
  horizon::HorizonSampler(p).sample(horizon::frameFromMat(m, {0, 119.5, 319, 119.5}, k), flat);
  p.constant_elevation = true;
  horizon::HorizonSampler(p).sample(horizon::frameFromMat(m, {0, 119.5, 319, 119.5}, k), elev);
  const int top = 0, mid = 160, edge = 2;
  EXPECT_NEAR(elev.y[elev.at(top, edge)], elev.y[elev.at(top, mid)], 0.6);
  EXPECT_GT(std::fabs(flat.y[flat.at(top, edge)] - flat.y[flat.at(top, mid)]), 2.0);
  EXPECT_FLOAT_EQ(elev.row_offset_px[0], flat.row_offset_px[0]);  // offsets as at the foot
}

TEST(HorizonSampler, SimdRowsGiveThePortableValues) {
  // Random BGR and YUYV images, a steep line that leaves the image (blocks at the borders take the
  // portable path), odd sizes and a padded stride: the AVX2 rows (where the CPU has them), the SSE2
  // rows and the portable loop give the same samples, bit for bit, and the same validity.
  cv::Mat bgr(157, 203, CV_8UC3);
  cv::randu(bgr, cv::Scalar::all(0), cv::Scalar::all(255));
  std::vector<std::uint8_t> yuyv(static_cast<std::size_t>(158 * 2 + 6) * 121);
  cv::Mat yuyvMat(121, 158 * 2 + 6, CV_8UC1, yuyv.data());
  cv::randu(yuyvMat, cv::Scalar::all(0), cv::Scalar::all(255));
  for (const auto& line : {HorizonLine{0, 60.3, 202, 71.9}, HorizonLine{0, 10.0, 202, 150.0},
                           HorizonLine{0, -30.0, 202, 40.0}}) {
    for (int format = 0; format < 2; ++format) {
      CameraFrame f;
      if (format == 0) {
        f = horizon::frameFromMat(bgr, line, {203, 157, 190.0, 190.0, 101.0, 78.0, 0.5});
      } else {
        f.image = {yuyv.data(), 158, 121, 158 * 2 + 6, PixelFormat::kYuyv};
        f.horizon = line;
        f.intrinsics = {158, 121, 150.0, 150.0, 78.5, 60.0, 0.5};
      }
      horizon::SamplerParams q{31, 1.7, 1.0, 1024, {}};
      q.simd = false;
      HorizonScan b;
      horizon::HorizonSampler(q).sample(f, b);
      for (bool avx2 : {true, false}) {  // the AVX2 rows where the CPU has them, then the SSE2 ones
        horizon::SamplerParams p{31, 1.7, 1.0, 1024, {}};
        p.avx2 = avx2;
        HorizonScan a;
        horizon::HorizonSampler(p).sample(f, a);
        ASSERT_EQ(a.y.size(), b.y.size());
        int valid = 0;
        for (std::size_t i = 0; i < a.y.size(); ++i) {
          ASSERT_EQ(a.valid[i], b.valid[i]) << "sample " << i << " format " << format << " avx2 " << avx2;
          valid += a.valid[i];
          if (!a.valid[i]) continue;
          ASSERT_EQ(a.y[i], b.y[i]) << "sample " << i << " format " << format << " avx2 " << avx2;
          ASSERT_EQ(a.u[i], b.u[i]) << "sample " << i << " format " << format << " avx2 " << avx2;
          ASSERT_EQ(a.v[i], b.v[i]) << "sample " << i << " format " << format << " avx2 " << avx2;
        }
        EXPECT_GT(valid, static_cast<int>(a.y.size()) / 4);
      }
    }
  }
}

TEST(HorizonSampler, OccluderBoxesRemoveTheSamplesInsideThemOnly) {
  // A level line at v = 119.5, 9 rows 2 px apart (v 111.5 .. 127.5): a box over columns 100-140 and
  // the rows at and above the line (v <= 120) removes exactly those samples; the rest, and every
  // value, stay as without the box.
  const cv::Mat img = rampImage();
  horizon::HorizonSampler s({9, 2.0, 1.0, 1024, {}});
  HorizonScan plain, boxed;
  CameraFrame f = horizon::frameFromMat(img, {0, 119.5, 319, 119.5}, cam());
  s.sample(f, plain);
  f.n_occluders = 2;
  f.occluders[0] = {100.0f, 0.0f, 140.0f, 120.0f};
  f.occluders[1] = {400.0f, 0.0f, 500.0f, 239.0f};  // off the image: nothing
  s.sample(f, boxed);
  ASSERT_EQ(boxed.cols, plain.cols);
  int removed = 0;
  for (int r = 0; r < boxed.rows; ++r)
    for (int c = 0; c < boxed.cols; ++c) {
      const std::size_t i = boxed.at(r, c);
      const bool inside =
          c >= 100 && c <= 140 && 119.5 + boxed.row_offset_px[static_cast<std::size_t>(r)] <= 120.0;
      EXPECT_EQ(boxed.valid[i], inside ? 0 : plain.valid[i]) << "row " << r << " column " << c;
      EXPECT_EQ(boxed.y[i], plain.y[i]);
      removed += inside;
    }
  EXPECT_EQ(removed, 41 * 5);
  EXPECT_EQ(s.boxedSamples(), removed);
  // Bad boxes are refused, naming the box; a count beyond the array too.
  f.occluders[1] = {10.0f, 0.0f, 5.0f, 10.0f};
  try {
    s.sample(f, boxed);
    ADD_FAILURE() << "a box with u1 < u0 was accepted";
  } catch (const std::invalid_argument& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("occluder box 1"), std::string::npos) << e.what();
  }
  f.occluders[1] = {NAN, 0.0f, 5.0f, 10.0f};
  EXPECT_THROW(s.sample(f, boxed), std::invalid_argument);
  f.n_occluders = CameraFrame::kMaxOccluders + 1;
  EXPECT_THROW(s.sample(f, boxed), std::invalid_argument);
  f.n_occluders = 0;  // the boxes past the count are not read
  s.sample(f, boxed);
  EXPECT_EQ(s.boxedSamples(), 0);
}
