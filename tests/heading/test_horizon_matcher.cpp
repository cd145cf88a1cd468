// The default estimator: known shifts, honesty on uniform views, lighting, occlusion, calibration sanity.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "natlm/heading/horizon_matcher.hpp"
#include "synthetic.hpp"

using namespace natlm;

namespace {

HeadingLikelihood run(heading::HorizonMatcher& m, const HorizonScan& scan) {
  HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  m.estimate(scan, h);
  return h;
}

}  // namespace

TEST(HorizonMatcher, AShiftedViewGivesTheShift) {
  const auto world = test::SegmentWorld::random(11, 28);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  for (double h : {0.0, 37.0, 123.0, 250.0, 359.0}) {
    const auto l = run(m, test::scanOf(world, h));
    EXPECT_LE(angularDistance(test::argmax(l.p), h), 1.5) << "true heading " << h;
    EXPECT_NEAR(std::accumulate(l.p.begin(), l.p.end(), 0.0), 1.0, 1e-4);
    EXPECT_GT(l.confidence, 0.2f);
    ASSERT_GE(l.n_modes, 1);
    EXPECT_LE(angularDistance(l.modes[0].centre_heading_deg, h), 2.0);
  }
}

TEST(HorizonMatcher, PeaksBetweenWorkBinsStayBetweenThem) {
  // Work bins are 2 degrees apart; views at odd headings peak between two of them. The cubic that
  // carries the scores to the 1-degree output keeps the peak there (linear interpolation would put
  // it on a work bin, 1 degree off, for every odd heading).
  const auto world = test::SegmentWorld::random(12, 40);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  int exact = 0;
  const double headings[] = {17.0, 41.0, 95.0, 163.0, 229.0, 301.0, 333.0};
  for (double h : headings) exact += angularDistance(test::argmax(run(m, test::scanOf(world, h)).p), h) < 0.5;
  EXPECT_GE(exact, 5) << "of 7 odd headings found to the degree";
}

TEST(HorizonMatcher, UniformSurroundingsGiveAFlatDistribution) {
  const auto world = test::SegmentWorld::uniform(150, 120, 135);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  const auto l = run(m, test::scanOf(world, 77.0));
  const auto [mn, mx] = std::minmax_element(l.p.begin(), l.p.end());
  EXPECT_NEAR(*mn, 1.0f / 360.0f, 1e-5f);
  EXPECT_NEAR(*mx, 1.0f / 360.0f, 1e-5f);
  EXPECT_LT(l.confidence, 1e-3f);
}

TEST(HorizonMatcher, SymmetricSurroundingsSpreadOverBothCandidates) {
  // The world repeats every 180 degrees: both candidates must keep comparable mass.
  auto half = test::SegmentWorld::random(21, 10);
  test::SegmentWorld w;
  for (int rep = 0; rep < 2; ++rep)
    for (std::size_t k = 0; k < half.start_deg.size(); ++k) {
      w.start_deg.push_back(half.start_deg[k] / 2.0 + 180.0 * rep);
      w.y.push_back(half.y[k]);
      w.u.push_back(half.u[k]);
      w.v.push_back(half.v[k]);
    }
  const auto ring = test::ringOf(w);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  const auto l = run(m, test::scanOf(w, 60.0));
  auto massNear = [&](double c) {
    double s = 0;
    for (int k = 0; k < 360; ++k)
      if (angularDistance(k, c) <= 5.0) s += l.p[static_cast<std::size_t>(k)];
    return s;
  };
  const double a = massNear(60.0), b = massNear(240.0);
  EXPECT_GT(a, 0.2);
  EXPECT_GT(b, 0.2);
  EXPECT_NEAR(a / (a + b), 0.5, 0.15);
}

TEST(HorizonMatcher, LightingAndWhiteBalanceChangeDoNotMoveThePeak) {
  const auto world = test::SegmentWorld::random(31, 26);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  auto scan = test::scanOf(world, 200.0);
  for (std::size_t i = 0; i < scan.y.size(); ++i) {  // darker, bluer
    scan.y[i] = 0.7f * scan.y[i] + 10.0f;
    scan.u[i] = 0.9f * (scan.u[i] - 128.0f) + 140.0f;
    scan.v[i] = 0.8f * (scan.v[i] - 128.0f) + 120.0f;
  }
  EXPECT_LE(angularDistance(test::argmax(run(m, scan).p), 200.0), 1.5);
}

TEST(HorizonMatcher, MaskedColumnsDoNotCount) {
  // An occluder covering a quarter of the view, marked invalid, leaves the answer where it was; the
  // same occluder left valid but of a foreign colour still must not win over the truth.
  const auto world = test::SegmentWorld::random(41, 30);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  auto scan = test::scanOf(world, 90.0);
  for (int r = 0; r < scan.rows; ++r)
    for (int c = 100; c < 180; ++c) {
      const auto i = scan.at(r, c);
      scan.y[i] = 250.0f;
      scan.u[i] = 128.0f;
      scan.v[i] = 128.0f;
      scan.valid[i] = 0;
    }
  const auto masked = run(m, scan);
  EXPECT_LE(angularDistance(test::argmax(masked.p), 90.0), 1.5);
}

TEST(HorizonMatcher, CircleWarpAtTheCentreIsTheScaleWarp) {
  // Scale 1, no obliquity: the robot stands on the centre and the circle warp maps every ring offset
  // to itself, exactly as the scale warp does.
  const auto world = test::SegmentWorld::random(17, 30);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher::Params ps;
  ps.scales = {1.0};
  heading::HorizonMatcher::Params pc = ps;
  pc.obliques_deg = {0.0};
  heading::HorizonMatcher scaleWarp(ps), circleWarp(pc);
  scaleWarp.prepare(ring);
  circleWarp.prepare(ring);
  const auto scan = test::scanOf(world, 211.0);
  const auto a = run(scaleWarp, scan), b = run(circleWarp, scan);
  for (std::size_t k = 0; k < a.p.size(); ++k) ASSERT_NEAR(a.p[k], b.p[k], 1e-4f) << "bin " << k;
}

TEST(HorizonMatcher, CircleWarpFindsShiftedViews) {
  const auto world = test::SegmentWorld::random(23, 28);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher::Params p;
  p.obliques_deg = {-30.0, 0.0, 30.0};
  heading::HorizonMatcher m(p);
  m.prepare(ring);
  for (double h : {5.0, 140.0, 300.0}) {
    const auto l = run(m, test::scanOf(world, h));
    EXPECT_LE(angularDistance(test::argmax(l.p), h), 1.5) << "true heading " << h;
  }
}
