// Throughput of the results reader and of heading scoring (not run by CTest; never asserted).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "natlm/eval/heading_scoring.hpp"
#include "natlm/eval/results_io.hpp"

namespace {

std::string resultLine(int bins) {
  std::string s = "{\"image\": \"images/frame_0000.png\", \"method\": \"xcorr\", \"likelihood\": [";
  char buf[32];
  for (int k = 0; k < bins; ++k) {
    const double p = std::exp(-0.5 * std::pow((k - bins / 3) / 8.0, 2)) + 0.01;
    std::snprintf(buf, sizeof buf, "%s%.6g", k ? ", " : "", p);
    s += buf;
  }
  return s + "], \"elapsed_us\": 41.7, \"confidence\": 0.5}";
}

void BM_ParseResultLine(benchmark::State& st) {
  const std::string line = resultLine(static_cast<int>(st.range(0)));
  natlm::eval::ResultRecord r;
  std::vector<std::string> warnings;
  for (auto _ : st) {
    natlm::eval::parseResultLine(line, "bench", 1, r, warnings);
    warnings.clear();
    benchmark::DoNotOptimize(r.likelihood.data());
  }
  st.SetBytesProcessed(static_cast<std::int64_t>(st.iterations()) * static_cast<std::int64_t>(line.size()));
}
BENCHMARK(BM_ParseResultLine)->Arg(360)->Arg(720)->Arg(1440)->Arg(2880);

void BM_ScoreFrame(benchmark::State& st) {
  std::vector<double> p(static_cast<std::size_t>(st.range(0)));
  double sum = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) sum += p[k] = 1.0 + std::sin(0.1 * static_cast<double>(k));
  for (double& x : p) x /= sum;
  for (auto _ : st) benchmark::DoNotOptimize(natlm::eval::scoreFrame(p, 123.4, std::nullopt));
}
BENCHMARK(BM_ScoreFrame)->Arg(360)->Arg(720)->Arg(1440)->Arg(2880);

}  // namespace

BENCHMARK_MAIN();
