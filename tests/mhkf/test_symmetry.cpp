// The filter resolves the field's symmetry by itself (mhkf_symmetry.cpp): a hypothesis that slid into
// the mirror over seconds of symmetric features (a slow flip), a kidnap onto the mirrored pose seen by
// a 3 Hz camera, a kidnap only the features contradict, and seeding from features remembered over
// several frames. None of them gets the pick-up signal.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"
#include "natlm/mhkf/simulated_heading.hpp"
#include "sim_world.hpp"

namespace natlm::mhkf {
namespace {

constexpr std::int64_t kFrameUs = 33333;  // 30 Hz: odometry and features every frame

HeadingLikelihood flatLikelihood(std::int64_t t_us) {
  HeadingLikelihood h;
  h.stamp_us = t_us;
  h.p.assign(360, 1.0f / 360.0f);
  return h;
}

bool near(const Mhkf& f, double x, double y, double th_deg) {
  return std::hypot(f.best().mean.x() - x, f.best().mean.y() - y) < 0.3 &&
         angularDistance(f.best().headingDeg(), th_deg) < 10.0;
}

/// The slow flip. The robot stands still at (r, 0) facing the centre circle, the one feature it sees
/// (range r, bearing 0), which every pose on that circle facing the centre sees alike. For 5 s its
/// odometry reports a walk around the circle (slip the odometry does not know, the other way round):
/// the filter follows it, the feature fitting all along, until its output is the mirrored pose
/// (-r, 0) facing the centre the other way. Heading likelihoods in that time are flat (symmetric
/// features only). Then informative likelihoods arrive every `heading_every` frames.
struct SlowFlip {
  static constexpr double kR = 1.5;
  MhkfParams params;
  Mhkf filter{params};
  SimulatedHeading heading{SimulatedHeadingParams{5.0, 0.0, 0.0, 0.0, 0.1, 360, 5}};
  testing::Rng rng{17};
  std::int64_t t_us = 0;

  SlowFlip() { filter.reset({kR, 0.0, std::numbers::pi}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal()); }

  void features() {
    const std::array<FieldFeature, 1> f{FieldFeature{FeatureKind::kCentreCircle, kR + 0.03 * rng.gaussian(),
                                                     2.0 * rng.gaussian(), 0.05, 2.0}};
    filter.updateFeatures(f);
  }
  /// 5 s of odometry around the circle: per frame the robot "turns" by dphi and "steps" sideways by
  /// the chord, keeping the centre ahead; after 150 frames it has gone half way round.
  void drift(bool with_flat_headings) {
    const double dphi = std::numbers::pi / 150.0;
    for (int i = 0; i < 150; ++i) {
      t_us += kFrameUs;
      // Chord from angle phi to phi + dphi on the circle, in the frame of a robot facing the centre.
      const double chord = 2.0 * kR * std::sin(0.5 * dphi);
      filter.predict({chord * std::sin(0.5 * dphi), -chord * std::cos(0.5 * dphi), dphi * kDegPerRad}, t_us);
      if (with_flat_headings) filter.updateHeading(flatLikelihood(t_us));
      features();
    }
  }
  /// Frames until the output is the truth again (still at (kR, 0, 180 deg)), at most `frames`; -1: not.
  int recover(int heading_every, int frames) {
    const double truth_centre = params.surround.centreHeadingDeg(kR, 0.0, std::numbers::pi);
    for (int i = 0; i < frames; ++i) {
      t_us += kFrameUs;
      filter.predict({0.0, 0.0, 0.0}, t_us);
      HeadingLikelihood h;
      if (i % heading_every == 0) {
        heading.make(truth_centre, t_us, 1, h);
      } else {
        h = flatLikelihood(t_us);
      }
      filter.updateHeading(h);
      features();
      if (near(filter, kR, 0.0, 180.0)) return i;
    }
    return -1;
  }
};

TEST(SlowFlip, AHypothesisNudgedIntoTheMirrorIsCorrectedWithinTwoSecondsAt30Hz) {
  SlowFlip sc;
  sc.drift(true);
  // The premise: the output slid onto the mirrored pose with the feature fitting all along.
  ASSERT_TRUE(near(sc.filter, -SlowFlip::kR, 0.0, 0.0))
      << "output (" << sc.filter.best().mean.transpose() << ") did not slide into the mirror";
  ASSERT_EQ(sc.filter.diagnostics().reseeds, 0u);
  const int frames = sc.recover(1, 60);
  ASSERT_GE(frames, 0) << "not corrected within 2 s of informative frames";
  EXPECT_LE(frames, 60);
  EXPECT_EQ(sc.filter.best().origin, Origin::kTwinHeading);
  std::printf("slow flip, 30 Hz likelihoods: corrected after %d frames (%.2f s)\n", frames + 1,
              (frames + 1) / 30.0);
}

TEST(SlowFlip, AHypothesisNudgedIntoTheMirrorIsCorrectedWithinTwoSecondsAt3Hz) {
  SlowFlip sc;
  sc.drift(false);  // (a 3 Hz camera that saw nothing useful: no likelihoods at all)
  ASSERT_TRUE(near(sc.filter, -SlowFlip::kR, 0.0, 0.0));
  const int frames = sc.recover(10, 60);
  ASSERT_GE(frames, 0) << "not corrected within 2 s of informative frames";
  EXPECT_EQ(sc.filter.best().origin, Origin::kTwinHeading);
  std::printf("slow flip, 3 Hz likelihoods: corrected after %d frames (%.2f s)\n", frames + 1,
              (frames + 1) / 30.0);
}

TEST(SlowFlip, WithoutInformativeFramesTheMirrorStands) {
  // The counter-check: flat likelihoods carry no evidence, so nothing moves the output back.
  SlowFlip sc;
  sc.drift(true);
  ASSERT_TRUE(near(sc.filter, -SlowFlip::kR, 0.0, 0.0));
  for (int i = 0; i < 60; ++i) {
    sc.t_us += kFrameUs;
    sc.filter.predict({0.0, 0.0, 0.0}, sc.t_us);
    sc.filter.updateHeading(flatLikelihood(sc.t_us));
    sc.features();
  }
  EXPECT_TRUE(near(sc.filter, -SlowFlip::kR, 0.0, 0.0));
  EXPECT_EQ(sc.filter.diagnostics().twin_challenges, 0u);
  EXPECT_LT(sc.filter.twinEvidence(), 1e-6);
}

/// A robot walking slowly along +x at y = 1 with features and 30 Hz rows; a likelihood every 10th
/// row (3 Hz). Kidnapped at frame `at` onto `to` (no pick-up signal); returns frames to recovery.
struct Walk {
  MhkfParams params;
  testing::SimConfig sim;
  testing::Rng rng{29};
  SimulatedHeading heading{SimulatedHeadingParams{5.0, 0.0, 0.0, 0.0, 0.1, 360, 7}};
  double x = -2.0, y = 1.0, th_deg = 10.0;
  std::int64_t t_us = 0;

  Walk() {
    sim.detect_prob = 0.5;
    sim.max_range_m = 6.0;
  }
  void step(Mhkf& f, bool with_heading) {
    t_us += kFrameUs;
    const double d = 0.01;  // 0.3 m/s
    x += d * std::cos(th_deg * kRadPerDeg);
    y += d * std::sin(th_deg * kRadPerDeg);
    f.predict({d, 0.0, 0.0}, t_us);
    const std::int64_t frame = t_us / kFrameUs;
    if (with_heading && frame % 10 == 0) {
      HeadingLikelihood h;
      heading.make(params.surround.centreHeadingDeg(x, y, th_deg * kRadPerDeg), t_us, 1, h);
      f.updateHeading(h);
    }
    std::vector<testing::SimObs> obs;
    testing::observe(params.landmarks, x, y, th_deg, sim, rng, 0.0, 1, obs);
    std::vector<FieldFeature> feats;
    for (const auto& o : obs)
      feats.push_back({o.kind, o.range_m, o.bearing_deg, o.range_sigma_m, o.bearing_sigma_deg});
    if (!feats.empty()) f.updateFeatures(feats);
  }
};

TEST(Kidnap, OntoTheMirroredPoseSeenByA3HzCameraIsUndoneAtTheNextFrames) {
  Walk w;
  Mhkf f(w.params);
  f.reset({w.x, w.y, w.th_deg * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  for (int i = 0; i < 60; ++i) w.step(f, true);
  ASSERT_TRUE(near(f, w.x, w.y, w.th_deg));
  w.x = -w.x;  // put down on the mirrored pose: every feature looks the same
  w.y = -w.y;
  w.th_deg += 180.0;
  int frames = -1;
  for (int i = 0; i < 90 && frames < 0; ++i) {
    w.step(f, true);
    if (near(f, w.x, w.y, w.th_deg)) frames = i;
  }
  ASSERT_GE(frames, 0) << "still on the mirror after 3 s";
  EXPECT_LE(frames, 21) << "more than two 3 Hz frames";
  EXPECT_EQ(f.best().origin, Origin::kTwinHeading);
  EXPECT_EQ(f.diagnostics().reseeds, 0u);
}

TEST(Kidnap, TheFeaturesAloneNoticeAKidnapWithoutHeading) {
  // No heading likelihoods at all: the features that stop fitting re-seed (the feature test), and
  // the challenger from the remembered features takes over: the new pose or its mirrored twin, which
  // nothing but a heading likelihood could tell apart.
  Walk w;
  w.params.use_heading = false;
  Mhkf f(w.params);
  f.reset({w.x, w.y, w.th_deg * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  for (int i = 0; i < 60; ++i) w.step(f, false);
  ASSERT_TRUE(near(f, w.x, w.y, w.th_deg));
  w.x = 2.5;  // elsewhere (not the mirror), turned
  w.y = -1.5;
  w.th_deg = 100.0;
  int frames = -1;
  for (int i = 0; i < 150 && frames < 0; ++i) {
    w.step(f, false);
    if (near(f, w.x, w.y, w.th_deg) || near(f, -w.x, -w.y, w.th_deg + 180.0)) frames = i;
  }
  EXPECT_GE(f.diagnostics().feature_reseeds, 1u);
  ASSERT_GE(frames, 0) << "not recovered within 5 s";
  EXPECT_LE(frames, 90) << "took more than 3 s";
}

TEST(Seeding, FeaturesSeenInSeparateFramesGiveATwoLandmarkFix) {
  // After a pick-up, one feature per frame: the first frame cannot seed alone (no heading); the
  // second, 0.3 s and some walking later, seeds from both (the first carried by odometry).
  MhkfParams p;
  p.use_heading = false;
  Mhkf f(p);
  f.kidnapped();
  const double x = 1.0, y = -0.5, th = 20.0 * kRadPerDeg;
  auto sees = [&](double rx, double ry, double rth, double lx, double ly, FeatureKind k) {
    const double r = std::hypot(lx - rx, ly - ry);
    const double b = wrap180(std::atan2(ly - ry, lx - rx) * kDegPerRad - rth * kDegPerRad);
    return std::array<FieldFeature, 1>{FieldFeature{k, r, b, 0.05, 1.0}};
  };
  f.predict({}, 1000000);
  f.updateFeatures(sees(x, y, th, 4.5, 0.8, FeatureKind::kGoalpost));
  EXPECT_TRUE(f.seeding()) << "one feature alone, no heading: not enough to seed";
  // Walk 0.3 m forward and turn 10 degrees, then see the penalty spot.
  const double th2 = th + 10.0 * kRadPerDeg;
  const double x2 = x + 0.3 * std::cos(th), y2 = y + 0.3 * std::sin(th);
  f.predict({0.3, 0.0, 10.0}, 1300000);
  f.updateFeatures(sees(x2, y2, th2, 3.2, 0.0, FeatureKind::kPenaltySpot));
  ASSERT_FALSE(f.seeding());
  // Both twins come out (no heading): the truth must be among the hypotheses.
  bool found = false;
  for (const Hypothesis& h : f.hypotheses())
    found = found || (std::hypot(h.mean.x() - x2, h.mean.y() - y2) < 0.3 &&
                      angularDistance(h.headingDeg(), th2 * kDegPerRad) < 8.0);
  EXPECT_TRUE(found);
  EXPECT_EQ(f.best().origin, Origin::kPickup);
}

}  // namespace
}  // namespace natlm::mhkf
