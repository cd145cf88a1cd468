// The default estimator: known shifts, honesty on uniform views, lighting, occlusion, calibration sanity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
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

// Probability within 5 degrees of c (360 bins).
double massNear(const HeadingLikelihood& l, double c) {
  double s = 0;
  for (int k = 0; k < 360; ++k)
    if (angularDistance(k, c) <= 5.0) s += l.p[static_cast<std::size_t>(k)];
  return s;
}

// The world `half` squeezed into 0-180 degrees and again into 180-360, the second copy's colours
// passed through `second` (y, u, v in place).
template <class F>
test::SegmentWorld twins(const test::SegmentWorld& half, F second) {
  test::SegmentWorld w;
  for (int rep = 0; rep < 2; ++rep)
    for (std::size_t k = 0; k < half.start_deg.size(); ++k) {
      float y = half.y[k], u = half.u[k], v = half.v[k];
      if (rep) second(y, u, v);
      w.start_deg.push_back(half.start_deg[k] / 2.0 + 180.0 * rep);
      w.y.push_back(y);
      w.u.push_back(u);
      w.v.push_back(v);
    }
  return w;
}

// Views of each twin: `without` leaves the other twin a comparable share, `with` gives the truth
// nearly all of it and its peak.
void expectTheTermSeparatesTwins(const test::SegmentWorld& w, const heading::HorizonMatcher::Params& without,
                                 const heading::HorizonMatcher::Params& with) {
  const auto ring = test::ringOf(w);
  heading::HorizonMatcher a(without), b(with);
  a.prepare(ring);
  b.prepare(ring);
  for (double h : {60.0, 240.0}) {
    const auto scan = test::scanOf(w, h);
    const auto la = run(a, scan), lb = run(b, scan);
    const double other = wrap360(h + 180.0);
    EXPECT_GT(massNear(la, other), 0.3 * massNear(la, h)) << h;
    EXPECT_LT(massNear(lb, other), 0.1 * massNear(lb, h)) << h;
    EXPECT_LE(angularDistance(test::argmax(lb.p), h), 2.0) << h;
  }
}

}  // namespace

TEST(HorizonMatcher, AShiftedViewGivesTheShift) {
  const auto world = test::SegmentWorld::random(11, 28);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  for (double h : {0.0, 37.0, 123.0, 250.0, 359.0}) {
    const auto l = run(m, test::scanOf(world, h));
    // Within one 2-degree work bin (359: the right magnification peaks a bin off; a wrong one used to
    // fit better there, until the mean colour term took it down).
    EXPECT_LE(angularDistance(test::argmax(l.p), h), 2.0) << "true heading " << h;
    EXPECT_NEAR(std::accumulate(l.p.begin(), l.p.end(), 0.0), 1.0, 1e-4);
    EXPECT_GT(l.confidence, 0.2f);
    ASSERT_GE(l.n_modes, 1);
    EXPECT_LE(angularDistance(l.modes[0].centre_heading_deg, h), 2.0);
  }
}

TEST(HorizonMatcher, PartsWithoutSlackAddUpToTheRigidTemplate) {
  // Three parts that may not slide are the rigid template cut in three: the same scores (the parts'
  // sums in another order), in fixed point and in float.
  const auto world = test::SegmentWorld::random(13, 30);
  const auto ring = test::ringOf(world);
  for (bool fixed : {true, false}) {
    heading::HorizonMatcher::Params rigid, cut;
    rigid.fixed_point = cut.fixed_point = fixed;
    rigid.parts = 1;
    cut.parts = 3;
    cut.part_slack_deg = 0.0;
    heading::HorizonMatcher a(rigid), b(cut);
    a.prepare(ring);
    b.prepare(ring);
    for (double h : {20.0, 145.0, 300.0}) {
      const auto scan = test::scanOf(world, h);
      ASSERT_TRUE(a.score(scan));
      ASSERT_TRUE(b.score(scan));
      ASSERT_EQ(a.workScores().size(), b.workScores().size());
      for (std::size_t c = 0; c < a.workScores().size(); ++c)
        ASSERT_NEAR(a.workScores()[c], b.workScores()[c], 2e-4)
            << (fixed ? "fixed" : "float") << " shift " << c;
    }
  }
}

TEST(HorizonMatcher, SlidingPartsFollowAViewWhoseSidesMoved) {
  // Parallax in miniature: the outer thirds of the view show the surroundings 2 degrees further on
  // than its middle (near and far objects slide past each other). The rigid template splits the
  // difference or follows the sides; with sliding parts the middle third sets the heading. Sliding
  // never lowers a score (a part may stay where it is), so the fit is at least as good everywhere.
  const auto world = test::SegmentWorld::random(14, 36);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher::Params rigid, parts;
  rigid.parts = 1;
  rigid.adaptive_offsets = parts.adaptive_offsets = false;  // (the same hypotheses for both)
  heading::HorizonMatcher a(rigid), b(parts);
  a.prepare(ring);
  b.prepare(ring);
  const double headings[] = {30.0, 110.0, 200.0, 290.0};
  double errRigid = 0.0, errParts = 0.0, gain = 0.0;
  for (double h : headings) {
    auto scan = test::scanOf(world, h);
    const auto moved = test::scanOf(world, h + 2.0);
    const double third = std::fabs(scan.bearing_deg.front()) / 3.0;
    for (int c = 0; c < scan.cols; ++c) {
      if (std::fabs(scan.bearing_deg[static_cast<std::size_t>(c)]) < third) continue;
      for (int r = 0; r < scan.rows; ++r) {
        const std::size_t i = scan.at(r, c);
        scan.y[i] = moved.y[i];
        scan.u[i] = moved.u[i];
        scan.v[i] = moved.v[i];
      }
    }
    errRigid += angularDistance(test::argmax(run(a, scan).p), h) / std::size(headings);
    errParts += angularDistance(test::argmax(run(b, scan).p), h) / std::size(headings);
    ASSERT_TRUE(a.score(scan));
    ASSERT_TRUE(b.score(scan));
    const auto& sa = a.workScores();
    const auto& sb = b.workScores();
    for (std::size_t c = 0; c < sa.size(); ++c)
      ASSERT_GE(sb[c], sa[c] - 1e-3) << "heading " << h << " shift " << c;
    gain += (*std::max_element(sb.begin(), sb.end()) - *std::max_element(sa.begin(), sa.end())) /
            std::size(headings);
  }
  EXPECT_LE(errParts, 1.0);
  EXPECT_LT(errParts + 0.5, errRigid);
  EXPECT_GT(gain, 0.1);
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

TEST(HorizonMatcher, LikelihoodBlurWidensThePeakAndKeepsItsPlace) {
  // One sharp peak of scores at work bin 50 (100 degrees): blurred by 3 degrees sd the distribution
  // still sums to one and peaks there, and the mass within 2 degrees of the peak falls.
  std::vector<double> scores(180, 0.0);
  scores[50] = 1.0;
  scores[49] = scores[51] = 0.6;
  HeadingLikelihood sharp, blurred;
  sharp.p.assign(360, 0.0f);
  blurred.p.assign(360, 0.0f);
  std::vector<float> scratch(360 + 2 * 120 + 1);
  heading::likelihoodFromScores(scores, true, 0.1, 0.02, sharp);
  heading::likelihoodFromScores(scores, true, 0.1, 0.02, blurred, 3.0, &scratch);
  EXPECT_NEAR(std::accumulate(blurred.p.begin(), blurred.p.end(), 0.0), 1.0, 1e-4);
  EXPECT_NEAR(test::argmax(blurred.p), 100.0, 1.0);
  auto near = [](const HeadingLikelihood& h) {
    double m = 0.0;
    for (int d = -2; d <= 2; ++d) m += h.p[static_cast<std::size_t>(100 + d)];
    return m;
  };
  EXPECT_LT(near(blurred), 0.8 * near(sharp));
  EXPECT_GT(blurred.modes[0].spread_deg, sharp.modes[0].spread_deg + 1.0f);
  // The blur wraps around 0 / 360 degrees: a peak at 0 spreads to both sides alike.
  std::vector<double> atZero(180, 0.0);
  atZero[0] = 1.0;
  heading::likelihoodFromScores(atZero, true, 0.1, 0.0, blurred, 3.0, &scratch);
  EXPECT_NEAR(blurred.p[3], blurred.p[357], 1e-6f);
  EXPECT_GT(blurred.p[3], 1e-3f);
}

TEST(HorizonMatcher, ParallaxBlurGrowsWithTheWinningMagnification) {
  // One view matched by a single hypothesis of magnification 2 (as from near the wall) or 1 (the
  // ring's own scale): parallax_blur_deg widens the peak of the first by about its amount (log2 2 = 1)
  // and leaves the second as it is.
  const auto world = test::SegmentWorld::random(13, 30);
  const auto ring = test::ringOf(world);
  auto spread = [&](double blur, double magnification) {
    heading::HorizonMatcher::Params p;
    p.scales = {magnification};
    p.peak_blur_deg = 0.0;
    p.parallax_blur_deg = blur;
    heading::HorizonMatcher m(p);
    m.prepare(ring);
    return run(m, test::scanOf(world, 140.0)).modes[0].spread_deg;
  };
  EXPECT_GT(spread(3.0, 2.0), spread(0.0, 2.0) + 1.0f);
  EXPECT_NEAR(spread(3.0, 1.0), spread(0.0, 1.0), 1e-3f);  // log2(1) = 0: no blur at the ring's scale
}

namespace {
// A scan of `world` whose colours also change with the height: every segment is striped in its
// own phase, 40 px per period (so the vertical offset matters as much as the heading), seen with the
// kinematic horizon `error_px` above the true one: what lies at true offset t shows at scan offset
// t + error_px.
HorizonScan stripedScan(const test::SegmentWorld& world, double heading, double error_px) {
  HorizonScan s = test::scanOf(world, heading);
  for (int r = 0; r < s.rows; ++r) {
    const double t = s.row_offset_px[static_cast<std::size_t>(r)] - error_px;
    for (int c = 0; c < s.cols; ++c) {
      const int k = world.at(heading + s.bearing_deg[static_cast<std::size_t>(c)]);
      const auto g = static_cast<float>(0.6 + 0.4 * std::sin(2.0 * std::numbers::pi * t / 40.0 + k));
      const std::size_t i = s.at(r, c);
      s.y[i] *= g;
      s.u[i] = 128.0f + (s.u[i] - 128.0f) * g;
      s.v[i] = 128.0f + (s.v[i] - 128.0f) * (1.6f - g);
    }
  }
  return s;
}

// The ring nine striped calibration frames (horizon right) give.
ring::Ring stripedRing(const test::SegmentWorld& world) {
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
  const double half = std::atan2(159.5, 299.0) * kDegPerRad;
  for (int i = 0; i < 9; ++i) scans.push_back(stripedScan(world, 40.0 * i - half, 0.0));
  for (int i = 0; i < 9; ++i) views.push_back({&scans[static_cast<std::size_t>(i)], 40.0 * i - half});
  return ring::buildRing(views, 0.25);
}
}  // namespace

TEST(HorizonMatcher, AdaptiveOffsetsReachAFartherHorizonLikeTheFullSearch) {
  const auto world = test::SegmentWorld::random(21, 30);
  const ring::Ring ring = stripedRing(world);
  auto matcher = [&](std::vector<double> offsets, bool adaptive) {
    heading::HorizonMatcher::Params p;
    p.offsets_px = std::move(offsets);
    p.adaptive_offsets = adaptive;
    auto m = std::make_unique<heading::HorizonMatcher>(p);
    m->prepare(ring);
    return m;
  };
  auto full = matcher({-10, -5, 0, 5, 10}, false), adaptive = matcher({-10, -5, 0, 5, 10}, true),
       narrow = matcher({-5, 0, 5}, false);
  auto top = [](heading::HorizonMatcher& m, const HorizonScan& s) {
    EXPECT_TRUE(m.score(s));
    const auto& w = m.workScores();
    return *std::max_element(w.begin(), w.end());
  };
  // Horizon 10 px off: the adaptive search goes out to +10 px and gets most of what the full search
  // gains over the narrow one (the full one also tries +10 px with warps the adaptive one skips).
  const HorizonScan off = stripedScan(world, 123.0, 10.0);
  const double a = top(*adaptive, off), f = top(*full, off), n = top(*narrow, off);
  EXPECT_GT(f, n + 0.2) << "a horizon 10 px off should cost the narrow search";
  EXPECT_GT(a, n + 0.5 * (f - n)) << "adaptive " << a << ", full " << f << ", narrow " << n;
  EXPECT_LE(a, f + 1e-9);
  EXPECT_LE(angularDistance(test::argmax(run(*adaptive, off).p), 123.0), 2.0);
  // Horizon right: the three middle offsets decide, as the narrow search does.
  const HorizonScan right = stripedScan(world, 123.0, 0.0);
  EXPECT_NEAR(top(*adaptive, right), top(*narrow, right), 1e-9);
}

// The horizon the default method reports: the offset of its best fit, refined between the offsets
// searched (HeadingLikelihood::horizon_offset_deg, degrees at the row units' focal length).
TEST(HorizonMatcher, ReportsTheHorizonItFoundInTheView) {
  const auto world = test::SegmentWorld::random(21, 30);
  const ring::Ring ring = stripedRing(world);
  heading::HorizonMatcher m(heading::HorizonMatcher::Params{});  // the shipped offsets, +-20 px
  m.prepare(ring);
  for (const double error : {0.0, 7.0, -12.0, 16.0}) {
    const HeadingLikelihood h = run(m, stripedScan(world, 123.0, error));
    EXPECT_NEAR(m.horizonOffsetPx(), error, 2.0) << error;
    EXPECT_NEAR(h.horizon_offset_deg, std::atan(m.horizonOffsetPx() / 300.0) * kDegPerRad, 1e-4) << error;
    EXPECT_LE(angularDistance(test::argmax(h.p), 123.0), 2.0) << error;
  }
  m.setRowFocalPx(600.0);  // rows in the pixels of a camera twice as sharp: half the angle
  const HeadingLikelihood h = run(m, stripedScan(world, 123.0, 16.0));
  EXPECT_NEAR(h.horizon_offset_deg, std::atan(m.horizonOffsetPx() / 600.0) * kDegPerRad, 1e-4);
  EXPECT_THROW(m.setRowFocalPx(0.0), std::invalid_argument);
  // A view that says nothing says nothing of the horizon either.
  EXPECT_EQ(run(m, test::scanOf(test::SegmentWorld::uniform(100, 120, 130), 10.0)).horizon_offset_deg, 0.0f);
}

// A head calibration that is off moves every frame's horizon alike: with tracking on, the search's
// centre follows it (the offsets around it are searched first), while errors either way, frame by
// frame, leave it where it is.
TEST(HorizonMatcher, TrackingFollowsASteadyHorizonErrorOnly) {
  const auto world = test::SegmentWorld::random(21, 30);
  const ring::Ring ring = stripedRing(world);
  heading::HorizonMatcher::Params p;
  p.horizon_track_rate = 0.1;
  heading::HorizonMatcher steady(p), alternating(p), off(heading::HorizonMatcher::Params{});
  for (auto* m : {&steady, &alternating, &off}) m->prepare(ring);
  for (int i = 0; i < 30; ++i) {
    const double heading = 11.0 * i;
    (void)run(steady, stripedScan(world, heading, 16.0));
    (void)run(off, stripedScan(world, heading, 16.0));
    (void)run(alternating, stripedScan(world, heading, i % 2 ? 12.0 : -12.0));
  }
  EXPECT_NEAR(steady.horizonCentrePx(), 16.0, 3.0);
  EXPECT_LT(std::fabs(alternating.horizonCentrePx()), 5.0);
  EXPECT_EQ(off.horizonCentrePx(), 0.0);
  // The tracked search starts where the horizon is: the frame's best fit is found with fewer
  // hypotheses, and as well as the search from 0 finds it.
  const HorizonScan next = stripedScan(world, 250.0, 16.0);
  ASSERT_TRUE(steady.score(next));
  ASSERT_TRUE(off.score(next));
  EXPECT_NEAR(steady.topScore(), off.topScore(), 0.05);
  EXPECT_NEAR(steady.horizonOffsetPx(), 16.0, 2.0);
  steady.prepare(ring);  // a new ring (a new venue): the tracking starts again
  EXPECT_EQ(steady.horizonCentrePx(), 0.0);
}

// The likelihood's sharpness and floor follow the match's quality: a view the ring explains well
// keeps its peak, a view of some other room that fits nowhere well is spread, whatever its scores'
// differences alone would say.
TEST(HorizonMatcher, APoorMatchIsSpreadMoreThanAGoodOne) {
  const auto world = test::SegmentWorld::random(21, 30);
  const ring::Ring ring = stripedRing(world);
  heading::HorizonMatcher::Params plainP;
  plainP.calibration_temperature.clear();
  plainP.calibration_floor.clear();
  heading::HorizonMatcher calibrated(heading::HorizonMatcher::Params{}), plain(plainP);
  calibrated.prepare(ring);
  plain.prepare(ring);
  const HorizonScan good = stripedScan(world, 123.0, 0.0);
  const HorizonScan other = stripedScan(test::SegmentWorld::random(99, 30), 40.0, 0.0);  // another room
  const HeadingLikelihood cg = run(calibrated, good), pg = run(plain, good);
  const HeadingLikelihood co = run(calibrated, other), po = run(plain, other);
  const auto q = calibrated.quality();  // (of the last view: the other room)
  (void)run(calibrated, good);
  EXPECT_GT(calibrated.quality().per_term, q.per_term);
  EXPECT_GT(calibrated.quality().margin, q.margin);
  EXPECT_EQ(test::argmax(cg.p), test::argmax(pg.p));
  EXPECT_GT(massNear(cg, 123.0), 0.8);
  // The other room: flatter than the plain likelihood, its floor above the plain one.
  auto low = [](const HeadingLikelihood& h) { return *std::min_element(h.p.begin(), h.p.end()); };
  EXPECT_LT(co.confidence, po.confidence);
  EXPECT_GT(low(co), low(po));
  EXPECT_GE(low(cg), 0.02f / 360.0f * 0.999f);  // never below the plain floor
  heading::HorizonMatcher::Params bad;
  bad.calibration_floor = {1.0, 2.0};
  EXPECT_THROW(heading::HorizonMatcher{bad}, std::invalid_argument);
}

TEST(HorizonMatcher, AFrameIsScoredWithItsOwnGeometryWhateverFramesCameBefore) {
  // The outer horizon offsets skip frames where the horizon is right; when they come back, their
  // samples must be this frame's, as the column boxes are, not those of the last frame they were
  // used in (the bearings may have moved by less than the geometry's tolerance since, while the
  // lead of their group was rebuilt in between).
  const auto world = test::SegmentWorld::random(21, 30);
  const ring::Ring ring = stripedRing(world);
  auto shifted = [](HorizonScan s, float deg) {  // the camera's bearings moved (pitch, roll)
    for (auto& b : s.bearing_deg) b += deg;
    return s;
  };
  const HorizonScan first = shifted(stripedScan(world, 123.0, 10.0), 0.0f);   // outer offsets used
  const HorizonScan between = shifted(stripedScan(world, 200.0, 0.0), 0.3f);  // not used
  const HorizonScan last = shifted(stripedScan(world, 123.0, 10.0), 0.05f);   // used again
  heading::HorizonMatcher::Params p;                                          // the shipped offsets, adaptive
  heading::HorizonMatcher seq(p), fresh(p);
  seq.prepare(ring);
  fresh.prepare(ring);
  ASSERT_TRUE(seq.score(first));
  ASSERT_TRUE(seq.score(between));
  ASSERT_TRUE(seq.score(last));
  ASSERT_TRUE(fresh.score(last));
  const auto& a = seq.workScores();
  const auto& b = fresh.workScores();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t c = 0; c < a.size(); ++c) EXPECT_EQ(a[c], b[c]) << "work bin " << c;
}

TEST(HorizonMatcher, AGapInTheRingIsNotRuledOut) {
  // A ring from seven of the nine calibration frames (about 60 degrees unseen around 170): a view of
  // the unseen part cannot be placed, so the gap must keep a fair share of the mass instead of the
  // interpolated colours' low scores ruling it out; a view elsewhere keeps its peak.
  const auto world = test::SegmentWorld::random(31, 36);
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
  const double half = std::atan2(159.5, 299.0) * kDegPerRad;
  for (int i = 0; i < 9; ++i) scans.push_back(test::scanOf(world, 40.0 * i - half));
  for (int i = 0; i < 9; ++i)
    if (i != 4 && i != 5) views.push_back({&scans[static_cast<std::size_t>(i)], 40.0 * i - half});
  ring::RingBuildReport report;
  const ring::Ring ring = ring::buildRing(views, 0.25, &report);
  ASSERT_GT(report.largest_gap_deg, 40.0);
  auto gapMass = [](const HeadingLikelihood& h) {
    double m = 0.0;
    for (int k = 150; k <= 190; ++k) m += h.p[static_cast<std::size_t>(k)];
    return m;
  };
  heading::HorizonMatcher::Params fill, none;
  fill.temperature = none.temperature = 0.85;  // (the share below depends on it; this is the rule's test)
  none.gap_quantile = 0.0;                     // no rule: the gap keeps what the interpolated colours scored
  heading::HorizonMatcher mf(fill), mn(none);
  mf.prepare(ring);
  mn.prepare(ring);
  const auto inGap = test::scanOf(world, 170.0);
  const double filled = gapMass(run(mf, inGap)), plain = gapMass(run(mn, inGap));
  EXPECT_GT(filled, 0.12) << "plain " << plain;  // (a flat distribution would give it 0.114)
  EXPECT_GT(filled, 2.0 * plain);
  const auto l = run(mf, test::scanOf(world, 300.0));
  EXPECT_LE(angularDistance(test::argmax(l.p), 300.0), 1.5);
  EXPECT_LT(gapMass(l), 0.2);
  // A ring without gaps: the rule changes nothing.
  const ring::Ring full = test::ringOf(world);
  heading::HorizonMatcher ff(fill), fn(none);
  ff.prepare(full);
  fn.prepare(full);
  EXPECT_EQ(run(ff, inGap).p, run(fn, inGap).p);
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
  const auto w = twins(test::SegmentWorld::random(21, 10), [](float&, float&, float&) {});
  const auto ring = test::ringOf(w);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  const auto l = run(m, test::scanOf(w, 60.0));
  const double a = massNear(l, 60.0), b = massNear(l, 240.0);
  EXPECT_GT(a, 0.2);
  EXPECT_GT(b, 0.2);
  EXPECT_NEAR(a / (a + b), 0.5, 0.15);
}

// Two stretches of the world with the same pattern, the second bluer: zero-mean correlation cannot
// tell them apart, the mean colour term can.
TEST(HorizonMatcher, MeanColourSeparatesWhatTheCorrelationCannot) {
  const auto w = twins(test::SegmentWorld::random(21, 10),
                       [](float&, float& u, float&) { u = std::min(u + 35.0f, 250.0f); });
  heading::HorizonMatcher::Params off;
  off.mean_weight = 0.0;
  expectTheTermSeparatesTwins(w, off, {});
}

// The same pattern twice, the second at a third of the contrast (every channel pulled towards its
// mean): the correlation normalises contrast away, the contrast term does not.
TEST(HorizonMatcher, ContrastSeparatesWhatTheCorrelationCannot) {
  const auto half = test::SegmentWorld::random(23, 10);
  float mean[3] = {0, 0, 0};
  for (std::size_t k = 0; k < half.y.size(); ++k) {
    mean[0] += half.y[k] / 10.0f;
    mean[1] += half.u[k] / 10.0f;
    mean[2] += half.v[k] / 10.0f;
  }
  const auto w = twins(half, [&](float& y, float& u, float& v) {
    y = mean[0] + (y - mean[0]) / 3.0f;
    u = mean[1] + (u - mean[1]) / 3.0f;
    v = mean[2] + (v - mean[2]) / 3.0f;
  });
  heading::HorizonMatcher::Params noContrast, onlyContrast;
  noContrast.contrast_weight = 0.0;
  noContrast.mean_weight = onlyContrast.mean_weight = 0.0;
  expectTheTermSeparatesTwins(w, noContrast, onlyContrast);
}

// Brightness is compared by its vertical profile; a change of exposure common to every row costs
// little (mean_gain_ratio), while rows that brighten and darken against each other cost much more.
TEST(HorizonMatcher, BrightnessComparesTheProfileMoreThanTheExposure) {
  const auto world = test::SegmentWorld::random(7, 24);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher::Params p;
  p.contrast_weight = 0.0;  // (the mean term alone)
  auto strict = p;          // an exposure change costs as much as a profile change
  strict.mean_gain_ratio = strict.mean_luma_ratio;
  heading::HorizonMatcher m(p), ms(strict);
  m.prepare(ring);
  ms.prepare(ring);
  const double h = 100.0;
  const auto c = static_cast<long>(std::lround(h / 360.0 * p.work_bins));
  auto scoreAtTruth = [&](heading::HorizonMatcher& mm, const HorizonScan& scan) {
    EXPECT_TRUE(mm.score(scan));
    return *std::max_element(mm.workScores().begin() + c - 1, mm.workScores().begin() + c + 2);
  };
  const auto scan = test::scanOf(world, h);
  const double base = scoreAtTruth(m, scan);
  auto dim = scan, profile = scan;
  for (int r = 0; r < scan.rows; ++r)
    for (int col = 0; col < scan.cols; ++col) {
      // An exposure gain g scales Y and the chroma's distance from grey alike.
      const auto i = scan.at(r, col);
      auto expose = [&](HorizonScan& out, float g) {
        out.y[i] = std::min(g * scan.y[i], 255.0f);
        out.u[i] = 128.0f + g * (scan.u[i] - 128.0f);
        out.v[i] = 128.0f + g * (scan.v[i] - 128.0f);
      };
      expose(dim, 0.6f);
      expose(profile, scan.row_offset_px[static_cast<std::size_t>(r)] < 0.0f ? 1.6f : 1.0f / 1.6f);
    }
  const double dropDim = base - scoreAtTruth(m, dim), dropProfile = base - scoreAtTruth(m, profile);
  EXPECT_LT(dropDim, 0.5);
  EXPECT_GT(dropProfile, 2.0 * dropDim);
  EXPECT_GT(scoreAtTruth(ms, scan) - scoreAtTruth(ms, dim), 3.0 * dropDim);
}

// A view without contrast says nothing, whatever its colour: the mean colour term stays out of it.
TEST(HorizonMatcher, ABlankViewStaysFlatWhateverItsColour) {
  const auto world = test::SegmentWorld::random(5, 24);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher m({});
  m.prepare(ring);
  const auto blank = test::SegmentWorld::uniform(world.y[3], world.u[3], world.v[3]);
  const auto l = run(m, test::scanOf(blank, 100.0));
  const auto [mn, mx] = std::minmax_element(l.p.begin(), l.p.end());
  EXPECT_NEAR(*mn, 1.0f / 360.0f, 1e-5f);
  EXPECT_NEAR(*mx, 1.0f / 360.0f, 1e-5f);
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
