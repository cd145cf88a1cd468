// The modified edit distance (appendix 8.2), both readings, on small hand-made sequences.
#include <gtest/gtest.h>

#include "natlm/landmarks/edit_distance.hpp"

namespace natlm::landmarks {
namespace {

ColourBand band(float y, float u = 128.0f, float v = 128.0f, float width_deg = 5.0f) {
  ColourBand b;
  b.y = y; b.u = u; b.v = v;
  b.bearing_left_deg = width_deg;
  b.bearing_right_deg = 0.0f;
  return b;
}

// Distinct colours (pairwise |dY| >= 50, far beyond the threshold of 30).
const ColourBand R = band(50.0f), G = band(100.0f), B = band(150.0f), Y = band(200.0f);

using Pairs = std::vector<BandPair>;

struct Case {
  const char* name;
  std::vector<ColourBand> a, b;
  double distance;
  Pairs pairs;
};

std::vector<Case> cases() {
  return {
      {"identical", {R, G, B}, {R, G, B}, 0.0, {{0, 0}, {1, 1}, {2, 2}}},
      {"one deletion in A", {R, G, B}, {R, B}, 1.0, {{0, 0}, {2, 1}}},
      {"one deletion in B", {R, B}, {R, G, B}, 1.0, {{0, 0}, {1, 2}}},
      {"one deletion each side", {R, G, B}, {R, B, Y}, 2.0, {{0, 0}, {2, 1}}},
      {"empty A", {}, {R, G}, 2.0, {}},
      {"empty B", {R, G, B}, {}, 3.0, {}},
      {"both empty", {}, {}, 0.0, {}},
      {"nothing in common", {R, G}, {B, Y}, 4.0, {}},
  };
}

TEST(EditDistanceReport, HandMadeSequences) {
  for (const Case& c : cases()) {
    const MatchResult r = editDistanceReport(c.a, c.b, 30.0);
    EXPECT_EQ(r.distance, c.distance) << c.name;
    EXPECT_EQ(r.pairs, c.pairs) << c.name;
  }
}

TEST(MatchBands, HandMadeSequences) {
  for (const Case& c : cases()) {
    const MatchResult r = matchBands(c.a, c.b);
    EXPECT_DOUBLE_EQ(r.distance, c.distance) << c.name;  // equal colours cost 0
    EXPECT_EQ(r.pairs, c.pairs) << c.name;
  }
}

// Reversed order: any common ordered subsequence has length 1 (which one is a tie).
void expectOneColourPair(const MatchResult& r, const std::vector<ColourBand>& a, const std::vector<ColourBand>& b,
                         double distance) {
  ASSERT_EQ(r.pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(r.distance, distance);
  EXPECT_EQ(colourDistance(a[static_cast<std::size_t>(r.pairs[0].a)], b[static_cast<std::size_t>(r.pairs[0].b)]), 0.0f);
}

TEST(EditDistance, ReversedOrderKeepsOne) {
  const std::vector<ColourBand> a{R, G, B}, b{B, G, R}, a4{R, G, B, Y}, b4{Y, B, G, R};
  expectOneColourPair(matchBands(a, b), a, b, 4.0);
  expectOneColourPair(editDistanceReport(a, b, 30.0), a, b, 4.0);
  expectOneColourPair(matchBands(a4, b4), a4, b4, 6.0);
  expectOneColourPair(editDistanceReport(a4, b4, 30.0), a4, b4, 6.0);
}

TEST(MatchBands, ColourCostPrefersTheCloserColour) {
  // Both candidates are within the threshold of a; the report's equality test cannot tell them
  // apart, the colour cost takes the closer one.
  const ColourBand a = band(100.0f), near = band(104.0f), far = band(125.0f);
  MatchParams p;
  p.colour_cost = 1.0;
  const MatchResult clean = matchBands({a}, {near, far}, p);
  ASSERT_EQ(clean.pairs.size(), 1u);
  EXPECT_EQ(clean.pairs[0].b, 0);
  EXPECT_NEAR(clean.distance, 1.0 + 4.0 / 30.0, 1e-9);  // far deleted + colour cost of near
  // The report's recurrence prefers Dist_1 on ties: at e[1][2] it matches a with `far` (near deleted).
  const MatchResult report = editDistanceReport({a}, {near, far}, 30.0);
  ASSERT_EQ(report.pairs.size(), 1u);
  EXPECT_EQ(report.pairs[0].b, 1);
  EXPECT_EQ(report.distance, 1);
}

TEST(MatchBands, ThresholdDecidesSimilarity) {
  const ColourBand a = band(100.0f, 128.0f, 128.0f), b = band(110.0f, 138.0f, 138.0f);  // distance 30
  EXPECT_EQ(matchBands({a}, {b}).pairs.size(), 1u);
  MatchParams strict;
  strict.colour_threshold = 29.0;
  EXPECT_TRUE(matchBands({a}, {b}, strict).pairs.empty());
  EXPECT_TRUE(editDistanceReport({a}, {b}, 29.0).pairs.empty());
  EXPECT_EQ(editDistanceReport({a}, {b}, 29.0).distance, 2);
}

TEST(MatchBands, GateRejectsPairs) {
  // The gate forbids (0, 0): R must then match the second R of b.
  const MatchResult r = matchBands({R, G}, {R, R, G}, MatchParams{}, [](int i, int j) { return !(i == 0 && j == 0); });
  EXPECT_EQ(r.pairs, (Pairs{{0, 1}, {1, 2}}));
  EXPECT_DOUBLE_EQ(r.distance, 1.0);
}

TEST(MatchBands, WidthRatioRejectsVeryDifferentWidths) {
  MatchParams p;
  p.max_width_ratio = 2.0;
  EXPECT_TRUE(matchBands({band(100.0f, 128.0f, 128.0f, 2.0f)}, {band(100.0f, 128.0f, 128.0f, 9.0f)}, p).pairs.empty());
  EXPECT_EQ(matchBands({band(100.0f, 128.0f, 128.0f, 2.0f)}, {band(100.0f, 128.0f, 128.0f, 3.0f)}, p).pairs.size(), 1u);
}

TEST(EditDistanceReport, TakesADeletionBackWhenTheBandReappears) {
  // a = G R, b = R G: after R (b_1) is deleted against G (a_1), a_2 = R finds it in the run of
  // recently deleted b's and takes it back (Dist_2 = delta - 1).
  const MatchResult r = editDistanceReport({G, R}, {R, G}, 30.0);
  EXPECT_EQ(r.distance, 2);
  EXPECT_EQ(r.pairs.size(), 1u);
  EXPECT_TRUE(r.pairs[0].a < 2 && r.pairs[0].b < 2);
}

}  // namespace
}  // namespace natlm::landmarks
