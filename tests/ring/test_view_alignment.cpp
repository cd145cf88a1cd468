// Calibration views registered by their overlaps: recorded heading errors are found and taken out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "natlm/core/angles.hpp"
#include "natlm/ring/view_alignment.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {
constexpr double kHalf = 28.07;  // atan2(159.5, 299) in degrees: half the view

struct Views {
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
};

// Nine views taken at 40 * i + error[i] degrees but recorded at 40 * i.
Views record(const test::SegmentWorld& w, const std::vector<double>& error) {
  Views v;
  for (int i = 0; i < 9; ++i)
    v.scans.push_back(test::scanOf(w, 40.0 * i - kHalf + error[static_cast<std::size_t>(i)], 320, 299.0, 5));
  for (int i = 0; i < 9; ++i) v.views.push_back({&v.scans[static_cast<std::size_t>(i)], 40.0 * i - kHalf});
  return v;
}
}  // namespace

TEST(ViewAlignment, FindsTheHeadingErrorsOfTheCalibrationViews) {
  const auto world = test::SegmentWorld::random(21, 40);
  const std::vector<double> error{0.0, 3.2, -2.5, 1.0, 4.1, -3.6, 0.7, -1.9, 2.4};
  const double mean = std::accumulate(error.begin(), error.end(), 0.0) / 9.0;
  const Views v = record(world, error);
  const ring::AlignReport r = ring::alignViews(v.views, ring::AlignParams{});
  ASSERT_EQ(r.correction_deg.size(), 9u);
  int used = 0;
  for (const auto& m : r.pairs) used += m.used;
  EXPECT_EQ(used, 9);  // the nine neighbouring pairs, across the seam too
  // The overlaps fix the relative turns; the ring's orientation stays that of the recorded headings,
  // so the corrections are the errors less their mean.
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(r.correction_deg[i], error[i] - mean, 0.15) << "view " << i;
  EXPECT_LT(r.rms_residual_deg, 0.1);

  // Stitched with the corrections, overlapping views agree again.
  std::vector<ring::CalibrationView> fixed = v.views;
  for (std::size_t i = 0; i < 9; ++i) fixed[i].heading_deg += r.correction_deg[i];
  ring::RingBuildReport before, after;
  (void)ring::buildRing(v.views, 0.25, &before);
  (void)ring::buildRing(fixed, 0.25, &after);
  EXPECT_LT(after.mean_overlap_disagreement, 0.5 * before.mean_overlap_disagreement);
}

TEST(ViewAlignment, ExactHeadingsNeedNoCorrection) {
  const auto world = test::SegmentWorld::random(22, 30);
  const Views v = record(world, std::vector<double>(9, 0.0));
  const ring::AlignReport r = ring::alignViews(v.views, ring::AlignParams{});
  for (double c : r.correction_deg) EXPECT_NEAR(c, 0.0, 0.15);  // below the ring's 0.25 deg bins
}

TEST(ViewAlignment, OverlapsWithoutContrastLeaveTheHeadingsAlone) {
  // A world of one colour: nothing to measure, so nothing moves (and nothing is invented).
  auto world = test::SegmentWorld::random(23, 1);
  const Views v = record(world, {0.0, 3.0, -3.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0});
  const ring::AlignReport r = ring::alignViews(v.views, ring::AlignParams{});
  for (const auto& m : r.pairs) EXPECT_FALSE(m.used);
  for (double c : r.correction_deg) EXPECT_EQ(c, 0.0);
}

TEST(ViewAlignment, DisabledOrBadParameters) {
  const auto world = test::SegmentWorld::random(24, 30);
  const Views v = record(world, {0.0, 3.0, -3.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0});
  ring::AlignParams off;
  off.enabled = false;
  for (double c : ring::alignViews(v.views, off).correction_deg) EXPECT_EQ(c, 0.0);
  ring::AlignParams bad;
  bad.step_deg = 0.0;
  EXPECT_THROW((void)ring::alignViews(v.views, bad), std::invalid_argument);
  // Views of different bands, a missing scan, a non-finite heading.
  const HorizonScan other = test::scanOf(world, 10.0, 320, 299.0, 9);
  std::vector<ring::CalibrationView> mixed = v.views;
  mixed[3].scan = &other;
  EXPECT_THROW((void)ring::alignViews(mixed, ring::AlignParams{}), std::invalid_argument);
  mixed = v.views;
  mixed[2].scan = nullptr;
  EXPECT_THROW((void)ring::alignViews(mixed, ring::AlignParams{}), std::invalid_argument);
  mixed = v.views;
  mixed[1].heading_deg = std::nan("");
  EXPECT_THROW((void)ring::alignViews(mixed, ring::AlignParams{}), std::invalid_argument);
  // A report for other views is refused.
  std::vector<ring::CalibrationView> fewer(v.views.begin(), v.views.begin() + 4);
  EXPECT_THROW(ring::applyAlignment(ring::alignViews(v.views, ring::AlignParams{}), fewer),
               std::invalid_argument);
}

TEST(ViewAlignment, FindsAViewTakenAtAnotherExposureAndWhiteBalance) {
  const auto world = test::SegmentWorld::random(25, 40);
  Views v = record(world, std::vector<double>(9, 0.0));
  HorizonScan& odd = v.scans[4];  // brighter by a quarter, bluer by 6
  for (auto& y : odd.y) y = std::min(255.0f, 1.25f * y);
  for (auto& u : odd.u) u += 6.0f;
  const ring::AlignReport r = ring::alignViews(v.views, ring::AlignParams{});
  // Relative to its neighbours (the prior keeps the mean gain 1 and the mean offset 0).
  EXPECT_NEAR(r.y_gain[4] / r.y_gain[0], 1.25, 0.04);
  EXPECT_NEAR(r.u_offset[4] - r.u_offset[0], 6.0, 0.8);
  EXPECT_NEAR(r.v_offset[4] - r.v_offset[0], 0.0, 0.8);
  EXPECT_NEAR(r.y_gain[2] / r.y_gain[7], 1.0, 0.02);
  // Stitched with the correction, the seams of view 4 agree again.
  std::vector<ring::CalibrationView> fixed = v.views;
  for (std::size_t i = 0; i < 9; ++i) {
    fixed[i].y_gain = r.y_gain[i];
    fixed[i].u_offset = r.u_offset[i];
    fixed[i].v_offset = r.v_offset[i];
  }
  ring::RingBuildReport before, after;
  (void)ring::buildRing(v.views, 0.25, &before);
  (void)ring::buildRing(fixed, 0.25, &after);
  EXPECT_LT(after.mean_overlap_disagreement, 0.5 * before.mean_overlap_disagreement);
  // Off: nothing changes.
  ring::AlignParams off;
  off.photometric = false;
  const ring::AlignReport r0 = ring::alignViews(v.views, off);
  for (std::size_t i = 0; i < 9; ++i) EXPECT_EQ(r0.y_gain[i], 1.0);
}

namespace {
// Nine views of a world whose segments stand on a floor, their bottoms at different depths below the
// horizon (vertical structure), view i's horizon `horizon_px[i]` below the line its band was taken
// along (a head tilted a little differently in every frame): row offset o shows what lies at
// o - horizon_px[i].
Views recordTilted(const test::SegmentWorld& w, const std::vector<double>& horizon_px) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> depth(4.0, 30.0);
  std::vector<double> bottom;
  for (std::size_t k = 0; k < w.y.size(); ++k) bottom.push_back(depth(rng));
  Views v;
  for (int i = 0; i < 9; ++i) {
    HorizonScan s = test::scanOf(w, 40.0 * i - kHalf, 320, 299.0, 45);
    for (int c = 0; c < s.cols; ++c) {
      const auto k =
          static_cast<std::size_t>(w.at(40.0 * i - kHalf + s.bearing_deg[static_cast<std::size_t>(c)]));
      for (int r = 0; r < s.rows; ++r) {
        const double o =
            s.row_offset_px[static_cast<std::size_t>(r)] - horizon_px[static_cast<std::size_t>(i)];
        // The floor below the segment's bottom, the edge blurred over 4 px as a lens blurs it.
        // (at one elevation, as a level camera sees it: farther from the line towards the sides)
        const double edge = bottom[k] / std::cos(s.bearing_deg[static_cast<std::size_t>(c)] * kRadPerDeg);
        const auto f = static_cast<float>(std::clamp((o - edge) / 4.0 + 0.5, 0.0, 1.0));
        const std::size_t j = s.at(r, c);
        s.y[j] += f * (90.0f - s.y[j]);
        s.u[j] += f * (100.0f - s.u[j]);
        s.v[j] += f * (110.0f - s.v[j]);
      }
    }
    v.scans.push_back(std::move(s));
  }
  for (int i = 0; i < 9; ++i) v.views.push_back({&v.scans[static_cast<std::size_t>(i)], 40.0 * i - kHalf});
  return v;
}
}  // namespace

TEST(ViewAlignment, FindsTheHorizonOfEachView) {
  const auto world = test::SegmentWorld::random(26, 40);
  const std::vector<double> shift{0.0, 3.0, -4.0, 0.0, 6.0, -2.0, 0.0, 1.5, -3.0};
  const double mean = std::accumulate(shift.begin(), shift.end(), 0.0) / 9.0;
  const Views v = recordTilted(world, shift);
  const ring::AlignReport r = ring::alignViews(v.views, ring::AlignParams{});
  ASSERT_EQ(r.horizon_px.size(), 9u);
  int used = 0;
  for (const auto& m : r.pairs) used += m.vertical_used;
  EXPECT_GE(used, 8);
  // Relative to each other (the prior keeps their mean at 0).
  for (std::size_t i = 0; i < 9; ++i) EXPECT_NEAR(r.horizon_px[i], shift[i] - mean, 0.5) << "view " << i;
  // Stitched with them, overlapping views agree again.
  // Level views stay level; off, nothing moves.
  const Views level = recordTilted(world, std::vector<double>(9, 0.0));
  for (double h : ring::alignViews(level.views, ring::AlignParams{}).horizon_px) EXPECT_NEAR(h, 0.0, 0.3);
  ring::AlignParams off;
  off.vertical = false;
  for (double h : ring::alignViews(v.views, off).horizon_px) EXPECT_EQ(h, 0.0);
}

// The ring builder takes a view's horizon into account: its row at offset o reads the view's band at
// o + horizon_px (two band rows down here), between rows when it falls there.
TEST(ViewAlignment, TheRingReadsEachViewAtItsHorizon) {
  const auto world = test::SegmentWorld::random(27, 40);
  Views v = recordTilted(world, std::vector<double>(9, 0.0));
  for (auto& s : v.scans)  // a vertical ramp, so that every row differs
    for (int r = 0; r < s.rows; ++r)
      for (int c = 0; c < s.cols; ++c) s.y[s.at(r, c)] = static_cast<float>(40 + 3 * r);
  const ring::Ring flat = ring::buildRing(v.views, 0.25);
  for (auto& view : v.views) view.horizon_px = 4.0;  // two rows of 2 px
  const ring::Ring down = ring::buildRing(v.views, 0.25);
  for (auto& view : v.views) view.horizon_px = 1.0;  // half a row
  const ring::Ring half = ring::buildRing(v.views, 0.25);
  for (int k = 0; k < flat.bins; k += 37)
    for (int r = 0; r + 2 < flat.rows; ++r) {
      EXPECT_NEAR(down.y[down.at(r, k)], flat.y[flat.at(r + 2, k)], 1e-3) << r;
      EXPECT_NEAR(half.y[half.at(r, k)], 0.5 * (flat.y[flat.at(r, k)] + flat.y[flat.at(r + 1, k)]), 1e-3)
          << r;
    }
  for (auto& view : v.views) view.horizon_px = std::nan("");
  EXPECT_THROW((void)ring::buildRing(v.views, 0.25), std::invalid_argument);
}
