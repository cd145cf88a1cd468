// The heading's sequential test against the mirrored twin (mhkf_symmetry.cpp) and the challengers'
// verification (mhkf_verify.cpp): the twin takes over when the accumulated evidence says so, however
// the informative frames are spread; a confidently wrong heading does not carry a well-fitting pose
// away; disagreements among agreeing frames are no contradiction.
#include <algorithm>
#include <array>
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

using testing::Rng;
using testing::SimConfig;
using testing::SimObs;

constexpr std::int64_t kFrameUs = 33333;  // 30 Hz

/// A still robot at (x, y, th_deg): every frame odometry (none), then a heading likelihood around
/// `centre_deg` (clean, confident) or a flat one, then the features it sees (at most `max_features`).
struct Still {
  double x, y, th_deg;
  MhkfParams params;
  SimConfig sim;
  Rng rng{21};
  SimulatedHeading sh{SimulatedHeadingParams{5.0, 0.0, 0.0, 0.0, 0.1, 360, 9}};
  std::int64_t t_us = 0;
  std::size_t max_features = 100;

  Still(double x_m, double y_m, double th) : x(x_m), y(y_m), th_deg(th) {
    sim.detect_prob = 1.0;
    sim.max_range_m = 7.0;
  }
  [[nodiscard]] double trueCentreDeg() const {
    return params.surround.centreHeadingDeg(x, y, th_deg * kRadPerDeg);
  }

  void step(Mhkf& f, bool flat, double centre_deg) {
    t_us += kFrameUs;
    f.predict({0.0, 0.0, 0.0}, t_us);
    HeadingLikelihood h;
    if (flat) {
      h.stamp_us = t_us;
      h.p.assign(360, 1.0f / 360.0f);
    } else {
      sh.make(centre_deg, t_us, 1, h);
    }
    f.updateHeading(h);
    std::vector<SimObs> obs;
    testing::observe(params.landmarks, x, y, th_deg, sim, rng, 0.0, 1, obs);
    std::vector<FieldFeature> feats;
    for (const SimObs& o : obs)
      if (feats.size() < max_features)
        feats.push_back({o.kind, o.range_m, o.bearing_deg, o.range_sigma_m, o.bearing_sigma_deg});
    f.updateFeatures(feats);
  }
};

double posError(const Mhkf& f, double x, double y) {
  return std::hypot(f.best().mean.x() - x, f.best().mean.y() - y);
}

/// A still robot at (-2, -1, 210 deg) whose filter believes the twin (2, 1, 30 deg), which sees the
/// same features. `informative_every`: a likelihood around the truth's centre-heading every that many
/// frames, flat ones in between. `frames` is the first frame at which the output is the truth
/// (within 0.3 m and 10 deg), -1 if none within `max_frames`.
struct TwinRun {
  explicit TwinRun(const MhkfParams& p) : filter(p) {}
  Mhkf filter;
  int frames = -1;
};

TwinRun runOnTheTwin(const MhkfParams& p, int max_frames, int informative_every) {
  Still sc(-2.0, -1.0, 210.0);
  sc.params = p;
  TwinRun r(p);
  r.filter.reset({2.0, 1.0, 30.0 * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  for (int i = 0; i < max_frames && r.frames < 0; ++i) {
    sc.step(r.filter, i % informative_every != 0, sc.trueCentreDeg());
    if (posError(r.filter, sc.x, sc.y) < 0.3 &&
        angularDistance(r.filter.best().headingDeg(), sc.th_deg) < 10.0)
      r.frames = i;
  }
  return r;
}

TEST(Challengers, TheMirroredTwinTakesOverWhenTheHeadingEvidenceReachesTheThreshold) {
  // Only the heading likelihood says the filter is on the twin (the features fit both). The twin
  // takes over once the accumulated log-likelihood ratio reaches reseed.twin_llr_nats: a sequential
  // test, so a higher threshold needs more frames (at 30 Hz frames share their evidence over
  // reseed.independent_s = 0.3 s: about 0.36 nats per frame after the first's 3.2).
  MhkfParams p;
  const TwinRun r3 = runOnTheTwin(p, 120, 1);
  ASSERT_GE(r3.frames, 0) << "the twin never took over (4 s)";
  EXPECT_EQ(r3.filter.diagnostics().twin_challenges, 1u);
  EXPECT_EQ(r3.filter.diagnostics().reseeds, 0u) << "the twin resolves it; nothing is re-seeded";
  EXPECT_EQ(r3.filter.best().origin, Origin::kTwinHeading);
  EXPECT_GE(r3.filter.best().origin_nats, p.twin_llr_nats);
  p.twin_llr_nats = 8.0;
  const TwinRun r8 = runOnTheTwin(p, 120, 1);
  ASSERT_GE(r8.frames, 0);
  EXPECT_GE(r8.frames - r3.frames, 10) << "8 nats at 0.36 per frame need more than ten further frames";
  EXPECT_LE(r8.frames, 30) << "took more than 1 s";
}

TEST(Challengers, AConfidentlyWrongHeadingDoesNotCarryAWellFittingPoseAway) {
  // Seed 3 of the demo in miniature: the likelihood points 100 degrees away from the truth (neither
  // the pose nor its twin) for 4 s, and the robot sees only one feature per frame. The pose keeps
  // fitting the features, so it must stay the output the whole time.
  Still sc(2.0, 1.0, 30.0);
  sc.max_features = 1;
  Mhkf f(sc.params);
  f.reset({sc.x, sc.y, sc.th_deg * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  double worst_m = 0.0, worst_deg = 0.0;
  for (int i = 0; i < 120; ++i) {
    sc.step(f, false, sc.trueCentreDeg() + 100.0);
    worst_m = std::max(worst_m, posError(f, sc.x, sc.y));
    worst_deg = std::max(worst_deg, angularDistance(f.best().headingDeg(), sc.th_deg));
  }
  EXPECT_LT(worst_m, 0.3);
  EXPECT_LT(worst_deg, 10.0);
  EXPECT_GE(f.diagnostics().twin_challenges + f.diagnostics().reseeds, 1u) << "the disagreement was noticed";
  EXPECT_EQ(f.diagnostics().confirmed_challengers, 0u);
}

TEST(Challengers, DisagreementsAmongAgreeingFramesAreNoContradiction) {
  // One confident likelihood towards the twin every 8th frame, the others confident and right: the
  // agreeing frames restart the test, so neither a twin nor a re-seed.
  Still sc(2.0, 1.0, 30.0);
  Mhkf f(sc.params);
  f.reset({sc.x, sc.y, sc.th_deg * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  for (int i = 0; i < 150; ++i) sc.step(f, false, sc.trueCentreDeg() + (i % 8 == 0 ? 180.0 : 0.0));
  EXPECT_EQ(f.diagnostics().twin_challenges, 0u);
  EXPECT_EQ(f.diagnostics().reseeds, 0u);
  EXPECT_LT(posError(f, sc.x, sc.y), 0.2);
}

TEST(Challengers, UninformativeFramesInBetweenDoNotResetTheTest) {
  // The same robot sees a confident likelihood only every 8th frame (0.27 s apart, about a 3 Hz
  // camera), flat ones in between: a count of consecutive disagreements would never form, the
  // accumulated evidence does. The twin takes over at the second or third informative frame.
  const TwinRun r = runOnTheTwin(MhkfParams{}, 120, 8);
  ASSERT_GE(r.frames, 0) << "the twin never took over (4 s)";
  EXPECT_LE(r.frames, 2 * 8 + 1);
}

TEST(Challengers, TheOutputIsVerifiedAndListedFirst) {
  // A heavier challenger is not the output: best() is the heaviest verified hypothesis.
  MhkfParams p;
  Mhkf f(p);
  const Eigen::Matrix3d c = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  Hypothesis inc{0.2, {2.0, 1.0, 0.3}, c, 0};
  Hypothesis ch{0.8, {-2.0, -1.0, 0.3 + std::numbers::pi}, c, 0};
  ch.tentative = true;
  const std::array<Hypothesis, 2> hs{inc, ch};
  f.setHypotheses(hs);
  ASSERT_EQ(f.size(), 2);
  EXPECT_NEAR(f.best().mean.x(), 2.0, 1e-12);
  EXPECT_FALSE(f.best().tentative);
}

}  // namespace
}  // namespace natlm::mhkf
