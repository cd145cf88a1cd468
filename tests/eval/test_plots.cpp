// Plots: layout, the truth line where the truth is, a missing image degrades to a grey box.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "fixture.hpp"
#include "natlm/core/error.hpp"
#include "natlm/dataset/dataset.hpp"
#include "natlm/eval/plots.hpp"

namespace natlm::eval {
namespace {

constexpr int kTitle = 28;  // the frame plot's title strip over the image, pixels
constexpr int kLeft = 58;   // a distribution panel's data area starts this far from the left

struct PlotFixture {
  test::TempDir dir;
  dataset::Dataset ds;
  ResultsFile results;
  std::vector<HeadingScores> scores;
  PlotFixture() {
    dir.write("dataset.yml", test::datasetYml(true, false));
    dir.write("frames.csv",
              "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
              "images/a.png,0,12,31,12,0,0,90,0,0,90\n"
              "images/missing.png,0,12,31,12,0,0,90,0,0,270\n");
    std::filesystem::create_directories(dir.file("images"));
    cv::imwrite(dir.file("images/a.png"), cv::Mat(24, 32, CV_8UC3, cv::Scalar(40, 160, 40)));
    ds = dataset::loadDataset(dir.str());
    for (const char* img : {"images/a.png", "images/missing.png"}) {
      ResultRecord r;
      r.image = img;
      r.method = "m";
      r.likelihood.assign(360, 0.5 / 359.0);
      r.likelihood[90] = 0.5;
      results.records.push_back(r);
    }
    scores.push_back(scoreHeading(ds, results, "m"));
  }
};

TEST(Plots, FramePlotLayoutAndTruthLine) {
  PlotFixture f;
  PlotStyle st;
  std::string warning;
  const cv::Mat img = renderFramePlot(f.ds, f.ds.frames[0], f.results, f.scores, warning, st);
  EXPECT_TRUE(warning.empty()) << warning;
  ASSERT_EQ(img.type(), CV_8UC3);
  // Title strip (kTitle px) + image scaled 720/32 = 22.5 -> 540 px high + one panel.
  EXPECT_EQ(img.cols, st.width_px);
  EXPECT_EQ(img.rows, kTitle + 540 + st.panel_height_px);
  // The truth (90 deg) is a red vertical line a quarter of the way across the plot area [kLeft, 710].
  const int x = static_cast<int>(std::lround(kLeft + 90.0 / 360.0 * (st.width_px - 10.0 - kLeft)));
  const cv::Vec3b px = img.at<cv::Vec3b>(kTitle + 540 + st.panel_height_px / 2, x);
  EXPECT_GT(px[2], 180);
  EXPECT_LT(px[0], 60);
  EXPECT_LT(px[1], 60);
  // The camera image is in the top part (green, as written).
  const cv::Vec3b cam = img.at<cv::Vec3b>(kTitle + 100, 100);
  EXPECT_EQ(cam, cv::Vec3b(40, 160, 40));
}

TEST(Plots, TheDetectorsBoxesAreDrawnOnTheFrame) {
  // A box over pixels 8..15 x 4..11 of the 32 x 24 image: its edge red at 22.5 px per pixel, its
  // inside still the image's green.
  PlotFixture f;
  dataset::FrameRecord frame = f.ds.frames[0];
  frame.occluders.push_back(ImageBox{8.0f, 4.0f, 15.0f, 11.0f});
  std::string warning;
  const PlotStyle st;
  const cv::Mat img = renderFramePlot(f.ds, frame, f.results, f.scores, warning, st);
  const double s = 22.5;
  const cv::Vec3b edge = img.at<cv::Vec3b>(kTitle + static_cast<int>(std::lround(4.0 * s)),
                                           static_cast<int>(std::lround(12.0 * s)));
  EXPECT_GT(edge[2], 180) << "the box's top edge";
  EXPECT_LT(edge[1], 60);
  EXPECT_EQ(img.at<cv::Vec3b>(kTitle + static_cast<int>(8.0 * s), static_cast<int>(12.0 * s)),
            cv::Vec3b(40, 160, 40));
}

TEST(Plots, MissingImageGivesAWarningAndAGreyBox) {
  PlotFixture f;
  std::string warning;
  const cv::Mat img = renderFramePlot(f.ds, f.ds.frames[1], f.results, f.scores, warning);
  EXPECT_NE(warning.find("missing.png"), std::string::npos) << warning;
  EXPECT_EQ(img.at<cv::Vec3b>(kTitle + 300, 600), cv::Vec3b(170, 170, 170));
}

TEST(Plots, FramesToPlotAndNames) {
  PlotFixture f;
  EXPECT_EQ(framesToPlot(f.ds, f.scores, 12).size(), 2u);
  EXPECT_EQ(framesToPlot(f.ds, f.scores, 1).size(), 1u);
  EXPECT_EQ(framePlotName(3, "images/frame 0001.png"), "003_frame_0001.png");
}

// One row, one-degree bins: bearings [0, 180) red, [180, 360) blue.
ring::Ring halfRedRing() {
  ring::Ring r;
  r.resolution_deg = 1.0;
  r.bins = 360;
  r.rows = 1;
  r.row_offset_px = {0.0f};
  for (int k = 0; k < 360; ++k) {
    // YUV of BGR (0, 0, 255) and (255, 0, 0), full-range BT.601
    r.y.push_back(k < 180 ? 76.245f : 29.07f);
    r.u.push_back(k < 180 ? 84.97f : 255.5f);
    r.v.push_back(k < 180 ? 255.5f : 107.27f);
  }
  r.weight.assign(360, 1.0f);
  return r;
}

TEST(Plots, RingStripsShowTheRingAtTheTruthAndAtTheArgmax) {
  PlotFixture f;
  const PlotStyle st;
  const ring::Ring ring = halfRedRing();
  std::string warning;
  const cv::Mat plain = renderFramePlot(f.ds, f.ds.frames[1], f.results, f.scores, warning, st);
  const cv::Mat img = renderFramePlot(f.ds, f.ds.frames[1], f.results, f.scores, warning, st, &ring);
  constexpr int kStrip = 16 + 36;  // caption + strip
  ASSERT_EQ(img.rows, plain.rows + 2 * kStrip);
  const int truthRow = kTitle + 540 + 16 + 18,
            argmaxRow = kTitle + 540 + kStrip + st.panel_height_px + 16 + 18;
  // Frame 1: truth 270 (blue side), argmax 90 (red side); the camera spans about +-28 degrees.
  for (int x : {5, 360, 715}) {
    const cv::Vec3b t = img.at<cv::Vec3b>(truthRow, x), a = img.at<cv::Vec3b>(argmaxRow, x);
    EXPECT_GT(t[0], 200) << x;
    EXPECT_LT(t[2], 60) << x;
    EXPECT_GT(a[2], 200) << x;
    EXPECT_LT(a[0], 60) << x;
  }
}

TEST(Plots, AFrameWithoutTruthShowsTheRingAtItsTwoBestModes) {
  // No ground truth: no truth line and no strip at the truth, but the ring at the argmax and at the
  // runner-up, so a person can tell which of the two the view is.
  PlotFixture f;
  f.dir.write("frames.csv",
              "image,u0,v0,u1,v1,x,y,heading_deg,pitch_deg,roll_deg,centre_heading_deg\n"
              "images/a.png,0,12,31,12,,,,,,\n");
  f.ds = dataset::loadDataset(f.dir.str());
  auto& p = f.results.records[0].likelihood;
  p.assign(360, 0.2 / 358.0);
  p[90] = 0.5;
  p[270] = 0.3;  // the runner-up
  f.scores = {scoreHeading(f.ds, f.results, "m")};
  ASSERT_EQ(f.scores[0].unscored.size(), 1u);
  EXPECT_EQ(framesToPlot(f.ds, f.scores, 5).size(), 1u);
  const PlotStyle st;
  const ring::Ring ring = halfRedRing();
  std::string warning;
  const cv::Mat img = renderFramePlot(f.ds, f.ds.frames[0], f.results, f.scores, warning, st, &ring);
  constexpr int kStrip = 16 + 36;
  ASSERT_EQ(img.rows, kTitle + 540 + st.panel_height_px + 2 * kStrip);
  const int argmaxRow = kTitle + 540 + st.panel_height_px + 16 + 18, secondRow = argmaxRow + kStrip;
  for (int x : {5, 360, 715}) {
    EXPECT_GT(img.at<cv::Vec3b>(argmaxRow, x)[2], 200) << x;  // 90 deg: the red half
    EXPECT_GT(img.at<cv::Vec3b>(secondRow, x)[0], 200) << x;  // 270 deg: the blue half
  }
  // No red truth line in the panel.
  const int panelMid = kTitle + 540 + st.panel_height_px / 2;
  for (int x = kLeft; x < st.width_px - 10; ++x) {
    const cv::Vec3b px = img.at<cv::Vec3b>(panelMid, x);
    EXPECT_FALSE(px[2] > 180 && px[0] < 60 && px[1] < 60) << "red at column " << x;
  }
}

TEST(Plots, ASummaryWithNothingScoredSaysSo) {
  // Frames without ground truth only: the summary carries a red note where the curves would be.
  PlotFixture f;
  const cv::Mat scored = renderSummaryPlot(f.scores);
  f.dir.write("frames.csv", "image,u0,v0,u1,v1\nimages/a.png,0,12,31,12\n");
  f.ds = dataset::loadDataset(f.dir.str());
  f.scores = {scoreHeading(f.ds, f.results, "m")};
  ASSERT_TRUE(f.scores[0].frames.empty());
  const cv::Mat none = renderSummaryPlot(f.scores);
  auto reddish = [](const cv::Mat& img) {
    int n = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
        n += p[2] > 180 && p[0] < 90 && p[1] < 90;
      }
    return n;
  };
  EXPECT_GT(reddish(none), reddish(scored) + 100);
}

TEST(Plots, MissesToPlotTakesTheMissesOfTheFirstMethod) {
  PlotFixture f;
  const auto misses = missesToPlot(f.ds, f.scores, 12);
  ASSERT_EQ(misses.size(), 1u);  // frame 0 (truth 90) is a hit, frame 1 (truth 270) a miss
  EXPECT_EQ(misses[0]->image, "images/missing.png");
  EXPECT_TRUE(missesToPlot(f.ds, f.scores, 0).empty());
  EXPECT_TRUE(missesToPlot(f.ds, {}, 12).empty());
}

// Pixels unlike the white paper in a region, and pixels of a legend's box colour.
int inkIn(const cv::Mat& img, const cv::Rect& r, const cv::Vec3b& paper = {255, 255, 255}) {
  int n = 0;
  for (int y = r.y; y < r.br().y; ++y)
    for (int x = r.x; x < r.br().x; ++x) n += img.at<cv::Vec3b>(y, x) != paper;
  return n;
}

TEST(Plots, EachPanelHasATitleAxisLabelsAndALegendOfItsMarks) {
  PlotFixture f;
  const PlotStyle st;
  std::string warning;
  const cv::Mat img = renderFramePlot(f.ds, f.ds.frames[0], f.results, f.scores, warning, st);
  const int y0 = kTitle + 540, h = st.panel_height_px, w = st.width_px;
  EXPECT_GT(inkIn(img, cv::Rect(kLeft, y0 + 2, 200, 14)), 100) << "title";
  EXPECT_GT(inkIn(img, cv::Rect(w / 3, y0 + h - 16, w / 3, 16)), 60) << "x-axis label under the ticks";
  EXPECT_GT(inkIn(img, cv::Rect(0, y0 + 60, 20, h - 100)), 40) << "y-axis label left of the ticks";
  // The legend's box at the top right, holding the truth's red and the argmax's green.
  const cv::Rect legend(w / 2, y0 + 14, w / 2 - 10, 28);
  EXPECT_GT(static_cast<int>(legend.area()) - inkIn(img, legend, {248, 248, 248}), 1500) << "legend box";
  int red = 0, green = 0;
  for (int y = legend.y; y < legend.br().y; ++y)
    for (int x = legend.x; x < legend.br().x; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      red += p[2] > 180 && p[1] < 60 && p[0] < 60;
      green += p[1] > 130 && p[2] < 60 && p[0] < 60;
    }
  EXPECT_GT(red, 20) << "truth in the legend";
  EXPECT_GT(green, 10) << "argmax in the legend";
  // The title strip over the image: the image's name and the horizon's legend.
  EXPECT_GT(inkIn(img, cv::Rect(0, 0, w / 3, kTitle)), 100);
  EXPECT_GT(
      static_cast<int>(w / 3 * kTitle) - inkIn(img, cv::Rect(2 * w / 3, 0, w / 3, kTitle), {248, 248, 248}),
      1000);
}

TEST(Plots, TheSummaryHasTitlesAxisLabelsAndLegends) {
  PlotFixture f;
  const cv::Mat img = renderSummaryPlot(f.scores);
  const int half = img.cols / 2;
  for (const int x0 : {0, half}) {
    EXPECT_GT(inkIn(img, cv::Rect(x0 + 58, 4, 200, 18)), 100) << "title at " << x0;
    EXPECT_GT(inkIn(img, cv::Rect(x0 + 100, img.rows - 18, half - 200, 18)), 60) << "x label at " << x0;
    EXPECT_GT(inkIn(img, cv::Rect(x0, 100, 26, 160)), 40) << "y label at " << x0;
  }
  // The reliability legend at the data area's top left: its box colour and the method's colour.
  const cv::Rect legend(half + 60, 32, 180, 36);
  EXPECT_GT(static_cast<int>(legend.area()) - inkIn(img, legend, {248, 248, 248}), 1500);
}

TEST(Plots, SummaryWritesAPng) {
  PlotFixture f;
  const cv::Mat img = renderSummaryPlot(f.scores);
  EXPECT_EQ(img.cols, 960);
  EXPECT_EQ(img.rows, 360);
  writePng(f.dir.file("summary.png"), img);
  const cv::Mat back = cv::imread(f.dir.file("summary.png"));
  EXPECT_EQ(back.size(), img.size());
  EXPECT_THROW(writePng("/nonexistent/dir/x.png", img), InputError);
}

}  // namespace
}  // namespace natlm::eval
