// Per-frame cost of band extraction and of band matching on a flat synthetic world.
#include <benchmark/benchmark.h>

#include "natlm/landmarks/bands.hpp"
#include "natlm/landmarks/edit_distance.hpp"
#include "natlm/landmarks/synthetic_world.hpp"
#include "natlm/landmarks/triangulation.hpp"

namespace natlm::landmarks {
namespace {

struct Fixture {
  Fixture() {
    FlatCamera cam;
    cam.noise_sigma = 3.0;
    cam.rows = 9;
    std::uint64_t rng = 5;
    const FlatWorld w = randomFlatWorld(2, 6.5, 5.0, 8);
    renderFlatScan(w, cam, a, rng, sa);
    renderFlatScan(w, cam, b, rng, sb);
    BandExtractor ex(BandParams{});
    ex.extract(sa, ba);
    ex.extract(sb, bb);
  }
  Pose2 a{-1.0, -1.0, 90.0}, b{1.5, -1.0, 95.0};
  HorizonScan sa, sb;
  std::vector<ColourBand> ba, bb;
};

void BM_ExtractBands(benchmark::State& state) {
  Fixture f;
  BandExtractor ex(BandParams{});
  std::vector<ColourBand> bands;
  bands.reserve(128);
  for (auto _ : state) benchmark::DoNotOptimize(ex.extract(f.sa, bands));
}
BENCHMARK(BM_ExtractBands);

void BM_MatchBandsGated(benchmark::State& state) {
  Fixture f;
  BandMatcher m(MatchParams{});
  const PairGate gate = triangulationGate(f.a, f.ba, f.b, f.bb, TriangulationParams{});
  for (auto _ : state) benchmark::DoNotOptimize(m.match(f.ba, f.bb, gate).distance);
}
BENCHMARK(BM_MatchBandsGated);

void BM_EditDistanceReport(benchmark::State& state) {
  Fixture f;
  for (auto _ : state) benchmark::DoNotOptimize(editDistanceReport(f.ba, f.bb, 30.0).distance);
}
BENCHMARK(BM_EditDistanceReport);

}  // namespace
}  // namespace natlm::landmarks

BENCHMARK_MAIN();
