// Edges and bands on hand-made horizon lines (appendix 8.1.1 steps 3-5).
#include <gtest/gtest.h>

#include "natlm/landmarks/bands.hpp"

namespace natlm::landmarks {
namespace {

// A one-row scan whose bearing is 10 - c degrees (left positive, decreasing to the right).
HorizonScan line(const std::vector<float>& ys, const std::vector<float>& us = {}) {
  HorizonScan s;
  const int n = static_cast<int>(ys.size());
  s.resize(1, n);
  for (int c = 0; c < n; ++c) {
    const auto k = static_cast<std::size_t>(c);
    s.bearing_deg[k] = 10.0f - static_cast<float>(c);
    s.y[k] = ys[k];
    s.u[k] = us.empty() ? 128.0f : us[k];
    s.v[k] = 128.0f;
    s.valid[k] = 1;
  }
  return s;
}

std::vector<float> steps(std::initializer_list<std::pair<int, float>> runs) {
  std::vector<float> v;
  for (auto [n, val] : runs) v.insert(v.end(), static_cast<std::size_t>(n), val);
  return v;
}

TEST(Bands, TwoSharpEdgesGiveThreeBands) {
  // Y: 6 x 100 | 7 x 200 | 7 x 100 with U 160 on the last stretch.
  auto ys = steps({{6, 100.0f}, {7, 200.0f}, {7, 100.0f}});
  auto us = steps({{13, 128.0f}, {7, 160.0f}});
  HorizonScan s = line(ys, us);
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> bands;
  ASSERT_EQ(ex.extract(s, bands), 3);
  ASSERT_EQ(ex.edges().size(), 2u);
  EXPECT_EQ(ex.edges()[0].col, 5);
  EXPECT_FLOAT_EQ(ex.edges()[0].strength, 100.0f);
  EXPECT_EQ(ex.edges()[1].col, 12);
  EXPECT_FLOAT_EQ(ex.edges()[1].strength, 132.0f);  // |dY| 100 + |dU| 32
  EXPECT_FLOAT_EQ(ex.edges()[1].bearing_deg, -2.5f);
  EXPECT_EQ(bands[0].first_col, 0);
  EXPECT_EQ(bands[0].last_col, 5);
  EXPECT_TRUE(bands[0].open_left);
  EXPECT_FALSE(bands[0].open_right);
  EXPECT_FALSE(bands[1].open_left);
  EXPECT_FALSE(bands[1].open_right);
  EXPECT_FLOAT_EQ(bands[1].bearing_left_deg, 4.5f);   // between columns 5 (5 deg) and 6 (4 deg)
  EXPECT_FLOAT_EQ(bands[1].bearing_right_deg, -2.5f); // between 12 (-2) and 13 (-3)
  EXPECT_FLOAT_EQ(bands[1].centreDeg(), 1.0f);
  EXPECT_FLOAT_EQ(bands[1].widthDeg(), 7.0f);
  EXPECT_FLOAT_EQ(bands[1].y, 200.0f);
  EXPECT_TRUE(bands[2].open_right);
  EXPECT_FLOAT_EQ(bands[2].u, 160.0f);
  EXPECT_FLOAT_EQ(bands[2].bearing_right_deg, -9.0f);  // the last column itself: open
}

TEST(Bands, BelowThresholdIsNoEdge) {
  auto ys = steps({{10, 100.0f}, {10, 129.0f}});  // 29 < 30
  HorizonScan s = line(ys);
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> bands;
  EXPECT_EQ(ex.extract(s, bands), 1);
  EXPECT_TRUE(ex.edges().empty());
  EXPECT_NEAR(bands[0].y, 114.5f, 1e-4f);
  // Exactly at the threshold (>= 30) is an edge.
  auto ys2 = steps({{10, 100.0f}, {10, 130.0f}});
  HorizonScan s2 = line(ys2);
  EXPECT_EQ(ex.extract(s2, bands), 2);
}

TEST(Bands, ThickEdgeBecomesOneAtItsStrongestPoint) {
  // Ramp 100 -> 135 -> 185 -> 200 across columns 5..8: gradients 35, 50, 15.
  std::vector<float> ys = steps({{6, 100.0f}});
  ys.push_back(135.0f);
  ys.push_back(185.0f);
  auto tail = steps({{12, 200.0f}});
  ys.insert(ys.end(), tail.begin(), tail.end());
  HorizonScan s = line(ys);
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> bands;
  ASSERT_EQ(ex.extract(s, bands), 2);
  ASSERT_EQ(ex.edges().size(), 1u);
  EXPECT_EQ(ex.edges()[0].col, 6);
  EXPECT_FLOAT_EQ(ex.edges()[0].strength, 50.0f);
  EXPECT_EQ(bands[0].last_col, 6);
  EXPECT_FLOAT_EQ(bands[0].y, 100.0f);   // column 6 (135) is left out: next to the edge
  EXPECT_EQ(bands[1].first_col, 7);
  EXPECT_FLOAT_EQ(bands[1].y, 200.0f);   // column 7 (185) is left out
}

TEST(Bands, NarrowBandsAreDroppedAsNoise) {
  auto ys = steps({{8, 100.0f}, {2, 250.0f}, {8, 100.0f}});
  HorizonScan s = line(ys);
  BandParams p;
  p.min_band_px = 4;
  BandExtractor ex(p);
  std::vector<ColourBand> bands;
  ASSERT_EQ(ex.extract(s, bands), 2);
  EXPECT_EQ(bands[0].last_col, 7);
  EXPECT_EQ(bands[1].first_col, 10);
  EXPECT_FALSE(bands[0].open_right);
  EXPECT_FALSE(bands[1].open_left);
  p.min_band_px = 2;
  BandExtractor ex2(p);
  EXPECT_EQ(ex2.extract(s, bands), 3);
  EXPECT_FLOAT_EQ(bands[1].y, 250.0f);
}

TEST(Bands, InvalidSamplesSplitBandsAndOpenThem) {
  auto ys = steps({{20, 100.0f}});
  HorizonScan s = line(ys);
  s.valid[9] = 0;
  s.valid[10] = 0;
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> bands;
  ASSERT_EQ(ex.extract(s, bands), 2);
  EXPECT_EQ(bands[0].last_col, 8);
  EXPECT_TRUE(bands[0].open_right);
  EXPECT_EQ(bands[1].first_col, 11);
  EXPECT_TRUE(bands[1].open_left);
}

TEST(Bands, MeanOverRowsOrCentreRow) {
  HorizonScan s;
  s.resize(3, 10);
  for (int c = 0; c < 10; ++c) {
    s.bearing_deg[static_cast<std::size_t>(c)] = static_cast<float>(-c);
    for (int r = 0; r < 3; ++r) {
      const auto i = s.at(r, c);
      s.y[i] = r == 0 ? 160.0f : 100.0f;
      s.u[i] = s.v[i] = 128.0f;
      s.valid[i] = 1;
    }
  }
  std::vector<ColourBand> bands;
  BandExtractor mean_rows(BandParams{});
  ASSERT_EQ(mean_rows.extract(s, bands), 1);
  EXPECT_FLOAT_EQ(bands[0].y, 120.0f);
  BandParams p;
  p.centre_row_only = true;
  BandExtractor centre(p);
  ASSERT_EQ(centre.extract(s, bands), 1);
  EXPECT_FLOAT_EQ(bands[0].y, 100.0f);
}

TEST(Bands, EmptyScanGivesNoBands) {
  HorizonScan s;
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> bands(3);
  EXPECT_EQ(ex.extract(s, bands), 0);
  EXPECT_TRUE(bands.empty());
}

}  // namespace
}  // namespace natlm::landmarks
