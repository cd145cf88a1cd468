// The per-frame path allocates nothing: global operator new is counted around filter cycles.

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include <array>

#include "natlm/mhkf/mhkf.hpp"
#include "natlm/mhkf/params.hpp"
#include "natlm/mhkf/simulated_heading.hpp"

#include "counting_new.hpp"

namespace natlm::mhkf {
namespace {

// The cycles, with the configured constant model or with a ring's distances (a 1440-bin table).
void runCycles(const MhkfParams& params) {
  Mhkf f(params);
  SimulatedHeading sh(SimulatedHeadingParams{});
  HeadingLikelihood h;
  const std::array<FieldFeature, 3> feats{FieldFeature{FeatureKind::kGoalpost, 2.6, 15.0, 0.1, 2.0},
                                          FieldFeature{FeatureKind::kCorner, 2.3, 27.0, 0.1, 2.0},
                                          FieldFeature{FeatureKind::kTJunction, 3.2, 35.0, 0.1, 2.0}};
  sh.make(10.0, 0, 1, h);  // sizes the likelihood once
  const long before = natlm::testsupport::allocations();
  ASSERT_GT(before, 0) << "the counting operator new is not in use";
  for (int i = 0; i < 200; ++i) {
    const std::int64_t t = 33333 * (i + 1);
    f.predict({0.01, 0.0, 0.3}, t);
    if (i == 100) f.kidnapped();
    f.updateFeatures(feats);
    sh.make(10.0 + 0.3 * i, t, 1, h);
    f.updateHeading(h);
    if (i % 20 == 0) {  // a relocalisation now and then (after the kidnap it seeds)
      const std::array<PoseCandidate, 2> c{PoseCandidate{0.7, 1.0, 0.5, 20.0, 0.2, 3.0},
                                           PoseCandidate{0.3, -1.0, -0.5, 200.0, 0.2, 3.0}};
      f.updatePoseCandidates(c);
    }
  }
  EXPECT_EQ(natlm::testsupport::allocations() - before, 0);
}

TEST(NoAllocation, FilterCyclesAfterStartUp) { runCycles(MhkfParams{}); }

TEST(NoAllocation, TheSequentialTestsTheTwinAndTheirReseeds) {
  // The contradiction paths: a likelihood at the mirrored twin's centre-heading (the twin comes
  // in), then features of another place (the feature test re-seeds from remembered features), then a
  // likelihood pointing nowhere the set predicts (the heading test).
  MhkfParams params;
  Mhkf f(params);
  f.reset({2.0, 1.0, 0.5}, Eigen::Vector3d(0.01, 0.01, 0.003).asDiagonal());
  SimulatedHeadingParams shp;
  shp.wrong_mode_prob = 0.0;
  shp.flat_prob = 0.0;
  SimulatedHeading sh(shp);
  HeadingLikelihood h;
  sh.make(10.0, 0, 1, h);
  const std::array<FieldFeature, 2> here{FieldFeature{FeatureKind::kGoalpost, 2.6, 15.0, 0.1, 2.0},
                                         FieldFeature{FeatureKind::kCorner, 2.3, 27.0, 0.1, 2.0}};
  const std::array<FieldFeature, 2> elsewhere{FieldFeature{FeatureKind::kPenaltySpot, 0.7, -60.0, 0.05, 1.0},
                                              FieldFeature{FeatureKind::kCentreCircle, 0.8, 80.0, 0.05, 1.0}};
  const double twin_centre = params.surround.centreHeadingDeg(-2.0, -1.0, 0.5 + 3.14159265358979);
  const long before = natlm::testsupport::allocations();
  for (int i = 0; i < 300; ++i) {
    const std::int64_t t = 100000 * (i + 1);  // 10 Hz: every likelihood counts fully
    f.predict({0.0, 0.0, 0.0}, t);
    f.updateFeatures(i < 100 ? std::span<const FieldFeature>(here)
                             : std::span<const FieldFeature>(elsewhere));
    sh.make(i < 100 ? twin_centre : 10.0 + 97.0 * i, t, 1, h);
    f.updateHeading(h);
  }
  EXPECT_EQ(natlm::testsupport::allocations() - before, 0);
  EXPECT_GE(f.diagnostics().twin_challenges, 1u);
  EXPECT_GE(f.diagnostics().feature_reseeds + f.diagnostics().heading_reseeds, 1u);
}

TEST(NoAllocation, FilterCyclesWithARingThatKnowsDistances) {
  MhkfParams params;
  // A static array, not a vector: this file replaces operator new, so no heap use of its own here.
  static std::array<float, 1440> ring;
  ring.fill(6.0f);
  for (std::size_t k = 0; k < 200; ++k) ring[k] = 0.0f;  // unknown bins: the configured constant
  applyRingDistances(params, ring);
  ASSERT_FALSE(params.surround.isConstant());
  runCycles(params);
}

}  // namespace
}  // namespace natlm::mhkf
