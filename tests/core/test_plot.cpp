// The plot helpers (natlm/core/plot.hpp) draw where they say: a title in the top margin, tick labels
// and axis labels left of and under the data area, a legend's box and marks, a colour bar's ramp.
// Counted as ink (pixels unlike the background) in each region, not compared with a stored image.
#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "natlm/core/plot.hpp"

namespace natlm::plot {
namespace {

int ink(const cv::Mat& img, const cv::Rect& r, const cv::Vec3b& background = {255, 255, 255}) {
  int n = 0;
  const cv::Rect c = r & cv::Rect(0, 0, img.cols, img.rows);
  for (int y = c.y; y < c.y + c.height; ++y)
    for (int x = c.x; x < c.x + c.width; ++x) n += img.at<cv::Vec3b>(y, x) != background;
  return n;
}

TEST(Plot, TitleAxesLabelsAndTicksLandInTheirMargins) {
  cv::Mat img(300, 400, CV_8UC3, kPaper);
  const Axes a{cv::Rect(60, 40, 320, 210), 0.0, 360.0, 0.0, 1.0};
  EXPECT_EQ(ink(img, cv::Rect(0, 0, 400, 300)), 0);
  title(img, "a title");
  EXPECT_GT(ink(img, cv::Rect(0, 0, 400, 22)), 50);
  axes(img, a, 90.0, 0.5, "heading (deg)", "p per bin");
  // Under the area: tick labels (rows +6..+18) and the x label (rows +20..+36).
  EXPECT_GT(ink(img, cv::Rect(60, 256, 320, 12)), 40);
  EXPECT_GT(ink(img, cv::Rect(60, 270, 320, 20)), 60);
  // Left of the area: tick labels next to it (one digit here: columns 46..53), the turned y label
  // further out.
  EXPECT_GT(ink(img, cv::Rect(46, 40, 14, 210)), 40);
  EXPECT_GT(ink(img, cv::Rect(0, 90, 44, 110)), 60);
  // The turned label is tall, not wide: its ink spans more rows than columns.
  int top = 300, bottom = -1;
  for (int y = 0; y < 300; ++y)
    if (ink(img, cv::Rect(0, y, 44, 1)) > 0) {
      top = std::min(top, y);
      bottom = y;
    }
  EXPECT_GT(bottom - top, 50);
  // Ticks at 0, 90, ..., 360: axis positions map both ends onto the area's edges.
  EXPECT_EQ(a.at(0.0, 0.0), cv::Point(60, 249));
  EXPECT_EQ(a.at(360.0, 1.0), cv::Point(379, 40));
  // Nothing drawn inside the data area but its frame.
  EXPECT_EQ(ink(img, cv::Rect(62, 42, 316, 206)), 0);
}

TEST(Plot, TheLegendDrawsABoxWithEachEntrysMarkAndLabel) {
  cv::Mat img(120, 500, CV_8UC3, kPaper);
  const std::vector<LegendEntry> entries{{"truth", cv::Scalar(0, 0, 220), Marker::kThickLine},
                                         {"argmax", cv::Scalar(0, 160, 0), Marker::kTriangle},
                                         {"gap", cv::Scalar(40, 40, 220), Marker::kHatch}};
  const cv::Rect box = legend(img, {10, 10}, entries);
  EXPECT_EQ(box.tl(), cv::Point(10, 10));
  EXPECT_EQ(box.size(), legendSize(entries));
  EXPECT_GT(box.width, 150);
  EXPECT_EQ(ink(img, cv::Rect(0, box.br().y + 1, 500, 120 - box.br().y - 1)), 0) << "nothing outside the box";
  int red = 0, green = 0;
  for (int y = box.y; y < box.br().y; ++y)
    for (int x = box.x; x < box.br().x; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      red += p[2] > 180 && p[1] < 80;
      green += p[1] > 130 && p[2] < 60 && p[0] < 60;
    }
  EXPECT_GT(red, 20);
  EXPECT_GT(green, 20);
  // One per line: taller than wide entries side by side.
  EXPECT_GT(legendSize(entries, false).height, 2 * legendSize(entries, true).height);
}

TEST(Plot, TheColourBarRampsFromBottomToTopWithItsValues) {
  cv::Mat img(260, 140, CV_8UC3, kPaper);
  const cv::Rect bar(10, 20, 16, 200);
  colourBar(img, bar, cv::COLORMAP_INFERNO, 0.0, 1.0, 5, "likelihood / peak");
  std::set<std::tuple<int, int, int>> colours;
  for (int y = bar.y + 2; y < bar.br().y - 2; ++y) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, bar.x + bar.width / 2);
    colours.insert({p[0], p[1], p[2]});
  }
  EXPECT_GT(colours.size(), 100u) << "a ramp, not a flat fill";
  // Inferno: dark at the bottom (0), bright at the top (1).
  const cv::Vec3b low = img.at<cv::Vec3b>(bar.br().y - 3, bar.x + 8),
                  high = img.at<cv::Vec3b>(bar.y + 2, bar.x + 8);
  EXPECT_LT(low[0] + low[1] + low[2], 100);
  EXPECT_GT(high[0] + high[1] + high[2], 400);
  // Tick values right of the bar, the turned label right of them.
  EXPECT_GT(ink(img, cv::Rect(bar.br().x + 4, bar.y - 6, 30, bar.height + 12)), 60);
  EXPECT_GT(ink(img, cv::Rect(bar.br().x + 34, bar.y, 30, bar.height)), 60);
}

TEST(Plot, TextThatDoesNotFitIsLeftOutNotWrapped) {
  cv::Mat img(20, 20, CV_8UC3, kPaper);
  verticalText(img, "far too long a label for this", {10, 10});
  EXPECT_EQ(ink(img, cv::Rect(0, 0, 20, 20)), 0);
}

}  // namespace
}  // namespace natlm::plot
