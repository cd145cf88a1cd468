// The default estimator's correlation kernels: every version this CPU runs against a direct sum, the
// fixed-point one against the float one, the run-time choice and the configured one (kernel_isa).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "natlm/core/config.hpp"
#include "natlm/heading/estimator.hpp"

#include "natlm/heading/correlation_kernel.hpp"
#include "natlm/heading/fast_math.hpp"
#include "natlm/heading/horizon_matcher.hpp"
#include "refusals.hpp"
#include "synthetic.hpp"

using namespace natlm;
using heading::KernelIsa;

namespace {

const KernelIsa kAll[] = {KernelIsa::kPortable, KernelIsa::kSse2, KernelIsa::kAvx2, KernelIsa::kAvx512};

// A ring of `total` values in [0, 255] and a line with zero mean, as the estimator makes them.
struct Inputs {
  std::vector<float> ring, line;
};
Inputs randomInputs(unsigned seed, int total, int span) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> pix(0.0f, 255.0f), w(0.0f, 1.0f);
  Inputs in;
  for (int i = 0; i < total; ++i) in.ring.push_back(pix(rng));
  double mean = 0.0;
  for (int j = 0; j < span; ++j) in.line.push_back(pix(rng));
  for (float x : in.line) mean += x;
  mean /= span;
  for (float& x : in.line) x = w(rng) * static_cast<float>(x - mean);
  double s = 0.0;  // exactly zero mean is not needed; near it, as the estimator's weighted lines
  for (float x : in.line) s += x;
  for (float& x : in.line) x -= static_cast<float>(s / span);
  return in;
}

double directSum(const Inputs& in, int span, int c) {
  double s = 0.0;
  for (int j = 0; j < span; ++j)
    s += static_cast<double>(in.line[static_cast<std::size_t>(j)]) * in.ring[static_cast<std::size_t>(c + j)];
  return s;
}

}  // namespace

TEST(FastLog, WithinTwoHundredThousandthsOfStdLog) {
  double worst = 0.0;
  for (double x = 1e-6; x < 1e6; x *= 1.0007) {
    const auto f = static_cast<float>(x);
    worst = std::max(worst,
                     std::fabs(static_cast<double>(heading::fastLn(f)) - std::log(static_cast<double>(f))));
  }
  EXPECT_LT(worst, 2e-5);
  EXPECT_EQ(heading::fastLn(1.0f), 0.0f);
  EXPECT_NEAR(heading::fastLn(2.0f), std::log(2.0), 1e-6);
}

TEST(FastExp, WithinHalfAMillionthOfStdExpRelatively) {
  double worst = 0.0;
  for (double x = -87.0; x <= 88.0; x += 0.000913) {
    const auto f = static_cast<float>(x);
    const double e = std::exp(static_cast<double>(f));
    worst = std::max(worst, std::fabs(static_cast<double>(heading::fastExp(f)) - e) / e);
  }
  EXPECT_LT(worst, 5e-7);
  EXPECT_EQ(heading::fastExp(0.0f), 1.0f);
  // Beyond the range it clamps: a normal float, never zero or infinite.
  EXPECT_GT(heading::fastExp(-1000.0f), 0.0f);
  EXPECT_LT(heading::fastExp(-1000.0f), 1e-37f);
  EXPECT_TRUE(std::isfinite(heading::fastExp(1000.0f)));
}

TEST(CorrelationKernel, TheRunTimeChoiceRunsHere) {
  EXPECT_TRUE(heading::kernelIsaSupported(KernelIsa::kPortable));
  EXPECT_TRUE(heading::kernelIsaSupported(heading::bestKernelIsa()));
  EXPECT_TRUE(heading::fixedKernelIsaSupported(heading::bestFixedKernelIsa()));
#if defined(__x86_64__) && defined(__GNUC__)
  // Where the vector extensions are there, they are used.
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    EXPECT_NE(heading::bestKernelIsa(), KernelIsa::kPortable);
    EXPECT_NE(heading::bestFixedKernelIsa(), KernelIsa::kPortable);
  }
#endif
}

TEST(CorrelationKernel, AHandComputedExample) {
  // line (1, 2) on ring 0, 1, 2, ...: acc[c] = c + 2 (c + 1) = 3c + 2.
  std::vector<float> ring(600);
  for (std::size_t i = 0; i < ring.size(); ++i) ring[i] = static_cast<float>(i);
  const float line[2] = {1.0f, 2.0f};
  for (KernelIsa isa : kAll) {
    if (!heading::kernelIsaSupported(isa)) continue;
    std::vector<float> acc(heading::roundUpToShiftBlock(180), -1.0f);
    heading::correlateShifts(isa, line, 2, ring.data(), 180, acc.data());
    for (int c = 0; c < 180; ++c)
      ASSERT_EQ(acc[static_cast<std::size_t>(c)], static_cast<float>(3 * c + 2))
          << heading::kernelIsaName(isa);
  }
}

TEST(CorrelationKernel, EveryVersionEqualsTheDirectSum) {
  for (int n : {36, 180, 200}) {
    for (int span : {1, 5, 28, 91}) {
      const auto in = randomInputs(static_cast<unsigned>(n * 131 + span),
                                   3 * n + heading::kKernelShiftBlock + span, span);
      std::vector<float> fma;
      for (KernelIsa isa : kAll) {
        if (!heading::kernelIsaSupported(isa)) continue;
        std::vector<float> acc(heading::roundUpToShiftBlock(n));
        heading::correlateShifts(isa, in.line.data(), span, in.ring.data(), n, acc.data());
        for (int c = 0; c < n; ++c) {
          const double ref = directSum(in, span, c);
          ASSERT_NEAR(acc[static_cast<std::size_t>(c)], ref, 1e-5 * (1.0 + std::fabs(ref)) * span)
              << heading::kernelIsaName(isa) << " n " << n << " span " << span << " c " << c;
        }
        // The two FMA versions add in the same order: the same bits (sse2 runs the portable code).
        if (isa == KernelIsa::kAvx2 || isa == KernelIsa::kAvx512) {
          acc.resize(static_cast<std::size_t>(n));
          if (fma.empty())
            fma = acc;
          else
            EXPECT_EQ(acc, fma) << "avx2 and avx512 differ";
        }
      }
    }
  }
}

TEST(CorrelationKernel, RingAndLinePacking) {
  // (r - 128) * 256: 128 -> 0, 129 -> 256, 127.5 -> -128, 255 -> 32512; the last entry's partner is 0.
  const float ring[4] = {128.0f, 129.0f, 127.5f, 255.0f};
  std::int32_t pairs[4];
  heading::packRingPairs(ring, 4, pairs);
  auto lo = [](std::int32_t p) { return static_cast<std::int16_t>(static_cast<std::uint32_t>(p) & 0xFFFFu); };
  auto hi = [](std::int32_t p) { return static_cast<std::int16_t>(static_cast<std::uint32_t>(p) >> 16); };
  EXPECT_EQ(lo(pairs[0]), 0);
  EXPECT_EQ(hi(pairs[0]), 256);
  EXPECT_EQ(lo(pairs[1]), 256);
  EXPECT_EQ(hi(pairs[1]), -128);
  EXPECT_EQ(lo(pairs[3]), 32512);
  EXPECT_EQ(hi(pairs[3]), 0);
  // A line of three with norm bound 4: s = min(32767 / 4, (65536 - 3) / (sqrt(3) * 4)) = 8191.75;
  // 2 s = 16383.5 rounds to even, 16384; the odd span gets a 0 after it.
  const float line[3] = {2.0f, -1.0f, 0.5f};
  std::int16_t lq[4] = {9, 9, 9, 9};
  const float s = heading::packLine(line, 3, 4.0f, lq);
  EXPECT_FLOAT_EQ(s, 8191.75f);
  // Rounded: 16384, -8192, 4096, summing to 12288, which is taken back evenly: 4096 from each.
  EXPECT_EQ(lq[0], 12288);
  EXPECT_EQ(lq[1], -12288);
  EXPECT_EQ(lq[2], 0);
  EXPECT_EQ(lq[3], 0);
  // A rest that does not divide: 1.3, 1.3, -1.3, 0 at s = (65536 - 4) / (2 * 32767) (norm bound
  // 32767) round to 1, 1, -1, 0: sum 1, one step from the first value.
  const float line4[4] = {1.3f, 1.3f, -1.3f, 0.0f};
  std::int16_t q4[4];
  EXPECT_NEAR(heading::packLine(line4, 4, 32767.0f, q4), 65532.0 / 65534.0, 1e-6);
  EXPECT_EQ(q4[0], 0);
  EXPECT_EQ(q4[1], 1);
  EXPECT_EQ(q4[2], -1);
  EXPECT_EQ(q4[3], 0);
  EXPECT_EQ(heading::packLine(line, 3, 0.0f, lq), 0.0f);  // a line of zeros
  // The weighted form packs weight * (x - mean) exactly as packLine packs those values.
  const float wt[5] = {1.0f, 0.5f, 0.25f, 0.9f, 0.7f}, x[5] = {10.0f, 200.0f, 128.0f, 3.0f, 77.0f};
  float lz[5];
  for (int j = 0; j < 5; ++j) lz[j] = wt[j] * (x[j] - 81.5f);
  std::int16_t qa[6], qb[6];
  EXPECT_EQ(heading::packLine(lz, 5, 200.0f, qa), heading::packWeightedLine(wt, x, 81.5f, 5, 200.0f, qb));
  for (int j = 0; j < 6; ++j) EXPECT_EQ(qa[j], qb[j]) << j;
}

TEST(CorrelationKernel, FixedPointIsExactAndNearTheFloatSum) {
  // Every fixed-point version gives the exact integer sum of the packed values; scaled back, that
  // sum is the float correlation of the zero-mean line against the ring, within the bound of the two
  // roundings: ring values to half a step of 1/256, line values to 1/(2 s), ring centred |r - 128| <= 128:
  // |error| <= sum |line| / 512 + span * 64 / s, and as much again for the rest of the rounding that
  // is taken back (at most one step per value), + float rounding.
  for (int span : {2, 6, 27, 91}) {
    const int n = 180, total = 3 * n + heading::kKernelShiftBlock + span + 2;
    const auto in = randomInputs(static_cast<unsigned>(7 + span), total, span);
    std::vector<std::int32_t> ringPairs(static_cast<std::size_t>(total));
    std::vector<std::int16_t> lineQ(static_cast<std::size_t>(span + 1));
    heading::packRingPairs(in.ring.data(), total, ringPairs.data());
    double l2 = 0.0, l1 = 0.0, l0 = 0.0;
    for (float x : in.line) {
      l2 += static_cast<double>(x) * x;
      l1 += std::fabs(x);
      l0 += x;
    }
    const float s =
        heading::packLine(in.line.data(), span, static_cast<float>(std::sqrt(l2)) * 1.0001f, lineQ.data());
    ASSERT_GT(s, 0.0f);
    std::vector<std::int32_t> first;
    for (KernelIsa isa : kAll) {
      if (!heading::fixedKernelIsaSupported(isa)) continue;
      std::vector<std::int32_t> acc(heading::roundUpToShiftBlock(n));
      heading::correlateFixed(isa, lineQ.data(), span, ringPairs.data(), n, acc.data());
      acc.resize(static_cast<std::size_t>(n));
      if (first.empty())
        first = acc;
      else
        EXPECT_EQ(acc, first) << heading::kernelIsaName(isa) << " differs from another version";
    }
    const double bound = l1 / 512.0 + 2.0 * span * 64.0 / s + 1e-3;
    for (int c = 0; c < n; ++c) {
      // The fixed-point sum sees the ring centred on 128: the float one minus 128 * sum(line).
      const double ref = directSum(in, span, c) - 128.0 * l0;
      const double got = first[static_cast<std::size_t>(c)] / (static_cast<double>(s) * heading::kRingOne);
      ASSERT_NEAR(got, ref, bound) << "span " << span << " c " << c;
    }
  }
}

TEST(CorrelationKernel, PartKernelsTakeTheMeanTermOffWithoutAFloor) {
  // The parts' versions: score[c] += k * sum[c] * inv[c] - kl * mi[c], added to what score holds, no
  // floor (a part's share may be below -1). Float: every version near the direct formula; fixed
  // point: every version the same bits.
  const int n = 180, span = 13, total = 3 * n + heading::kKernelShiftBlock + span + 2;
  const int blocks = heading::roundUpToShiftBlock(n);
  const auto in = randomInputs(99, total, span);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::vector<float> inv(static_cast<std::size_t>(blocks)), mi(inv.size()), start(inv.size());
  for (std::size_t c = 0; c < inv.size(); ++c) {
    inv[c] = 0.01f + 0.05f * std::fabs(u(rng));
    mi[c] = 30.0f * u(rng);
    start[c] = u(rng);
  }
  const float k = 0.01f, kl = 0.5f;
  for (KernelIsa isa : kAll) {
    if (!heading::kernelIsaSupported(isa)) continue;
    std::vector<float> score = start;
    heading::correlateAndAccumulateLess(isa, in.line.data(), span, in.ring.data(), n, inv.data(), k,
                                        mi.data(), kl, score.data());
    for (int c = 0; c < n; ++c) {
      const auto i = static_cast<std::size_t>(c);
      const double ref = start[i] + k * directSum(in, span, c) * inv[i] - kl * mi[i];
      ASSERT_NEAR(score[i], ref, 1e-4 * (1.0 + std::fabs(ref))) << heading::kernelIsaName(isa) << " c " << c;
    }
  }
  std::vector<std::int32_t> ringPairs(static_cast<std::size_t>(total));
  std::vector<std::int16_t> lineQ(static_cast<std::size_t>(span + 1));
  heading::packRingPairs(in.ring.data(), total, ringPairs.data());
  ASSERT_GT(heading::packLine(in.line.data(), span, 1e4f, lineQ.data()), 0.0f);
  std::vector<std::int32_t> acc(static_cast<std::size_t>(blocks));
  heading::correlateFixed(KernelIsa::kPortable, lineQ.data(), span, ringPairs.data(), n, acc.data());
  std::vector<float> first;
  for (KernelIsa isa : kAll) {
    if (!heading::fixedKernelIsaSupported(isa)) continue;
    std::vector<float> score = start;
    heading::correlateFixedAndAccumulateLess(isa, lineQ.data(), span, ringPairs.data(), n, inv.data(), 1e-6f,
                                             mi.data(), kl, score.data());
    score.resize(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
      const auto i = static_cast<std::size_t>(c);
      const double ref = start[i] + 1e-6 * acc[i] * inv[i] - kl * mi[i];
      ASSERT_NEAR(score[i], ref, 1e-4 * (1.0 + std::fabs(ref))) << heading::kernelIsaName(isa) << " c " << c;
    }
    if (first.empty())
      first = score;
    else
      EXPECT_EQ(score, first) << heading::kernelIsaName(isa) << " differs from another version";
  }
}

TEST(CorrelationKernel, FixedPointAndFloatMatchersAgree) {
  // The whole estimator both ways on a synthetic view: the same peak, every score within 2.5e-3 and
  // on average within 5e-4 (of at most 12: 4 rows x 3 channels of correlations in [-1, 1]; one
  // correlation moves by about 1e-4, the rounding of the ring to 1/256 and of the line to ~1/2000
  // of its spread).
  const auto world = test::SegmentWorld::random(3, 30);
  const auto ring = test::ringOf(world);
  heading::HorizonMatcher::Params pf, pq;
  pf.fixed_point = false;
  pq.fixed_point = true;
  heading::HorizonMatcher mf(pf), mq(pq);
  mf.prepare(ring);
  mq.prepare(ring);
  for (double h : {10.0, 200.0}) {
    const auto scan = test::scanOf(world, h);
    ASSERT_TRUE(mf.score(scan));
    ASSERT_TRUE(mq.score(scan));
    const auto& a = mf.workScores();
    const auto& b = mq.workScores();
    ASSERT_EQ(a.size(), b.size());
    double mean = 0.0;
    for (std::size_t c = 0; c < a.size(); ++c) {
      EXPECT_NEAR(a[c], b[c], 2.5e-3) << "shift " << c;
      mean += std::fabs(a[c] - b[c]) / static_cast<double>(a.size());
    }
    EXPECT_LT(mean, 5e-4);
    EXPECT_EQ(std::max_element(a.begin(), a.end()) - a.begin(),
              std::max_element(b.begin(), b.end()) - b.begin());
  }
}

TEST(CorrelationKernel, EveryKernelChoiceGivesTheSameDistribution) {
  // default.kernel_isa picks the vector code only: integer sums and the same float epilogue, so the
  // distribution is the same to the bit whichever version this CPU runs (here: all it can).
  const auto world = test::SegmentWorld::random(4, 30);
  const auto ring = test::ringOf(world);
  const auto scan = test::scanOf(world, 77.0);
  auto run = [&](const std::string& isa) {
    heading::HorizonMatcher::Params p;
    p.kernel_isa = isa;
    heading::HorizonMatcher m(p);
    m.prepare(ring);
    HeadingLikelihood h;
    h.p.assign(360, 0.0f);
    m.estimate(scan, h);
    return h.p;
  };
  const auto want = run("auto");
  ASSERT_GT(*std::max_element(want.begin(), want.end()), 10.0f / 360.0f);  // (a peaked view)
  int ran = 0;
  for (KernelIsa isa : kAll) {
    const std::string name(heading::kernelIsaName(isa));
    if (!heading::fixedKernelIsaSupported(isa)) {
      EXPECT_THROW(run(name), std::invalid_argument) << name << " does not run here";
      continue;
    }
    EXPECT_EQ(run(name), want) << name;
    ++ran;
  }
  EXPECT_GE(ran, 1);
  // Unknown names are refused when the matcher is made, and in a config file with the key named.
  heading::HorizonMatcher::Params bad;
  bad.kernel_isa = "avx3";
  EXPECT_THROW(heading::HorizonMatcher{bad}, std::invalid_argument);
  const std::string path = std::string(NATLM_SOURCE_DIR) + "/config/heading.yml";
  std::ifstream in(path);
  std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = yaml.find("kernel_isa: \"auto\"");
  ASSERT_NE(at, std::string::npos) << path << " names kernel_isa";
  yaml.replace(at, 18, "kernel_isa: \"avx3\"");
  const Config edited = Config::fromString(yaml, "edited");
  try {
    (void)heading::makeEstimator("default", &edited);
    ADD_FAILURE() << "an unknown kernel_isa was accepted";
  } catch (const ConfigError& e) {
    natlm::testsupport::noteRefusal(e.what());
    EXPECT_NE(std::string(e.what()).find("default.kernel_isa"), std::string::npos) << e.what();
  }
}
