// Candidate poses from a relocalisation (Mhkf::updatePoseCandidates, MhkfModule::onPoseCandidates):
// seeding after a kidnap, the mixture update, challengers, hostile input.
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {
namespace {

Eigen::Matrix3d diagCov(double sxy_m, double sth_deg) {
  const double t = sth_deg * kRadPerDeg;
  return Eigen::Vector3d(sxy_m * sxy_m, sxy_m * sxy_m, t * t).asDiagonal();
}

double distanceTo(const Hypothesis& h, double x, double y) {
  return std::hypot(h.mean.x() - x, h.mean.y() - y);
}

TEST(PoseCandidates, SeedTheFilterAfterAKidnap) {
  Mhkf f(MhkfParams{});
  f.reset({2.0, 1.0, 0.5}, diagCov(0.1, 3.0));
  f.kidnapped();
  ASSERT_TRUE(f.seeding());
  const std::array<PoseCandidate, 2> c{PoseCandidate{0.7, -1.5, 0.8, 100.0, 0.15, 3.0},
                                       PoseCandidate{0.3, 2.5, -1.0, 300.0, 0.15, 3.0}};
  const Status st = f.updatePoseCandidates(c);
  EXPECT_TRUE(st.has(kReseeded));
  EXPECT_FALSE(f.seeding());
  ASSERT_EQ(f.size(), 2);
  EXPECT_LT(distanceTo(f.best(), -1.5, 0.8), 1e-9);
  EXPECT_NEAR(f.best().headingDeg(), 100.0, 1e-9);
  EXPECT_NEAR(f.best().weight, 0.7, 1e-9);
  EXPECT_NEAR(std::sqrt(f.best().cov(0, 0)), 0.15, 1e-9);
  EXPECT_EQ(f.diagnostics().pose_seeds, 1u);
}

TEST(PoseCandidates, ACandidateInTheGateRefinesTheHypothesis) {
  Mhkf f(MhkfParams{});
  f.reset({1.0, 1.0, 0.0}, diagCov(0.5, 10.0));
  const double trace_before = f.best().cov.trace();
  // Equal covariances per axis (0.5 m vs 0.5 m): the Kalman step goes exactly halfway in x, y.
  const std::array<PoseCandidate, 1> c{PoseCandidate{1.0, 1.4, 0.8, 6.0, 0.5, 10.0}};
  const Status st = f.updatePoseCandidates(c);
  EXPECT_TRUE(st.ok());
  ASSERT_EQ(f.size(), 1);
  EXPECT_NEAR(f.best().mean.x(), 1.2, 1e-9);
  EXPECT_NEAR(f.best().mean.y(), 0.9, 1e-9);
  EXPECT_NEAR(f.best().headingDeg(), 3.0, 1e-9);
  EXPECT_NEAR(f.best().cov.trace(), 0.5 * trace_before, 1e-12);  // P (I - K) with K = I/2
}

TEST(PoseCandidates, TheCandidateDecidesBetweenTheTwins) {
  Mhkf f(MhkfParams{});
  // The field's symmetry: a pose and its mirrored twin explain every field feature equally.
  const std::array<Hypothesis, 2> twins{Hypothesis{0.5, {2.0, 1.0, 30.0 * kRadPerDeg}, diagCov(0.2, 5.0)},
                                        Hypothesis{0.5, {-2.0, -1.0, 210.0 * kRadPerDeg}, diagCov(0.2, 5.0)}};
  f.setHypotheses(twins);
  ASSERT_EQ(f.size(), 2);
  const std::array<PoseCandidate, 1> c{PoseCandidate{1.0, 2.1, 0.9, 32.0, 0.2, 4.0}};
  f.updatePoseCandidates(c);
  EXPECT_LT(distanceTo(f.best(), 2.0, 1.0), 0.2);
  EXPECT_GT(f.best().weight, 0.95);
}

TEST(PoseCandidates, AnUnexplainedHeavyCandidateChallengesButIsNotTheOutputYet) {
  Mhkf f(MhkfParams{});
  f.reset({2.0, 1.0, 30.0 * kRadPerDeg}, diagCov(0.1, 3.0));
  const std::array<PoseCandidate, 2> c{PoseCandidate{0.9, -2.0, -1.0, 210.0, 0.2, 3.0},
                                       PoseCandidate{0.1, 0.0, 2.0, 90.0, 0.2, 3.0}};
  const Status st = f.updatePoseCandidates(c);
  EXPECT_TRUE(st.has(kChallenged));
  EXPECT_EQ(f.diagnostics().pose_challengers, 1u);  // the light candidate (0.1 < 0.3) does not
  int challengers = 0;
  for (const Hypothesis& h : f.hypotheses())
    if (h.tentative) {
      ++challengers;
      EXPECT_LT(distanceTo(h, -2.0, -1.0), 1e-9);
    }
  EXPECT_EQ(challengers, 1);
  EXPECT_LT(distanceTo(f.best(), 2.0, 1.0), 1e-9) << "the incumbent stays the output until verified";
}

TEST(PoseCandidates, HostileInputIsRejectedAndChangesNothing) {
  Mhkf f(MhkfParams{});
  f.reset({1.0, -1.0, 0.2}, diagCov(0.3, 5.0));
  const Hypothesis before = f.best();
  const double nan = std::nan("");
  const std::array<PoseCandidate, 1> bad[] = {
      {PoseCandidate{nan, 0.0, 0.0, 0.0, 0.2, 3.0}},  {PoseCandidate{1.0, nan, 0.0, 0.0, 0.2, 3.0}},
      {PoseCandidate{-1.0, 0.0, 0.0, 0.0, 0.2, 3.0}}, {PoseCandidate{1.0, 0.0, 0.0, 0.0, 0.0, 3.0}},
      {PoseCandidate{1.0, 0.0, 0.0, 0.0, 0.2, -1.0}}, {PoseCandidate{0.0, 0.0, 0.0, 0.0, 0.2, 3.0}},
      {PoseCandidate{1.0, 1e9, 0.0, 0.0, 0.2, 3.0}},  {PoseCandidate{1.0, 0.0, 0.0, INFINITY, 0.2, 3.0}}};
  for (const auto& c : bad) {
    const Status st = f.updatePoseCandidates(c);
    EXPECT_TRUE(st.has(kRejectedInput));
  }
  std::array<PoseCandidate, Mhkf::kMaxPoseCandidates + 1> many{};
  for (auto& c : many) c = PoseCandidate{1.0, 0.0, 0.0, 0.0, 0.2, 3.0};
  EXPECT_TRUE(f.updatePoseCandidates(many).has(kRejectedInput));
  EXPECT_EQ(f.diagnostics().rejected_inputs, 9u);
  ASSERT_EQ(f.size(), 1);
  EXPECT_EQ(f.best().mean, before.mean);
  EXPECT_EQ(f.best().cov, before.cov);
  EXPECT_EQ(f.diagnostics().pose_updates, 0u);
}

}  // namespace
}  // namespace natlm::mhkf
