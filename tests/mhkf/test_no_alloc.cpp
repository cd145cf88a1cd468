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
