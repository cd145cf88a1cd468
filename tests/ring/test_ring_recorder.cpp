// Calibrating on the robot: the recorder keeps the frames, names the arcs still to record, refuses
// frames it cannot use, and builds the ring natlm ring build would.
#include <gtest/gtest.h>

#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/ring/ring_recorder.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {
const double kHalfFov = std::atan2(159.5, 299.0) * kDegPerRad;  // 28.1 deg: half of what a frame sees

ring::RecorderParams unaligned() {
  ring::RecorderParams p;
  p.align.enabled = false;
  return p;
}
}  // namespace

TEST(RingRecorder, BuildsTheRingOfBuildRingFromTheSameFrames) {
  const auto world = test::SegmentWorld::random(3, 25);
  std::vector<HorizonScan> scans;
  for (int i = 0; i < 9; ++i) scans.push_back(test::scanOf(world, 40.0 * i - kHalfFov, 320, 299.0, 5));
  for (const bool align : {false, true}) {
    ring::RecorderParams p;
    p.align.enabled = align;
    ring::RingRecorder rec(p);
    std::vector<ring::CalibrationView> views;
    for (int i = 0; i < 9; ++i) {
      // Recorded headings a little off, as when the robot is turned by hand.
      const double recorded = 40.0 * i - kHalfFov + (i % 3 - 1) * 0.7;
      ASSERT_EQ(rec.add(scans[static_cast<std::size_t>(i)], recorded), "");
      views.push_back({&scans[static_cast<std::size_t>(i)], recorded});
    }
    if (align) ring::applyAlignment(ring::alignViews(views, p.align), views);
    const ring::Ring expected = ring::buildRing(views, 0.25);
    ring::AlignReport got;
    const ring::Ring ring = rec.build(nullptr, &got);
    EXPECT_EQ(got.correction_deg.size(), align ? 9u : 0u);
    ASSERT_EQ(ring.bins, expected.bins);
    EXPECT_EQ(ring.y, expected.y);
    EXPECT_EQ(ring.u, expected.u);
    EXPECT_EQ(ring.v, expected.v);
    EXPECT_EQ(ring.weight, expected.weight);
  }
}

TEST(RingRecorder, NamesTheArcsStillToRecordAndWhereToTurn) {
  const auto world = test::SegmentWorld::random(4, 25);
  ring::RingRecorder rec(unaligned());
  EXPECT_TRUE(std::isnan(rec.nextHeadingDeg()));
  const ring::Coverage none = rec.coverage();
  ASSERT_EQ(none.missing.size(), 1u);
  EXPECT_DOUBLE_EQ(none.missing.front().width_deg, 360.0);
  // Four frames 90 degrees apart see 4 x 56.2 degrees and leave four arcs of 33.8 degrees.
  std::vector<HorizonScan> scans;
  for (int i = 0; i < 4; ++i) scans.push_back(test::scanOf(world, 90.0 * i, 320, 299.0, 3));
  for (int i = 0; i < 4; ++i) ASSERT_EQ(rec.add(scans[static_cast<std::size_t>(i)], 90.0 * i), "");
  const ring::Coverage c = rec.coverage();
  EXPECT_EQ(c.frames, 4);
  EXPECT_NEAR(c.covered_deg, 4 * 2 * kHalfFov, 3.0);  // (each frame also reaches the bins beside its edges)
  ASSERT_EQ(c.missing.size(), 4u);
  for (const auto& arc : c.missing) {
    EXPECT_NEAR(arc.width_deg, 90.0 - 2 * kHalfFov, 1.0);
    // Each arc lies between two frames: it starts where the frame before it stops seeing.
    const double start = std::fmod(arc.from_deg - kHalfFov + 360.0, 90.0);
    EXPECT_TRUE(start < 1.0 || start > 89.0) << arc.from_deg;
  }
  // The next heading to record centres the view on a gap (45 + 90 k); recording it closes that gap.
  const double next = rec.nextHeadingDeg();
  EXPECT_NEAR(std::fmod(next + 45.0, 90.0), 0.0, 1.0) << next;
  const HorizonScan more = test::scanOf(world, next, 320, 299.0, 3);
  ASSERT_EQ(rec.add(more, next), "");
  EXPECT_EQ(rec.coverage().missing.size(), 3u);
  rec.clear();
  EXPECT_EQ(rec.frames(), 0);
  EXPECT_THROW((void)rec.build(), std::logic_error);
}

TEST(RingRecorder, RefusesFramesItCannotUseAndStaysAsItWas) {
  const auto world = test::SegmentWorld::random(5, 25);
  ring::RecorderParams p = unaligned();
  p.max_frames = 2;
  ring::RingRecorder rec(p);
  const HorizonScan good = test::scanOf(world, 10.0, 320, 299.0, 3);
  ASSERT_EQ(rec.add(good, 10.0), "");
  auto refused = [&](const HorizonScan& s, double heading, const char* what) {
    const std::string why = rec.add(s, heading);
    EXPECT_NE(why.find(what), std::string::npos) << "got: '" << why << "'";
    EXPECT_EQ(rec.frames(), 1);
  };
  refused(good, std::nan(""), "heading");
  refused(HorizonScan{}, 50.0, "empty");
  HorizonScan nan = good;
  nan.y[7] = std::nanf("");
  refused(nan, 50.0, "not finite");
  HorizonScan torn = good;
  torn.u.pop_back();
  refused(torn, 50.0, "do not match");
  refused(test::scanOf(world, 50.0, 320, 299.0, 5), 50.0, "differs from the first frame");
  HorizonScan hidden = good;
  std::fill(hidden.valid.begin(),
            hidden.valid.begin() + static_cast<std::ptrdiff_t>(hidden.valid.size() * 4 / 5), 0);
  refused(hidden, 50.0, "usable");
  ASSERT_EQ(rec.add(test::scanOf(world, 50.0, 320, 299.0, 3), 50.0), "");
  const std::string full = rec.add(test::scanOf(world, 90.0, 320, 299.0, 3), 90.0);
  EXPECT_NE(full.find("full"), std::string::npos) << full;
  EXPECT_EQ(rec.frames(), 2);
  ring::RecorderParams odd;
  odd.resolution_deg = 0.7;  // does not divide 360
  EXPECT_THROW(ring::RingRecorder{odd}, std::invalid_argument);
}

TEST(RingRecorder, NamesAFrameThatMatchesNoneOfItsNeighbours) {
  // Nine frames of one world, and frame 4 of another (something moved through it): registration
  // measures no overlap of frame 4, and unmatchedViews names it, and only it.
  const auto world = test::SegmentWorld::random(6, 25), other = test::SegmentWorld::random(60, 25);
  ring::RingRecorder rec;
  for (int i = 0; i < 9; ++i) {
    const double h = 40.0 * i - kHalfFov;
    ASSERT_EQ(rec.add(test::scanOf(i == 4 ? other : world, h, 320, 299.0, 5), h), "");
  }
  ring::AlignReport ar;
  (void)rec.build(nullptr, &ar);
  EXPECT_EQ(ring::unmatchedViews(ar), std::vector<int>{4});
  // By hand: a view with no overlap at all is not named; one with a single good pair is not either.
  ring::AlignReport hand;
  hand.correction_deg.assign(6, 0.0);  // view 5 overlaps nothing
  hand.pairs = {{0, 1, 0.0, 0.9, 10.0, true},
                {1, 2, 0.0, 0.2, 10.0, false},
                {2, 3, 0.0, 0.1, 10.0, false},
                {3, 4, 0.0, 0.8, 10.0, true}};
  EXPECT_EQ(ring::unmatchedViews(hand), std::vector<int>{2});
  EXPECT_TRUE(ring::unmatchedViews(ring::AlignReport{}).empty());
}
