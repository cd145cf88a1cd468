// renderRingPicture / renderRingView: the panorama shows each bin's colour at its bearing (360 at the
// left), gaps are hatched, the distance panel appears only for a ring that knows distances, and bad
// input fails with a message. (Writing it: dataset::writePng, tests/dataset.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "natlm/horizon/yuv.hpp"
#include "natlm/ring/ring_picture.hpp"

namespace natlm::ring {
namespace {

constexpr int kRowsAt = 20;  // a panorama row (the title strip above is 20 px tall)

// 360 one-degree bins, 3 rows; bins [0, 90) red, [90, 360) mid grey; bins [200, 210) a gap.
Ring testRing() {
  Ring r;
  r.resolution_deg = 1.0;
  r.bins = 360;
  r.rows = 3;
  r.row_offset_px = {-5.0f, 0.0f, 5.0f};
  const horizon::Yuv red = horizon::bgrToYuv(0, 0, 255), grey = horizon::bgrToYuv(128, 128, 128);
  for (int row = 0; row < r.rows; ++row)
    for (int k = 0; k < r.bins; ++k) {
      const horizon::Yuv c = k < 90 ? red : grey;
      r.y.push_back(c.y);
      r.u.push_back(c.u);
      r.v.push_back(c.v);
    }
  r.weight.assign(360, 1.0f);
  for (int k = 200; k < 210; ++k) r.weight[static_cast<std::size_t>(k)] = 0.0f;
  r.stability.assign(360, 0.5f);
  return r;
}

bool near(const cv::Vec3b& a, int b, int g, int r) {
  return std::abs(a[0] - b) <= 2 && std::abs(a[1] - g) <= 2 && std::abs(a[2] - r) <= 2;
}

TEST(RingPicture, EachBearingShowsItsBinsColourWithBearingsGrowingToTheLeft) {
  const RingPictureStyle style{2, 60};
  const cv::Mat img = renderRingPicture(testRing(), style);
  ASSERT_EQ(img.cols, 720);
  ASSERT_EQ(img.type(), CV_8UC3);
  EXPECT_TRUE(near(img.at<cv::Vec3b>(kRowsAt + 30, ringPictureColumn(45.0, style)), 0, 0, 255));
  EXPECT_TRUE(near(img.at<cv::Vec3b>(kRowsAt + 30, ringPictureColumn(180.0, style)), 128, 128, 128));
  // 360 at the left edge, 0 at the right, one degree every px_per_deg columns.
  EXPECT_EQ(ringPictureColumn(359.9, style), 0);
  EXPECT_EQ(ringPictureColumn(0.1, style), 719);
  EXPECT_EQ(ringPictureColumn(90.0, style) - ringPictureColumn(100.0, style), 20);
  EXPECT_EQ(ringPictureColumn(-10.0, style), ringPictureColumn(350.0, style));
}

TEST(RingPicture, ItHasATitleTheBearingAxisLabelAndALegend) {
  const RingPictureStyle style{2, 60};
  const cv::Mat img = renderRingPicture(testRing(), style);
  auto count = [&](const cv::Rect& r, auto&& pred) {
    int n = 0;
    for (int y = r.y; y < r.br().y; ++y)
      for (int x = r.x; x < r.br().x; ++x) n += pred(img.at<cv::Vec3b>(y, x)) ? 1 : 0;
    return n;
  };
  const cv::Vec3b paper(245, 245, 245), legendPaper(248, 248, 248);
  EXPECT_GT(count(cv::Rect(0, 0, 300, 18), [&](const cv::Vec3b& p) { return p != paper; }), 150) << "title";
  // The last 46 rows: the axis label (18), then the legend (28) with the gap's hatch and the
  // stability colours.
  const cv::Rect label(0, img.rows - 46, 400, 18), legend(0, img.rows - 28, img.cols, 28);
  EXPECT_GT(count(label, [&](const cv::Vec3b& p) { return p != paper; }), 150) << "bearing axis label";
  EXPECT_GT(count(legend, [&](const cv::Vec3b& p) { return p == legendPaper; }), 2000) << "legend box";
  EXPECT_GT(count(legend, [&](const cv::Vec3b& p) { return near(p, 40, 40, 220); }), 20) << "gap hatch";
  EXPECT_GT(count(legend, [&](const cv::Vec3b& p) { return p[1] > 180 && p[2] < 60; }), 20) << "stability 1";
}

TEST(RingPicture, GapsAreHatchedAndDataIsNot) {
  const RingPictureStyle style{2, 60};
  const cv::Mat img = renderRingPicture(testRing(), style);
  int hatchedInGap = 0, hatchedElsewhere = 0;
  for (int y = kRowsAt; y < kRowsAt + 60; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const bool hatch = near(img.at<cv::Vec3b>(y, x), 40, 40, 220);
      // bearings [200, 210): columns [col(210), col(200))
      const bool inGap = x >= ringPictureColumn(210.0, style) && x < ringPictureColumn(200.0, style);
      (inGap ? hatchedInGap : hatchedElsewhere) += hatch ? 1 : 0;
    }
  EXPECT_GT(hatchedInGap, 200);  // about half of the gap's 20 x 60 pixels
  EXPECT_EQ(hatchedElsewhere, 0);
}

TEST(RingPicture, TheDistancePanelIsDrawnOnlyForARingThatKnowsDistances) {
  Ring r = testRing();
  const int plain = renderRingPicture(r).rows;
  r.distance_m.assign(360, 4.0f);
  r.distance_m[10] = 0.0f;  // unknown bins are left blank
  EXPECT_GT(renderRingPicture(r).rows, plain);
}

TEST(RingPicture, AViewShowsTheBinOfEachBearingInTheOrderGiven) {
  const std::vector<double> bearings{45.0, 180.0, 405.0, -315.0, 205.0};  // 405 and -315 are 45
  const cv::Mat img = renderRingView(testRing(), bearings, 10);
  ASSERT_EQ(img.cols, 5);
  ASSERT_EQ(img.rows, 10);
  EXPECT_TRUE(near(img.at<cv::Vec3b>(5, 0), 0, 0, 255));
  EXPECT_TRUE(near(img.at<cv::Vec3b>(5, 1), 128, 128, 128));
  EXPECT_TRUE(near(img.at<cv::Vec3b>(5, 2), 0, 0, 255));
  EXPECT_TRUE(near(img.at<cv::Vec3b>(5, 3), 0, 0, 255));
  int hatched = 0;  // bin 205 is in the gap
  for (int y = 0; y < 10; ++y) hatched += near(img.at<cv::Vec3b>(y, 4), 40, 40, 220) ? 1 : 0;
  EXPECT_GT(hatched, 0);
  EXPECT_THROW(renderRingView(testRing(), {}, 10), std::invalid_argument);
  EXPECT_THROW(renderRingView(testRing(), bearings, 0), std::invalid_argument);
}

TEST(RingPicture, BadInputFailsWithAMessage) {
  Ring empty;
  EXPECT_THROW(renderRingPicture(empty), std::invalid_argument);
  Ring wrong = testRing();
  wrong.u.pop_back();
  EXPECT_THROW(renderRingPicture(wrong), std::invalid_argument);
  EXPECT_THROW(renderRingPicture(testRing(), RingPictureStyle{0, 60}), std::invalid_argument);
}

}  // namespace
}  // namespace natlm::ring
