// The default estimator's correlation over shifts: see correlation_kernel.hpp.
// Why hand-written: the compiler's version of the loop kept two vector accumulators, so every
// fused multiply-add waited for the previous one (4 cycles of latency); twelve independent
// accumulators keep the multiply-add units busy and load each ring entry once per line sample.
#include "natlm/heading/correlation_kernel.hpp"

#include <algorithm>
#include <limits>

#if defined(__x86_64__) && defined(__GNUC__)
#define NATLM_KERNEL_X86 1
#include <immintrin.h>
#else
#define NATLM_KERNEL_X86 0
#endif

namespace natlm::heading {
namespace {

// What to do with a block of finished sums: store them (acc), or normalise and add them (score).
struct Epilogue {
  float* acc;  // non-null: acc[c] = sum
  const float* inv;
  float k, floor;
  // otherwise score[c] += max(floor, k * sum * inv[c]), or with mi: k * sum * inv[c] - kl * mi[c]
  float* score;
  const float* mi = nullptr;
  float kl = 0.0f;
};

// The portable version: blocks of 32 shifts, shifts innermost so it vectorises for the baseline ISA.
void correlatePortable(const float* line, int span, const float* ring, int n, const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kBlock = 32;
  for (int c0 = 0; c0 < n; c0 += kBlock) {
    float a[kBlock] = {};
    for (int j = 0; j < span; ++j) {
      const float l = line[j];
      const float* r = ring + c0 + j;
      for (int t = 0; t < kBlock; ++t) a[t] += l * r[t];
    }
    if (e.acc != nullptr)
      for (int t = 0; t < kBlock; ++t) e.acc[c0 + t] = a[t];
    else
      for (int t = 0; t < kBlock; ++t)
        e.score[c0 + t] += e.mi != nullptr ? e.k * a[t] * e.inv[c0 + t] - e.kl * e.mi[c0 + t]
                                           : std::max(e.floor, e.k * a[t] * e.inv[c0 + t]);
  }
}

#if NATLM_KERNEL_X86
constexpr int kRegs = 12;  // accumulators: 12 of the 32 AVX-512 (or 16 AVX2) registers

__attribute__((target("avx512f"))) void correlateAvx512(const float* line, int span, const float* ring, int n,
                                                        const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kLanes = 16;
  for (int c0 = 0; c0 < n; c0 += kRegs * kLanes) {
    __m512 a[kRegs];
#pragma GCC unroll 12
    for (int t = 0; t < kRegs; ++t) a[t] = _mm512_setzero_ps();
    const float* r = ring + c0;
    for (int j = 0; j < span; ++j, ++r) {
      const __m512 l = _mm512_set1_ps(line[j]);
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) a[t] = _mm512_fmadd_ps(l, _mm512_loadu_ps(r + t * kLanes), a[t]);
    }
    if (e.acc != nullptr) {
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) _mm512_storeu_ps(e.acc + c0 + t * kLanes, a[t]);
    } else {
      const __m512 k = _mm512_set1_ps(e.k), floor = _mm512_set1_ps(e.floor);
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) {
        const int c = c0 + t * kLanes;
        __m512 z = _mm512_mul_ps(_mm512_mul_ps(k, a[t]), _mm512_loadu_ps(e.inv + c));
        if (e.mi != nullptr) {  // a part of a line: no floor, the mean term off
          z = _mm512_fnmadd_ps(_mm512_set1_ps(e.kl), _mm512_loadu_ps(e.mi + c), z);
          _mm512_storeu_ps(e.score + c, _mm512_add_ps(_mm512_loadu_ps(e.score + c), z));
          continue;
        }
        // max(floor, z) as std::max has it (GCC 12's _mm512_max_ps trips -Wmaybe-uninitialized).
        const __m512 m = _mm512_mask_blend_ps(_mm512_cmp_ps_mask(floor, z, _CMP_LT_OQ), floor, z);
        _mm512_storeu_ps(e.score + c, _mm512_add_ps(_mm512_loadu_ps(e.score + c), m));
      }
    }
  }
}

__attribute__((target("avx2,fma"))) void correlateAvx2(const float* line, int span, const float* ring, int n,
                                                       const Epilogue& ep) {
  const Epilogue e = ep;  // a local copy: the stores to score cannot alias it
  constexpr int kLanes = 8;
  for (int c0 = 0; c0 < n; c0 += kRegs * kLanes) {
    __m256 a[kRegs];
#pragma GCC unroll 12
    for (int t = 0; t < kRegs; ++t) a[t] = _mm256_setzero_ps();
    const float* r = ring + c0;
    for (int j = 0; j < span; ++j, ++r) {
      const __m256 l = _mm256_set1_ps(line[j]);
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) a[t] = _mm256_fmadd_ps(l, _mm256_loadu_ps(r + t * kLanes), a[t]);
    }
    if (e.acc != nullptr) {
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) _mm256_storeu_ps(e.acc + c0 + t * kLanes, a[t]);
    } else {
      const __m256 k = _mm256_set1_ps(e.k), floor = _mm256_set1_ps(e.floor);
#pragma GCC unroll 12
      for (int t = 0; t < kRegs; ++t) {
        const int c = c0 + t * kLanes;
        __m256 z = _mm256_mul_ps(_mm256_mul_ps(k, a[t]), _mm256_loadu_ps(e.inv + c));
        if (e.mi != nullptr) {  // a part of a line: no floor, the mean term off
          z = _mm256_fnmadd_ps(_mm256_set1_ps(e.kl), _mm256_loadu_ps(e.mi + c), z);
          _mm256_storeu_ps(e.score + c, _mm256_add_ps(_mm256_loadu_ps(e.score + c), z));
          continue;
        }
        _mm256_storeu_ps(e.score + c, _mm256_add_ps(_mm256_loadu_ps(e.score + c), _mm256_max_ps(z, floor)));
      }
    }
  }
}
#endif

}  // namespace

bool kernelIsaSupported(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kPortable:
      return true;
#if NATLM_KERNEL_X86
    case KernelIsa::kSse2:
      return true;  // (the portable code, built for the x86-64 baseline)
    case KernelIsa::kAvx2:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case KernelIsa::kAvx512:
      return __builtin_cpu_supports("avx512f");
#else
    default:
      return false;
#endif
  }
  return false;
}

KernelIsa bestKernelIsa() {
  for (KernelIsa isa : {KernelIsa::kAvx512, KernelIsa::kAvx2})
    if (kernelIsaSupported(isa)) return isa;
  return KernelIsa::kPortable;
}

std::string_view kernelIsaName(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kAvx512:
      return "avx512";
    case KernelIsa::kAvx2:
      return "avx2";
    case KernelIsa::kSse2:
      return "sse2";
    default:
      return "portable";
  }
}

bool kernelIsaFromName(std::string_view name, KernelIsa& isa) {
  for (KernelIsa k : {KernelIsa::kPortable, KernelIsa::kSse2, KernelIsa::kAvx2, KernelIsa::kAvx512})
    if (name == kernelIsaName(k)) {
      isa = k;
      return true;
    }
  return false;
}

namespace {
void run(KernelIsa isa, const float* line, int span, const float* ring, int n, const Epilogue& e) {
#if NATLM_KERNEL_X86
  if (isa == KernelIsa::kAvx512) return correlateAvx512(line, span, ring, n, e);
  if (isa == KernelIsa::kAvx2) return correlateAvx2(line, span, ring, n, e);
#endif
  (void)isa;
  correlatePortable(line, span, ring, n, e);
}
}  // namespace

void correlateShifts(KernelIsa isa, const float* line, int span, const float* ring, int n, float* acc) {
  run(isa, line, span, ring, n, Epilogue{acc, nullptr, 0.0f, 0.0f, nullptr});
}

void correlateAndAccumulate(KernelIsa isa, const float* line, int span, const float* ring, int n,
                            const float* inv, float k, float floor, float* score) {
  run(isa, line, span, ring, n, Epilogue{nullptr, inv, k, floor, score});
}

void correlateAndAccumulateLess(KernelIsa isa, const float* line, int span, const float* ring, int n,
                                const float* inv, float k, const float* mi, float kl, float* score) {
  run(isa, line, span, ring, n,
      Epilogue{nullptr, inv, k, std::numeric_limits<float>::lowest(), score, mi, kl});
}

}  // namespace natlm::heading
