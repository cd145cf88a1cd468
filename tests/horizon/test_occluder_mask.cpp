// Occluder mask: a box standing on the field is masked, the field boundary's own slope is not, and a
// view without field masks nothing.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"

using namespace natlm;

namespace {
CameraIntrinsics cam() { return {320, 240, 299.0, 299.0, 159.5, 119.5, 0.5}; }
const cv::Scalar kGreen(40, 140, 40), kWall(150, 140, 130), kBox(235, 235, 235);  // BGR

// A wall above, the field below a boundary that falls from row 130 (left) to 150 (right), a white
// field line across it, and optionally a box standing on the field.
cv::Mat scene(bool box, bool field = true) {
  cv::Mat m(240, 320, CV_8UC3, kWall);
  if (field) {
    std::vector<cv::Point> poly{{0, 130}, {319, 150}, {319, 239}, {0, 239}};
    cv::fillConvexPoly(m, poly, kGreen);
    cv::line(m, {0, 200}, {319, 205}, cv::Scalar(255, 255, 255), 4);  // a field line: stepped over
  }
  if (box) cv::rectangle(m, cv::Point(100, 60), cv::Point(140, 210), kBox, cv::FILLED);
  return m;
}

horizon::SamplerParams params(bool enabled) {
  horizon::SamplerParams p{21, 2.0, 1.0, 1024, {}};
  p.occluders.enabled = enabled;
  return p;
}

int invalidColumns(const HorizonScan& s, int c0, int c1) {
  int n = 0;
  for (int c = c0; c <= c1; ++c) n += s.valid[s.at(s.rows / 2, c)] ? 0 : 1;
  return n;
}
}  // namespace

TEST(OccluderMask, ABoxStandingOnTheFieldIsMasked) {
  const horizon::HorizonSampler sampler(params(true));
  const cv::Mat img = scene(true);
  HorizonScan scan;
  sampler.sample(horizon::frameFromMat(img, {0, 100, 319, 100}, cam()), scan);
  ASSERT_EQ(scan.cols, 320);
  EXPECT_EQ(invalidColumns(scan, 104, 136), 33);  // the box's columns
  EXPECT_EQ(invalidColumns(scan, 0, 90), 0);      // the field's sloping boundary is not an occluder
  EXPECT_EQ(invalidColumns(scan, 150, 319), 0);
  EXPECT_GE(sampler.maskedColumns(), 33);
  EXPECT_LE(sampler.maskedColumns(), 41 + 2 * 8);  // the box plus the dilation and the column step
}

TEST(OccluderMask, NothingIsMaskedWithoutAnOccluderOrWithoutField) {
  const horizon::HorizonSampler sampler(params(true));
  HorizonScan scan;
  const cv::Mat clear = scene(false);
  sampler.sample(horizon::frameFromMat(clear, {0, 100, 319, 100}, cam()), scan);
  EXPECT_EQ(sampler.maskedColumns(), 0);
  const cv::Mat indoors = scene(true, false);  // no field at all: nothing to measure against
  sampler.sample(horizon::frameFromMat(indoors, {0, 100, 319, 100}, cam()), scan);
  EXPECT_EQ(sampler.maskedColumns(), 0);
  EXPECT_EQ(invalidColumns(scan, 0, 319), 0);
}

TEST(OccluderMask, DisabledMasksNothing) {
  const horizon::HorizonSampler sampler(params(false));
  HorizonScan scan;
  const cv::Mat img = scene(true);
  sampler.sample(horizon::frameFromMat(img, {0, 100, 319, 100}, cam()), scan);
  EXPECT_EQ(sampler.maskedColumns(), 0);
  EXPECT_EQ(invalidColumns(scan, 100, 140), 0);
}
