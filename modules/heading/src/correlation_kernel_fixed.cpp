// The fixed-point correlation over shifts: see correlation_kernel.hpp.
// Why: the float kernel is bound by one 16-lane multiply-add per cycle; int16 operands with exact
// int32 sums do two line samples per instruction (pairs of adjacent samples), and integer sums are
// the same in every order, so every version here gives the same bits.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "natlm/heading/correlation_kernel.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define NATLM_FIXED_X86 1
#include <immintrin.h>
#else
#define NATLM_FIXED_X86 0
#endif

namespace natlm::heading {
namespace {

std::int32_t pack(std::int32_t lo, std::int32_t hi) {
  // Two's-complement halves: the low 16 bits of each, hi in the upper half.
  const auto l = static_cast<std::uint32_t>(lo) & 0xFFFFu, h = static_cast<std::uint32_t>(hi) & 0xFFFFu;
  return static_cast<std::int32_t>(l | (h << 16));
}
std::int32_t lowHalf(std::int32_t p) {
  return static_cast<std::int16_t>(static_cast<std::uint32_t>(p) & 0xFFFFu);
}
std::int32_t highHalf(std::int32_t p) {
  return static_cast<std::int16_t>(static_cast<std::uint32_t>(p) >> 16);
}
std::int32_t roundToInt(float x) { return static_cast<std::int32_t>(x >= 0.0f ? x + 0.5f : x - 0.5f); }
// Line samples 2m and 2m + 1 as one int32 (sample 2m in the low half), as vpmaddwd pairs them.
std::int32_t pairAt(const std::int16_t* line, int m) {
  std::int32_t p;
  std::memcpy(&p, line + 2 * m, sizeof p);
  return p;
}

struct Epilogue {  // as in correlation_kernel.cpp, for integer sums
  std::int32_t* acc;
  const float* inv;
  float k, floor;
  float* score;
  const float* mi = nullptr;
  float kl = 0.0f;
};

void fixedPortable(const std::int16_t* line, int span, const std::int32_t* ring, int n, const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kBlock = 32;
  const int pairs = (span + 1) / 2;
  for (int c0 = 0; c0 < n; c0 += kBlock) {
    std::int32_t a[kBlock] = {};
    for (int m = 0; m < pairs; ++m) {
      const std::int32_t l0 = line[2 * m], l1 = line[2 * m + 1];
      const std::int32_t* r = ring + c0 + 2 * m;
      for (int t = 0; t < kBlock; ++t) a[t] += l0 * lowHalf(r[t]) + l1 * highHalf(r[t]);
    }
    for (int t = 0; t < kBlock; ++t) {
      if (e.acc != nullptr)
        e.acc[c0 + t] = a[t];
      else
        e.score[c0 + t] += e.mi != nullptr
                               ? e.k * static_cast<float>(a[t]) * e.inv[c0 + t] - e.kl * e.mi[c0 + t]
                               : std::max(e.floor, e.k * static_cast<float>(a[t]) * e.inv[c0 + t]);
    }
  }
}

#if NATLM_FIXED_X86
constexpr int kRegs = 12;

__attribute__((target("avx512f,avx512bw"))) void fixedAvx512(const std::int16_t* line, int span,
                                                             const std::int32_t* ring, int n,
                                                             const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kLanes = 16;
  const int pairs = (span + 1) / 2;
  for (int c0 = 0; c0 < n; c0 += kRegs * kLanes) {
    __m512i a0 = _mm512_setzero_si512(), a1 = a0, a2 = a0, a3 = a0, a4 = a0, a5 = a0, a6 = a0, a7 = a0,
            a8 = a0, a9 = a0, a10 = a0, a11 = a0;
    const std::int32_t* r = ring + c0;
    for (int m = 0; m < pairs; ++m, r += 2) {
      const __m512i l = _mm512_set1_epi32(pairAt(line, m));
      // Named accumulators, multiply-add then add: with an indexed array, or with vpdpwssd, GCC 12
      // copied every accumulator twice per step.
      a0 = _mm512_add_epi32(a0, _mm512_madd_epi16(l, _mm512_loadu_si512(r)));
      a1 = _mm512_add_epi32(a1, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 16)));
      a2 = _mm512_add_epi32(a2, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 32)));
      a3 = _mm512_add_epi32(a3, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 48)));
      a4 = _mm512_add_epi32(a4, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 64)));
      a5 = _mm512_add_epi32(a5, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 80)));
      a6 = _mm512_add_epi32(a6, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 96)));
      a7 = _mm512_add_epi32(a7, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 112)));
      a8 = _mm512_add_epi32(a8, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 128)));
      a9 = _mm512_add_epi32(a9, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 144)));
      a10 = _mm512_add_epi32(a10, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 160)));
      a11 = _mm512_add_epi32(a11, _mm512_madd_epi16(l, _mm512_loadu_si512(r + 176)));
    }
    const __m512i a[kRegs] = {a0, a1, a2, a3, a4, a5, a6, a7, a8, a9, a10, a11};
    if (e.acc != nullptr) {
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) _mm512_storeu_si512(e.acc + c0 + t * kLanes, a[t]);
    } else {
      const __m512 k = _mm512_set1_ps(e.k), floor = _mm512_set1_ps(e.floor), kl = _mm512_set1_ps(e.kl);
      if (e.mi != nullptr) {  // a part of a line: no floor, the mean term off
#pragma GCC unroll 12
        for (int t = 0; t < kRegs; ++t) {
          const int c = c0 + t * kLanes;
          const __m512 sum = _mm512_mask_cvtepi32_ps(_mm512_setzero_ps(), 0xFFFF, a[t]);
          const __m512 z = _mm512_mul_ps(_mm512_mul_ps(k, sum), _mm512_loadu_ps(e.inv + c));
          const __m512 m = _mm512_mul_ps(kl, _mm512_loadu_ps(e.mi + c));
          _mm512_storeu_ps(e.score + c, _mm512_add_ps(_mm512_loadu_ps(e.score + c), _mm512_sub_ps(z, m)));
        }
        continue;
      }
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) {
        const int c = c0 + t * kLanes;
        // The masked forms: GCC 12's unmasked _mm512_cvtepi32_ps / _mm512_max_ps trip -Wmaybe-uninitialized.
        const __m512 sum = _mm512_mask_cvtepi32_ps(_mm512_setzero_ps(), 0xFFFF, a[t]);
        const __m512 z = _mm512_mul_ps(_mm512_mul_ps(k, sum), _mm512_loadu_ps(e.inv + c));
        const __m512 mx = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(floor, z, _CMP_LT_OQ), floor, z);
        _mm512_storeu_ps(e.score + c, _mm512_add_ps(_mm512_loadu_ps(e.score + c), mx));
      }
    }
  }
}

__attribute__((target("avx2"))) void fixedAvx2(const std::int16_t* line, int span, const std::int32_t* ring,
                                               int n, const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kLanes = 8;
  const int pairs = (span + 1) / 2;
  for (int c0 = 0; c0 < n; c0 += kRegs * kLanes) {
    __m256i a[kRegs];
#pragma GCC unroll 12
    for (int t = 0; t < kRegs; ++t) a[t] = _mm256_setzero_si256();
    for (int m = 0; m < pairs; ++m) {
      const __m256i l = _mm256_set1_epi32(pairAt(line, m));
      const std::int32_t* r = ring + c0 + 2 * m;
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t)
        a[t] = _mm256_add_epi32(
            a[t], _mm256_madd_epi16(l, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r + t * kLanes))));
    }
    if (e.acc != nullptr) {
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t)
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(e.acc + c0 + t * kLanes), a[t]);
    } else {
      const __m256 k = _mm256_set1_ps(e.k), floor = _mm256_set1_ps(e.floor), kl = _mm256_set1_ps(e.kl);
      if (e.mi != nullptr) {  // a part of a line: no floor, the mean term off
#pragma GCC unroll 12
        for (int t = 0; t < kRegs; ++t) {
          const int c = c0 + t * kLanes;
          const __m256 z =
              _mm256_mul_ps(_mm256_mul_ps(k, _mm256_cvtepi32_ps(a[t])), _mm256_loadu_ps(e.inv + c));
          const __m256 m = _mm256_mul_ps(kl, _mm256_loadu_ps(e.mi + c));
          _mm256_storeu_ps(e.score + c, _mm256_add_ps(_mm256_loadu_ps(e.score + c), _mm256_sub_ps(z, m)));
        }
        continue;
      }
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) {
        const int c = c0 + t * kLanes;
        const __m256 z =
            _mm256_mul_ps(_mm256_mul_ps(k, _mm256_cvtepi32_ps(a[t])), _mm256_loadu_ps(e.inv + c));
        _mm256_storeu_ps(e.score + c, _mm256_add_ps(_mm256_loadu_ps(e.score + c), _mm256_max_ps(z, floor)));
      }
    }
  }
}

// What a CPU without AVX runs (the Nao V6's Atom): pmaddwd on four lanes, the same 12 accumulators
// (x86-64 has 16 SSE registers), 48 shifts per pass.
void fixedSse2(const std::int16_t* line, int span, const std::int32_t* ring, int n, const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kLanes = 4;
  const int pairs = (span + 1) / 2;
  for (int c0 = 0; c0 < n; c0 += kRegs * kLanes) {
    __m128i a[kRegs];
#pragma GCC unroll 12
    for (int t = 0; t < kRegs; ++t) a[t] = _mm_setzero_si128();
    for (int m = 0; m < pairs; ++m) {
      const __m128i l = _mm_set1_epi32(pairAt(line, m));
      const std::int32_t* r = ring + c0 + 2 * m;
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t)
        a[t] = _mm_add_epi32(
            a[t], _mm_madd_epi16(l, _mm_loadu_si128(reinterpret_cast<const __m128i*>(r + t * kLanes))));
    }
    if (e.acc != nullptr) {
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t)
        _mm_storeu_si128(reinterpret_cast<__m128i*>(e.acc + c0 + t * kLanes), a[t]);
    } else {
      const __m128 k = _mm_set1_ps(e.k), floor = _mm_set1_ps(e.floor), kl = _mm_set1_ps(e.kl);
      if (e.mi != nullptr) {  // a part of a line: no floor, the mean term off
#pragma GCC unroll 12
        for (int t = 0; t < kRegs; ++t) {
          const int c = c0 + t * kLanes;
          const __m128 z = _mm_mul_ps(_mm_mul_ps(k, _mm_cvtepi32_ps(a[t])), _mm_loadu_ps(e.inv + c));
          const __m128 m = _mm_mul_ps(kl, _mm_loadu_ps(e.mi + c));
          _mm_storeu_ps(e.score + c, _mm_add_ps(_mm_loadu_ps(e.score + c), _mm_sub_ps(z, m)));
        }
        continue;
      }
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) {
        const int c = c0 + t * kLanes;
        const __m128 z = _mm_mul_ps(_mm_mul_ps(k, _mm_cvtepi32_ps(a[t])), _mm_loadu_ps(e.inv + c));
        _mm_storeu_ps(e.score + c, _mm_add_ps(_mm_loadu_ps(e.score + c), _mm_max_ps(z, floor)));
      }
    }
  }
}
#endif

void run(KernelIsa isa, const std::int16_t* line, int span, const std::int32_t* ring, int n,
         const Epilogue& e) {
#if NATLM_FIXED_X86
  if (isa == KernelIsa::kAvx512) return fixedAvx512(line, span, ring, n, e);
  if (isa == KernelIsa::kAvx2) return fixedAvx2(line, span, ring, n, e);
  if (isa == KernelIsa::kSse2) return fixedSse2(line, span, ring, n, e);
#endif
  (void)isa;
  fixedPortable(line, span, ring, n, e);
}

}  // namespace

bool fixedKernelIsaSupported(KernelIsa isa) {
#if NATLM_FIXED_X86
  if (isa == KernelIsa::kAvx512)
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
  if (isa == KernelIsa::kAvx2) return __builtin_cpu_supports("avx2");
  if (isa == KernelIsa::kSse2) return true;
#endif
  return isa == KernelIsa::kPortable;
}

KernelIsa bestFixedKernelIsa() {
  for (KernelIsa isa : {KernelIsa::kAvx512, KernelIsa::kAvx2, KernelIsa::kSse2})
    if (fixedKernelIsaSupported(isa)) return isa;
  return KernelIsa::kPortable;
}

void packRingPairs(const float* ring, int count, std::int32_t* pairs) {
  auto q = [&](int i) {
    return i < count
               ? std::clamp(roundToInt((ring[i] - 128.0f) * static_cast<float>(kRingOne)), -32768, 32767)
               : 0;
  };
  for (int i = 0; i < count; ++i) pairs[i] = pack(q(i), q(i + 1));
}

namespace {
// packLine's work, with line[j] = value(j).
template <class Value>
float packImpl(Value value, int span, float norm_bound, std::int16_t* q) {
  const int padded = (span + 1) / 2 * 2;
  if (!(norm_bound > 0.0f) || span <= 0) {
    std::fill(q, q + std::max(0, padded), std::int16_t{0});
    return 0.0f;
  }
  // |line_j| <= |line| <= norm_bound keeps every value in int16, and sum_j |line_j| <= sqrt(span)
  // |line| (Cauchy-Schwarz) keeps |sum| <= (2^16 - span / 2) * 2^15 < 2^31 against any ring (the
  // rounding adds at most span / 2).
  const double l1 = std::sqrt(static_cast<double>(span)) * norm_bound;
  const float s = static_cast<float>(std::min(32767.0 / norm_bound, (65536.0 - span) / l1));
  // Round to nearest (ties to even) by adding and removing 1.5 * 2^23: unlike lrint, it vectorises.
  constexpr float kMagic = 12582912.0f;
  std::int32_t total = 0;
  for (int j = 0; j < span; ++j) {
    const auto v = static_cast<std::int32_t>((value(j) * s + kMagic) - kMagic);
    q[j] = static_cast<std::int16_t>(v);
    total += v;
  }
  if (padded > span) q[span] = 0;
  // The line sums to zero (within float rounding); its rounded values need not. Against a ring far
  // from 128 over the line (a uniform stretch of wall) that rest would count times the ring's
  // offset, so it is taken back evenly (for the estimator's lines, one step from a few values) and
  // the fixed-point line sums to exactly zero.
  if (total != 0) {
    // take_j = each + step for the first |rest| values, each for the others (usually each = 0).
    const std::int32_t each = total / span, rest = total - each * span, step = rest > 0 ? 1 : -1;
    const int first = std::abs(rest);
    for (int j = 0; j < first; ++j)
      q[j] = static_cast<std::int16_t>(std::clamp(q[j] - (each + step), -32767, 32767));
    if (each != 0)
      for (int j = first; j < span; ++j)
        q[j] = static_cast<std::int16_t>(std::clamp(q[j] - each, -32767, 32767));
  }
  return s;
}
}  // namespace

float packLine(const float* line, int span, float norm_bound, std::int16_t* q) {
  return packImpl([line](int j) { return line[j]; }, span, norm_bound, q);
}

float packWeightedLine(const float* weight, const float* x, float mean, int span, float norm_bound,
                       std::int16_t* q) {
  return packImpl([=](int j) { return weight[j] * (x[j] - mean); }, span, norm_bound, q);
}

void correlateFixed(KernelIsa isa, const std::int16_t* line, int span, const std::int32_t* ring, int n,
                    std::int32_t* acc) {
  run(isa, line, span, ring, n, Epilogue{acc, nullptr, 0.0f, 0.0f, nullptr});
}

void correlateFixedAndAccumulate(KernelIsa isa, const std::int16_t* line, int span, const std::int32_t* ring,
                                 int n, const float* inv, float k, float floor, float* score) {
  run(isa, line, span, ring, n, Epilogue{nullptr, inv, k, floor, score});
}

void correlateFixedAndAccumulateLess(KernelIsa isa, const std::int16_t* line, int span,
                                     const std::int32_t* ring, int n, const float* inv, float k,
                                     const float* mi, float kl, float* score) {
  run(isa, line, span, ring, n,
      Epilogue{nullptr, inv, k, std::numeric_limits<float>::lowest(), score, mi, kl});
}

}  // namespace natlm::heading
