// The per-frame path allocates nothing: global operator new is counted around filter cycles.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"
#include "natlm/mhkf/simulated_heading.hpp"

namespace {
std::atomic<long> g_allocs{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocs.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace natlm::mhkf {
namespace {

TEST(NoAllocation, FilterCyclesAfterStartUp) {
  MhkfParams params;
  Mhkf f(params);
  SimulatedHeading sh(SimulatedHeadingParams{});
  HeadingLikelihood h;
  const std::array<FieldFeature, 3> feats{FieldFeature{FeatureKind::kGoalpost, 2.6, 15.0, 0.1, 2.0},
                                          FieldFeature{FeatureKind::kCorner, 2.3, 27.0, 0.1, 2.0},
                                          FieldFeature{FeatureKind::kTJunction, 3.2, 35.0, 0.1, 2.0}};
  sh.make(10.0, 0, 1, h);  // sizes the likelihood once
  const long before = g_allocs.load();
  ASSERT_GT(before, 0) << "the counting operator new is not in use";
  for (int i = 0; i < 200; ++i) {
    const std::int64_t t = 33333 * (i + 1);
    f.predict({0.01, 0.0, 0.3}, t);
    if (i == 100) f.kidnapped();
    f.updateFeatures(feats);
    sh.make(10.0 + 0.3 * i, t, 1, h);
    f.updateHeading(h);
  }
  EXPECT_EQ(g_allocs.load() - before, 0);
}

}  // namespace
}  // namespace natlm::mhkf
