// Challengers (mhkf_verify.cpp): a heading disagreement while the features fit challenges with the
// mirrored twin, which takes over only after verification; a confidently wrong heading does not carry
// a well-fitting pose away; scattered confident disagreements are no streak.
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

TEST(Challengers, TheMirroredTwinTakesOverOnlyAfterVerification) {
  // The robot stands at (-2, -1, 210 deg); the filter believes the twin (2, 1, 30 deg), which sees
  // the same features. Only the heading likelihood says otherwise.
  Still sc(-2.0, -1.0, 210.0);
  Mhkf f(sc.params);
  f.reset({2.0, 1.0, 30.0 * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  int challenged_at = -1, switched_at = -1;
  for (int i = 0; i < 120 && switched_at < 0; ++i) {
    sc.step(f, false, sc.trueCentreDeg());
    if (challenged_at < 0 && f.diagnostics().twin_challenges > 0) challenged_at = i;
    if (posError(f, sc.x, sc.y) < 0.3 && angularDistance(f.best().headingDeg(), sc.th_deg) < 10.0)
      switched_at = i;
  }
  ASSERT_GE(challenged_at, 0) << "no twin challenge";
  ASSERT_GE(switched_at, 0) << "the twin never took over (4 s)";
  // Sustained disagreement first (reseed.after_bad_s = 0.5 s = 15 frames), then verify_s (0.5 s)
  // before the output moves: one or two frames of heading never flip the half.
  EXPECT_GE(challenged_at, 14);
  EXPECT_GE(switched_at - challenged_at, 14);
  EXPECT_LE(switched_at, 90) << "took more than 3 s";
  EXPECT_EQ(f.diagnostics().reseeds, 0u) << "the twin resolves it; nothing is re-seeded";
  EXPECT_EQ(f.diagnostics().confirmed_challengers, 1u);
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

TEST(Challengers, ScatteredConfidentDisagreementsAreNoStreak) {
  // One confident wrong likelihood every 8th frame (0.27 s apart, more than reseed.max_gap_s =
  // 0.2 s), flat ones in between: never three in a row, so neither a twin challenge nor a re-seed.
  Still sc(2.0, 1.0, 30.0);
  Mhkf f(sc.params);
  f.reset({sc.x, sc.y, sc.th_deg * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  for (int i = 0; i < 150; ++i) sc.step(f, i % 8 != 0, sc.trueCentreDeg() + 180.0);
  EXPECT_EQ(f.diagnostics().twin_challenges, 0u);
  EXPECT_EQ(f.diagnostics().reseeds, 0u);
  EXPECT_LT(posError(f, sc.x, sc.y), 0.2);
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
