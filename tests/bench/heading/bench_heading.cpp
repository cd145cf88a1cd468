// Per-frame cost of each heading method on the same input: a 320-pixel horizon band (45 rows) against a
// 0.25-degree ring. Run: build/bin/bench_heading (see README "Figures").
#include <benchmark/benchmark.h>

#include "natlm/core/config.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/heading/position_matcher.hpp"
#include "natlm/horizon/frame_from_mat.hpp"
#include "natlm/horizon/horizon_sampler.hpp"
#include "natlm/horizon/params.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>
#include "synthetic.hpp"

namespace {

void runEstimator(benchmark::State& state, natlm::heading::Estimator& est, double distance_m) {
  const auto world = natlm::test::SegmentWorld::random(1, 40);
  auto ring = natlm::test::ringOf(world, 0.25, 45);
  // A ring that knows distances (a round room of this radius): "default" then warps it to every
  // position of its grid (docs/heading.md).
  if (distance_m > 0.0)
    ring.distance_m.assign(static_cast<std::size_t>(ring.bins), static_cast<float>(distance_m));
  auto scan = natlm::test::scanOf(world, 123.0, 320, 299.0, 45);
  scan.finite = true;  // as the horizon sampler delivers it (its values need no check for NaN)
  est.prepare(ring);
  natlm::HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  for (auto _ : state) {
    est.estimate(scan, h);
    benchmark::DoNotOptimize(h.p.data());
  }
}

void runMethod(benchmark::State& state, const char* method, double distance_m = 0.0) {
  // The shipped parameters (config/heading.yml), as natlm locate and the plugins use them.
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/heading.yml");
  auto est = natlm::heading::makeEstimator(method, &cfg);
  runEstimator(state, *est, distance_m);
}

// The sampling that comes before any method: a 320x240 BGR frame, the shipped config/horizon.yml band;
// with the SSE2 rows a CPU without AVX2 runs (a Nao V6's Atom), and the portable loop.
void sampleBgr(benchmark::State& state, bool simd, bool avx2) {
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/horizon.yml");
  auto params = natlm::horizon::loadSamplerParams(cfg);
  params.simd = simd;
  params.avx2 = avx2;
  const natlm::horizon::HorizonSampler sampler(params);
  cv::Mat img(240, 320, CV_8UC3);
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
  const natlm::CameraIntrinsics cam{320, 240, 299.0, 299.0, 159.5, 119.5, 0.5};
  natlm::HorizonScan scan;
  for (auto _ : state) {
    sampler.sample(natlm::horizon::frameFromMat(img, {0, 100, 319, 112}, cam), scan);
    benchmark::DoNotOptimize(scan.y.data());
  }
}
void BM_HorizonSampler(benchmark::State& state) { sampleBgr(state, true, true); }
void BM_HorizonSamplerSse2(benchmark::State& state) { sampleBgr(state, true, false); }
void BM_HorizonSamplerPortable(benchmark::State& state) { sampleBgr(state, false, false); }

// The same band from a YUYV (YUV422) frame, the format the Nao's camera delivers to a firmware.
void BM_HorizonSamplerYuyv(benchmark::State& state) {
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/horizon.yml");
  const natlm::horizon::HorizonSampler sampler(natlm::horizon::loadSamplerParams(cfg));
  cv::Mat img(240, 640, CV_8UC1);  // 320 pixels of 2 bytes per row
  cv::randu(img, cv::Scalar::all(0), cv::Scalar::all(255));
  natlm::CameraFrame frame;
  frame.image = natlm::ImageView{img.data, 320, 240, img.step[0], natlm::PixelFormat::kYuyv};
  frame.horizon = {0, 100, 319, 112};
  frame.intrinsics = {320, 240, 299.0, 299.0, 159.5, 119.5, 0.5};
  natlm::HorizonScan scan;
  for (auto _ : state) {
    sampler.sample(frame, scan);
    benchmark::DoNotOptimize(scan.y.data());
  }
}

// A world whose colours also change with the height (every segment striped in its own phase), so
// that a view whose horizon is off fits best at another offset: what the horizon search costs. The
// view's kinematic horizon lies `error_px` reference pixels above the true one (0, 1, 2, 3 degrees:
// 0, 5, 10, 16 px).
natlm::HorizonScan stripedScan(const natlm::test::SegmentWorld& world, double heading, double error_px) {
  natlm::HorizonScan s = natlm::test::scanOf(world, heading);
  for (int r = 0; r < s.rows; ++r) {
    const double t = s.row_offset_px[static_cast<std::size_t>(r)] - error_px;
    for (int c = 0; c < s.cols; ++c) {
      const int k = world.at(heading + s.bearing_deg[static_cast<std::size_t>(c)]);
      const auto g = static_cast<float>(0.6 + 0.4 * std::sin(2.0 * 3.14159265358979 * t / 40.0 + k));
      const std::size_t i = s.at(r, c);
      s.y[i] *= g;
      s.u[i] = 128.0f + (s.u[i] - 128.0f) * g;
      s.v[i] = 128.0f + (s.v[i] - 128.0f) * (1.6f - g);
    }
  }
  s.finite = true;
  return s;
}

void BM_DefaultHorizonOff(benchmark::State& state) {
  const auto world = natlm::test::SegmentWorld::random(1, 40);
  std::vector<natlm::HorizonScan> scans;
  std::vector<natlm::ring::CalibrationView> views;
  const double half = std::atan2(159.5, 299.0) * 180.0 / 3.14159265358979;
  for (int i = 0; i < 9; ++i) scans.push_back(stripedScan(world, 40.0 * i - half, 0.0));
  for (int i = 0; i < 9; ++i) views.push_back({&scans[static_cast<std::size_t>(i)], 40.0 * i - half});
  const auto ring = natlm::ring::buildRing(views, 0.25);
  const auto scan = stripedScan(world, 123.0, static_cast<double>(state.range(0)));
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/heading.yml");
  auto est = natlm::heading::makeEstimator("default", &cfg);
  est->prepare(ring);
  natlm::HeadingLikelihood h;
  h.p.assign(360, 0.0f);
  for (auto _ : state) {
    est->estimate(scan, h);
    benchmark::DoNotOptimize(h.p.data());
  }
  state.counters["horizon_deg"] = h.horizon_offset_deg;
}

void BM_Binning(benchmark::State& s) { runMethod(s, "binning"); }
void BM_CrossCorrelation(benchmark::State& s) { runMethod(s, "xcorr"); }
void BM_Default(benchmark::State& s) { runMethod(s, "default"); }
void BM_DefaultRingWithDistances(benchmark::State& s) { runMethod(s, "default", 6.0); }
// The shipped default with one rigid template (parts: 1): what the sliding parts cost.
void BM_DefaultRigid(benchmark::State& s) {
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/heading.yml");
  auto params = natlm::heading::loadDefaultParams(&cfg);
  params.plain.parts = params.warped.parts = 1;
  natlm::heading::PositionMatcher est(params);
  runEstimator(s, est, 0.0);
}

// The shipped default searched coarse to fine (coarse_peaks: 2; the shipped full search has 0).
void BM_DefaultCoarseToFine(benchmark::State& s) {
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/heading.yml");
  auto params = natlm::heading::loadDefaultParams(&cfg);
  params.plain.coarse_peaks = params.warped.coarse_peaks = 2;
  natlm::heading::PositionMatcher est(params);
  runEstimator(s, est, 0.0);
}

// The shipped default without the mean colour and contrast terms: what those cost.
void BM_DefaultCorrelationOnly(benchmark::State& s) {
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/heading.yml");
  auto params = natlm::heading::loadDefaultParams(&cfg);
  params.plain.mean_weight = params.warped.mean_weight = 0.0;
  params.plain.contrast_weight = params.warped.contrast_weight = 0.0;
  natlm::heading::PositionMatcher est(params);
  runEstimator(s, est, 0.0);
}

// The shipped default with one vector version of its kernel (default.kernel_isa): "sse2" is what a
// CPU without AVX runs (a Nao V6's Atom E3845), "portable" the plain C++ loops. The few functions
// GCC clones per CPU (target_clones) still take this CPU's widest version, so on an older CPU the
// time is somewhat higher than "sse2" shows here.
void BM_DefaultKernel(benchmark::State& s, const char* isa) {
  const auto cfg = natlm::Config::load(std::string(NATLM_SOURCE_DIR) + "/config/heading.yml");
  auto params = natlm::heading::loadDefaultParams(&cfg);
  params.plain.kernel_isa = params.warped.kernel_isa = isa;
  natlm::heading::PositionMatcher est(params);
  try {
    runEstimator(s, est, 0.0);
  } catch (const std::invalid_argument& e) {
    s.SkipWithError(e.what());  // this CPU cannot run it
  }
}

}  // namespace

BENCHMARK(BM_HorizonSampler)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HorizonSamplerSse2)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HorizonSamplerPortable)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_HorizonSamplerYuyv)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Binning)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CrossCorrelation)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Default)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultCoarseToFine)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultRigid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultCorrelationOnly)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultRingWithDistances)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DefaultHorizonOff)->Arg(0)->Arg(5)->Arg(10)->Arg(16)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DefaultKernel, avx512, "avx512")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DefaultKernel, avx2, "avx2")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DefaultKernel, sse2, "sse2")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DefaultKernel, portable, "portable")->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
