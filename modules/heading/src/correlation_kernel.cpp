// The default estimator's correlation over shifts: see correlation_kernel.hpp.
// Why hand-written: the compiler's version of the loop kept two vector accumulators, so every
// fused multiply-add waited for the previous one (4 cycles of latency); twelve independent
// accumulators keep the multiply-add units busy and load each ring entry once per line sample.
#include "natlm/heading/correlation_kernel.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define NATLM_KERNEL_X86 1
#include <immintrin.h>
#else
#define NATLM_KERNEL_X86 0
#endif

namespace natlm::heading {
namespace {

// The portable version: blocks of 32 shifts, shifts innermost so it vectorises for the baseline ISA.
void correlatePortable(const float* line, int span, const float* ring, int n, float* acc) {
  constexpr int kBlock = 32;
  for (int c0 = 0; c0 < n; c0 += kBlock) {
    float a[kBlock] = {};
    for (int j = 0; j < span; ++j) {
      const float l = line[j];
      const float* r = ring + c0 + j;
      for (int t = 0; t < kBlock; ++t) a[t] += l * r[t];
    }
    for (int t = 0; t < kBlock; ++t) acc[c0 + t] = a[t];
  }
}

#if NATLM_KERNEL_X86
constexpr int kRegs = 12;  // accumulators: 12 of the 32 AVX-512 (or 16 AVX2) registers

__attribute__((target("avx512f"))) void correlateAvx512(const float* line, int span, const float* ring, int n,
                                                        float* acc) {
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
#pragma GCC unroll 12
    for (int t = 0; t < kRegs; ++t) _mm512_storeu_ps(acc + c0 + t * kLanes, a[t]);
  }
}

__attribute__((target("avx2,fma"))) void correlateAvx2(const float* line, int span, const float* ring, int n,
                                                       float* acc) {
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
#pragma GCC unroll 12
    for (int t = 0; t < kRegs; ++t) _mm256_storeu_ps(acc + c0 + t * kLanes, a[t]);
  }
}
#endif

}  // namespace

bool kernelIsaSupported(KernelIsa isa) {
  switch (isa) {
    case KernelIsa::kPortable:
      return true;
#if NATLM_KERNEL_X86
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
    default:
      return "portable";
  }
}

void correlateShifts(KernelIsa isa, const float* line, int span, const float* ring, int n, float* acc) {
#if NATLM_KERNEL_X86
  if (isa == KernelIsa::kAvx512) return correlateAvx512(line, span, ring, n, acc);
  if (isa == KernelIsa::kAvx2) return correlateAvx2(line, span, ring, n, acc);
#endif
  (void)isa;
  correlatePortable(line, span, ring, n, acc);
}

}  // namespace natlm::heading
