// Google Benchmark: the per-sample costs of the DDS path outside Fast DDS itself: C++ <-> IDL
// conversion, verify(), the team summary codec and the von Mises fit.
#include <benchmark/benchmark.h>

#include <cmath>

#include "natlm/dds/convert.hpp"
#include "natlm/team/team_summary_codec.hpp"
#include "natlm/team/von_mises.hpp"

using namespace natlm;
using namespace natlm::dds;
using namespace natlm::team;

namespace {

HeadingLikelihood likelihood() {
  HeadingLikelihood h;
  h.stamp_us = 1;
  h.player = 1;
  h.p.resize(360);
  const VonMisesMode modes[] = {{40.0f, 50.0f, 0.5f}, {220.0f, 20.0f, 0.3f}};
  reconstructLikelihood(modes, h.p);
  return h;
}

void BM_ToFromIdl(benchmark::State& state) {
  const HeadingLikelihood h = likelihood();
  idl::HeadingLikelihood i;
  HeadingLikelihood back = h;
  for (auto _ : state) {
    toIdl(h, 0, i);
    benchmark::DoNotOptimize(fromIdl(i, back));
  }
}
BENCHMARK(BM_ToFromIdl);

void BM_VerifyHeading(benchmark::State& state) {
  const HeadingLikelihood h = likelihood();
  for (auto _ : state) benchmark::DoNotOptimize(verify(h, VerifyContext{}));
}
BENCHMARK(BM_VerifyHeading);

void BM_TeamSummaryEncodeDecode(benchmark::State& state) {
  TeamSummary s;
  s.stamp_us = 1;
  s.player = 1;
  s.n_modes = 3;
  TeamSummary d;
  for (auto _ : state) {
    const auto bytes = encodeTeamSummary(s);
    benchmark::DoNotOptimize(decodeTeamSummary(bytes, d));
  }
}
BENCHMARK(BM_TeamSummaryEncodeDecode);

void BM_FitVonMises(benchmark::State& state) {
  const HeadingLikelihood h = likelihood();
  std::array<VonMisesMode, 3> out{};
  for (auto _ : state) benchmark::DoNotOptimize(fitVonMises(h.p, out));
}
BENCHMARK(BM_FitVonMises);

}  // namespace

BENCHMARK_MAIN();
