// Scenarios: the field's symmetry that only the heading likelihood resolves, kidnap recovery, and
// robustness (missing odometry, a burst of false features, a stale likelihood, NaN input).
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

std::vector<FieldFeature> toFeatures(const std::vector<SimObs>& obs) {
  std::vector<FieldFeature> f;
  for (const SimObs& o : obs) f.push_back({o.kind, o.range_m, o.bearing_deg, o.range_sigma_m, o.bearing_sigma_deg});
  return f;
}

/// A still robot at (x, y, th_deg) for `frames` frames at 30 Hz: features every frame, and (when
/// `heading`) a clean likelihood around its camera's true centre-heading, the head turned by
/// head_yaw_deg (the likelihood says so when tell_yaw).
struct StillScenario {
  double x = 2.0, y = 1.0, th_deg = 30.0;
  double head_yaw_deg = 0.0;
  bool tell_yaw = true;
  Status last;
  MhkfParams params;
  SimConfig sim;
  Rng rng{11};
  std::int64_t t_us = 0;

  void step(Mhkf& f, bool heading, SimulatedHeading* sh = nullptr) {
    t_us += 33333;
    f.predict({0.0, 0.0, 0.0}, t_us);
    std::vector<SimObs> obs;
    sim.detect_prob = 1.0;
    testing::observe(params.landmarks, x, y, th_deg, sim, rng, 0.0, 1, obs);
    const auto feats = toFeatures(obs);
    f.updateFeatures(feats);
    if (heading && sh) {
      HeadingLikelihood h;
      sh->make(params.surround.centreHeadingDeg(x, y, (th_deg + head_yaw_deg) * kRadPerDeg), t_us, 1, h);
      if (tell_yaw) h.camera_yaw_deg = static_cast<float>(head_yaw_deg);
      last = f.updateHeading(h);
    }
  }
};

/// A likelihood source that is always right: no wrong modes, no flat frames.
SimulatedHeading cleanHeading() {
  SimulatedHeadingParams shp;
  shp.wrong_mode_prob = 0.0;
  shp.flat_prob = 0.0;
  return SimulatedHeading(shp);
}

const Hypothesis* nearest(const Mhkf& f, double x, double y) {
  const Hypothesis* best = nullptr;
  double d = 1e9;
  for (const Hypothesis& h : f.hypotheses()) {
    const double e = std::hypot(h.mean.x() - x, h.mean.y() - y);
    if (e < d) {
      d = e;
      best = &h;
    }
  }
  return d < 0.5 ? best : nullptr;
}

TEST(Symmetry, WithoutHeadingTheMirroredTwinsKeepSimilarWeights) {
  StillScenario sc;
  sc.params.use_heading = false;
  sc.sim.max_range_m = 7.0;
  Mhkf f(sc.params);
  for (int i = 0; i < 60; ++i) sc.step(f, false);
  const Hypothesis* right = nearest(f, sc.x, sc.y);
  const Hypothesis* twin = nearest(f, -sc.x, -sc.y);
  ASSERT_NE(right, nullptr);
  ASSERT_NE(twin, nullptr);
  EXPECT_NEAR(angularDistance(twin->headingDeg(), right->headingDeg() + 180.0), 0.0, 5.0);
  const double ratio = right->weight / twin->weight;
  EXPECT_GT(ratio, 0.5);
  EXPECT_LT(ratio, 2.0);
}

TEST(Symmetry, TheHeadingLikelihoodPicksTheRightTwin) {
  StillScenario sc;
  sc.sim.max_range_m = 7.0;
  MhkfParams blind = sc.params;
  blind.use_heading = false;
  // Seed both twins the same way as above (no heading yet), then let likelihoods arrive.
  Mhkf f(sc.params);
  SimulatedHeading sh = cleanHeading();
  for (int i = 0; i < 5; ++i) sc.step(f, false);
  ASSERT_NE(nearest(f, -sc.x, -sc.y), nullptr) << "both twins must exist before the heading arrives";
  for (int i = 0; i < 30; ++i) sc.step(f, true, &sh);
  const Hypothesis& b = f.best();
  EXPECT_LT(std::hypot(b.mean.x() - sc.x, b.mean.y() - sc.y), 0.2);
  EXPECT_LT(angularDistance(b.headingDeg(), sc.th_deg), 5.0);
  EXPECT_GT(b.weight, 0.95);
  const Hypothesis* twin = nearest(f, -sc.x, -sc.y);
  if (twin) {
    EXPECT_LT(twin->weight, 0.01);
  }
}

// The head turned 70 degrees to the left: the likelihood is over the camera's centre-heading, which
// the filter predicts at the body's heading plus the camera's yaw; without that yaw no hypothesis
// fits the likelihood.
TEST(Symmetry, ATurnedHeadsLikelihoodPicksTheRightTwinAndTheBodysHeading) {
  for (const bool tell : {true, false}) {
    StillScenario sc;
    sc.sim.max_range_m = 7.0;
    sc.head_yaw_deg = 70.0;
    sc.tell_yaw = tell;
    Mhkf f(sc.params);
    SimulatedHeading sh = cleanHeading();
    for (int i = 0; i < 5; ++i) sc.step(f, false);
    ASSERT_NE(nearest(f, -sc.x, -sc.y), nullptr) << "both twins must exist before the heading arrives";
    int disagreements = 0;
    for (int i = 0; i < 30; ++i) {
      sc.step(f, true, &sh);
      disagreements += (sc.last.flags & kHeadingDisagrees) != 0 ? 1 : 0;
    }
    if (!tell) {
      EXPECT_GT(disagreements, 0) << "a likelihood 70 degrees away from every hypothesis fits none";
      continue;
    }
    EXPECT_EQ(disagreements, 0);
    const Hypothesis& b = f.best();
    EXPECT_LT(std::hypot(b.mean.x() - sc.x, b.mean.y() - sc.y), 0.2);
    EXPECT_LT(angularDistance(b.headingDeg(), sc.th_deg), 5.0);  // the body's, not the camera's
    EXPECT_GT(b.weight, 0.95);
  }
}

TEST(Robustness, MissingOdometryGrowsTheCovarianceAndKeepsTheMean) {
  MhkfParams p;
  Mhkf f(p);
  f.reset({1.0, 1.0, 0.5}, Eigen::Vector3d(0.01, 0.01, 0.001).asDiagonal());
  f.predict({}, 0);
  Status st = f.predictNoOdometry(1000000);
  EXPECT_TRUE(st.ok());
  // sigma^2 grows by (0.3 m/sqrt(s))^2 * 1 s and (30 deg/sqrt(s))^2 * 1 s.
  EXPECT_NEAR(f.best().cov(0, 0), 0.01 + 0.09, 1e-9);
  EXPECT_NEAR(f.best().cov(2, 2), 0.001 + std::pow(30.0 * kRadPerDeg, 2), 1e-9);
  // NaN odometry: rejected with a status, treated as missing.
  st = f.predict({std::nan(""), 0.0, 0.0}, 2000000);
  EXPECT_TRUE(st.has(kRejectedInput));
  EXPECT_DOUBLE_EQ(f.best().mean.x(), 1.0);
  EXPECT_NEAR(f.best().cov(0, 0), 0.01 + 0.18, 1e-9);
}

TEST(Robustness, ABurstOfFalseFeaturesDoesNotMoveTheRobot) {
  StillScenario sc;
  sc.sim.max_range_m = 7.0;
  Mhkf f(sc.params);
  f.reset({sc.x, sc.y, sc.th_deg * kRadPerDeg}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  Rng rng(5);
  for (int i = 0; i < 30; ++i) {
    sc.t_us += 33333;
    f.predict({}, sc.t_us);
    std::vector<SimObs> obs;
    testing::observe(sc.params.landmarks, sc.x, sc.y, sc.th_deg, sc.sim, rng, 0.0, 1, obs);
    auto feats = toFeatures(obs);
    for (int k = 0; k < 6; ++k)  // six false features per frame, everywhere in view
      feats.push_back({static_cast<FeatureKind>(k % kFeatureKinds), 0.5 + 4.0 * rng.uniform(), 60.0 * rng.uniform() - 30.0,
                       0.1, 2.0});
    f.updateFeatures(feats);
  }
  EXPECT_LT(std::hypot(f.best().mean.x() - sc.x, f.best().mean.y() - sc.y), 0.2);
  EXPECT_LT(angularDistance(f.best().headingDeg(), sc.th_deg), 5.0);
  EXPECT_EQ(f.diagnostics().reseeds, 0u);
}

TEST(Robustness, AStaleHeadingLikelihoodIsIgnored) {
  MhkfParams p;
  Mhkf f(p);
  const Eigen::Matrix3d c = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  const std::array<Hypothesis, 2> twins{Hypothesis{0.5, {2.0, 1.0, 0.3}, c, 0},
                                        Hypothesis{0.5, {-2.0, -1.0, 0.3 + std::numbers::pi}, c, 0}};
  f.setHypotheses(twins);
  f.predict({}, 5000000);
  SimulatedHeadingParams shp;
  shp.flat_prob = 0.0;
  shp.wrong_mode_prob = 0.0;
  shp.second_mode_prob = 0.0;
  SimulatedHeading sh(shp);
  HeadingLikelihood h;
  sh.make(p.surround.centreHeadingDeg(2.0, 1.0, 0.3), 5000000 - 1000000, 1, h);  // 1 s old
  const Status st = f.updateHeading(h);
  EXPECT_TRUE(st.has(kStaleHeading));
  EXPECT_NEAR(f.hypotheses()[0].weight, 0.5, 1e-12);
  // The same likelihood, fresh, decides.
  h.stamp_us = 5000000;
  EXPECT_TRUE(f.updateHeading(h).ok());
  EXPECT_NEAR(f.best().mean.x(), 2.0, 0.1);
  EXPECT_GT(f.best().weight, 0.8);  // one frame: at most max_multiplier / uniform_mix = 25 : 1
}

TEST(Robustness, NaNInputsAreRejectedAndTheRestIsUsed) {
  MhkfParams p;
  Mhkf f(p);
  f.reset({-2.0, 0.0, 0.0}, Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal());
  f.predict({}, 0);
  const std::array<FieldFeature, 2> obs{FieldFeature{FeatureKind::kCentreCircle, std::nan(""), 0.0, 0.1, 2.0},
                                        FieldFeature{FeatureKind::kCentreCircle, 2.2, 0.0, 0.05, 1.0}};
  const Status st = f.updateFeatures(obs);
  EXPECT_TRUE(st.has(kRejectedInput));
  EXPECT_LT(f.best().mean.x(), -2.05);  // the valid one still pulled the pose back
  HeadingLikelihood h;
  h.stamp_us = 0;
  h.p.assign(360, 1.0f / 360.0f);
  h.p[7] = std::nanf("");
  EXPECT_TRUE(f.updateHeading(h).has(kRejectedInput));
  h.p[7] = 1.0f / 360.0f;
  h.camera_yaw_deg = std::nanf("");  // a head yaw kinematics cannot have
  EXPECT_TRUE(f.updateHeading(h).has(kRejectedInput));
  EXPECT_TRUE(f.best().mean.allFinite());
  EXPECT_EQ(f.diagnostics().rejected_inputs, 3u);
}

TEST(Kidnap, RecoversWithinThreeSecondsWithHeading) {
  StillScenario sc;
  sc.sim.max_range_m = 7.0;
  Mhkf f(sc.params);
  SimulatedHeading sh(SimulatedHeadingParams{});
  for (int i = 0; i < 60; ++i) sc.step(f, true, &sh);
  ASSERT_LT(std::hypot(f.best().mean.x() - sc.x, f.best().mean.y() - sc.y), 0.2);
  // Picked up and put down near the mirror image of the old pose: what it sees now is what it would
  // see close to the old pose, so the features alone would keep it there; the heading says otherwise.
  sc.x = -1.5;
  sc.y = -1.2;
  sc.th_deg = 200.0;
  int recovered_at = -1;
  for (int i = 0; i < 90 && recovered_at < 0; ++i) {
    sc.step(f, true, &sh);
    if (std::hypot(f.best().mean.x() - sc.x, f.best().mean.y() - sc.y) < 0.3 &&
        angularDistance(f.best().headingDeg(), sc.th_deg) < 10.0)
      recovered_at = i;
  }
  EXPECT_GE(recovered_at, 0) << "not recovered within 3 s (90 frames at 30 Hz)";
  EXPECT_GE(f.diagnostics().reseeds, 1u);
}

// After a kidnap, one feature and the likelihood of a head turned 70 degrees seed the filter: the
// candidates' body headings put the turned camera's centre-heading at the likelihood's mode.
TEST(Kidnap, OneFeatureAndATurnedHeadsLikelihoodSeedTheBodysHeading) {
  for (const bool tell : {true, false}) {
    StillScenario sc;
    sc.head_yaw_deg = 70.0;
    sc.sim.max_range_m = 7.0;
    Mhkf f(sc.params);
    f.kidnapped();
    SimulatedHeading sh = cleanHeading();
    sc.t_us += 33333;
    f.predict({0.0, 0.0, 0.0}, sc.t_us);
    HeadingLikelihood h;
    sh.make(sc.params.surround.centreHeadingDeg(sc.x, sc.y, (sc.th_deg + sc.head_yaw_deg) * kRadPerDeg),
            sc.t_us, 1, h);
    if (tell) h.camera_yaw_deg = static_cast<float>(sc.head_yaw_deg);
    f.updateHeading(h);
    std::vector<SimObs> obs;
    sc.sim.detect_prob = 1.0;
    sc.sim.false_prob = 0.0;
    testing::observe(sc.params.landmarks, sc.x, sc.y, sc.th_deg, sc.sim, sc.rng, 0.0, 1, obs);
    ASSERT_FALSE(obs.empty());
    const std::vector<FieldFeature> one = {toFeatures(obs).front()};
    EXPECT_TRUE(f.updateFeatures(one).has(kReseeded));
    bool found = false;
    for (const Hypothesis& c : f.hypotheses())
      found |= std::hypot(c.mean.x() - sc.x, c.mean.y() - sc.y) < 0.3 &&
               angularDistance(c.headingDeg(), sc.th_deg) < 5.0;
    EXPECT_EQ(found, tell) << (tell ? "no candidate at the true pose"
                                    : "the camera's heading taken for the body's");
  }
}

}  // namespace
}  // namespace natlm::mhkf
