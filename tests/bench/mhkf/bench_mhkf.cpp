// One filter cycle with 12 hypotheses: predict + 3 field features + a 360-bin heading likelihood.
// Target: <= 100 microseconds. Each iteration restores the same 12 hypotheses first
// (BM_RestoreOnly measures that part alone), so merging and pruning cannot shrink the set.
// BM_CycleTwinEnters: the same cycle in which the heading's sequential test brings the mirrored
// twin in (a 13th hypothesis before pruning); BM_CycleReseedFromMemory: a cycle in which the
// feature test re-seeds challengers from 16 remembered features (the worst cycle a contradiction
// costs, once per contradiction).
#include <array>
#include <cmath>
#include <numbers>

#include <benchmark/benchmark.h>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"
#include "natlm/mhkf/simulated_heading.hpp"

namespace {

using namespace natlm;
using namespace natlm::mhkf;

struct Fixture {
  MhkfParams params;
  std::array<Hypothesis, 12> init{};
  std::array<FieldFeature, 3> features{};
  HeadingLikelihood heading;

  Fixture() {
    // Six places one metre apart and their mirrored twins: twelve distinct hypotheses.
    const Eigen::Matrix3d p = Eigen::Vector3d(0.15 * 0.15, 0.15 * 0.15, std::pow(5.0 * kRadPerDeg, 2)).asDiagonal();
    for (int i = 0; i < 6; ++i) {
      const double x = 1.0 + 0.5 * i, y = -1.0 + 0.4 * i, th = 0.3 + 0.05 * i;
      init[static_cast<std::size_t>(2 * i)] = Hypothesis{1.0 / 12, {x, y, th}, p, 0};
      init[static_cast<std::size_t>(2 * i + 1)] = Hypothesis{1.0 / 12, {-x, -y, th + std::numbers::pi}, p, 0};
    }
    // What a robot at (2, 0, 0.35 rad) sees: a goal post, a corner, a T junction.
    const double x = 2.0, y = 0.0, th = 0.35;
    auto rb = [&](double lx, double ly, FeatureKind k) {
      return FieldFeature{k, std::hypot(lx - x, ly - y), wrap180(std::atan2(ly - y, lx - x) * kDegPerRad - th * kDegPerRad),
                          0.1, 2.0};
    };
    features = {rb(4.5, 0.8, FeatureKind::kGoalpost), rb(3.9, 1.1, FeatureKind::kCorner),
                rb(4.5, 2.0, FeatureKind::kTJunction)};
    SimulatedHeadingParams shp;
    shp.flat_prob = 0.0;
    shp.wrong_mode_prob = 0.0;
    SimulatedHeading sh(shp);
    sh.make(params.surround.centreHeadingDeg(x, y, th), 0, 1, heading);
  }
};

void BM_FilterCycle12(benchmark::State& state) {
  Fixture fx;
  Mhkf f(fx.params);
  std::int64_t t = 0;
  for (auto _ : state) {
    f.setHypotheses(fx.init);
    t += 33333;
    f.predict({0.01, 0.0, 0.5}, t);
    fx.heading.stamp_us = t;
    f.updateFeatures(fx.features);
    f.updateHeading(fx.heading);
    benchmark::DoNotOptimize(f.best());
  }
  state.counters["hypotheses_after"] = f.size();
}
BENCHMARK(BM_FilterCycle12)->Unit(benchmark::kMicrosecond);

void BM_CycleTwinEnters(benchmark::State& state) {
  // One hypothesis on the twin of the pose the likelihood says (plus 11 others far from both): the
  // twin test crosses on every cycle (a first likelihood counts fully).
  Fixture fx;
  fx.params.independent_s = 0.0;
  fx.params.twin_llr_nats = 2.5;  // (one frame of this likelihood gives 2.9 nats)
  std::array<Hypothesis, 12> init = fx.init;
  init[0] = Hypothesis{0.9, {-2.0, 0.0, 0.35 + std::numbers::pi}, init[0].cov, 0};
  for (std::size_t i = 1; i < init.size(); ++i)  // along the far touch line, 0.5 m apart
    init[i] = Hypothesis{0.1 / 11.0, {-3.0 + 0.5 * static_cast<double>(i), 2.6, 0.3}, init[0].cov, 0};
  Mhkf f(fx.params);
  std::int64_t t = 0;
  for (auto _ : state) {
    f.setHypotheses(init);
    t += 33333;
    f.predict({0.01, 0.0, 0.5}, t);
    fx.heading.stamp_us = t;
    f.updateFeatures(fx.features);
    f.updateHeading(fx.heading);
    benchmark::DoNotOptimize(f.best());
  }
  state.counters["twins"] =
      static_cast<double>(f.diagnostics().twin_challenges) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CycleTwinEnters)->Unit(benchmark::kMicrosecond);

void BM_CycleReseedFromMemory(benchmark::State& state) {
  // Features of another place every cycle, and a feature threshold one frame crosses: every cycle
  // re-seeds challengers from the 16 remembered features.
  Fixture fx;
  fx.params.feature_llr_nats = 0.1;
  Mhkf f(fx.params);
  // (features no restored hypothesis can explain: each is within 0.4 m of a landmark none is near)
  const std::array<FieldFeature, 3> elsewhere{FieldFeature{FeatureKind::kGoalpost, 0.4, -60.0, 0.05, 1.0},
                                              FieldFeature{FeatureKind::kCentreCircle, 0.4, 80.0, 0.05, 1.0},
                                              FieldFeature{FeatureKind::kTJunction, 0.3, 10.0, 0.05, 1.0}};
  std::int64_t t = 0;
  for (int i = 0; i < 8; ++i) {  // fill the memory
    t += 33333;
    f.predict({0.01, 0.0, 0.5}, t);
    f.updateFeatures(elsewhere);
  }
  for (auto _ : state) {
    f.setHypotheses(fx.init);
    t += 33333;
    f.predict({0.01, 0.0, 0.5}, t);
    fx.heading.stamp_us = t;
    f.updateHeading(fx.heading);
    f.updateFeatures(elsewhere);
    benchmark::DoNotOptimize(f.best());
  }
  state.counters["reseeds"] =
      static_cast<double>(f.diagnostics().reseeds) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CycleReseedFromMemory)->Unit(benchmark::kMicrosecond);

void BM_RestoreOnly(benchmark::State& state) {
  Fixture fx;
  Mhkf f(fx.params);
  for (auto _ : state) {
    f.setHypotheses(fx.init);
    benchmark::DoNotOptimize(f.best());
  }
}
BENCHMARK(BM_RestoreOnly)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
