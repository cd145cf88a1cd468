// The band's row sums (band_row_sums.hpp). The portable version converts the row into four planes and
// sums them with an SSE2 transpose; the AVX2 one converts, transposes and sums eight columns per step
// without going through the planes. Integers after the conversion, and the conversion is exact (a
// product by a power of two, then truncation of x * one + 0.5), so the versions agree bit for bit.
#include "natlm/heading/band_row_sums.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#define NATLM_ROW_SUMS_X86 1
#include <immintrin.h>
#else
#define NATLM_ROW_SUMS_X86 0
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#endif

namespace natlm::heading {
namespace {

// q[c] = round(x[c] * one) - 128 * one for x in [0, 255].
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void toFixed(const float* x, int cols, int one, std::int32_t* q) {
  const float f = static_cast<float>(one);
  const std::int32_t centre = 128 * one;
  for (int c = 0; c < cols; ++c) q[c] = static_cast<std::int32_t>(x[c] * f + 0.5f) - centre;
}

// row[4 (c + 1) + k] = row[4 c + k] + plane_k[c] for c in [0, cols), four columns at a time with SSE2
// (a transpose turns four planes into four (Y, U, V, invalid) columns).
void prefixRow(const std::int32_t* sy, const std::int32_t* su, const std::int32_t* sv, const std::int32_t* so,
               int cols, std::int32_t* row) {
  int c = 0;
#if defined(__SSE2__)
  __m128i run = _mm_setzero_si128();
  for (; c + 4 <= cols; c += 4) {
    const __m128i y = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sy + c));
    const __m128i u = _mm_loadu_si128(reinterpret_cast<const __m128i*>(su + c));
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(sv + c));
    const __m128i o = _mm_loadu_si128(reinterpret_cast<const __m128i*>(so + c));
    const __m128i yu0 = _mm_unpacklo_epi32(y, u), yu1 = _mm_unpackhi_epi32(y, u);
    const __m128i vo0 = _mm_unpacklo_epi32(v, o), vo1 = _mm_unpackhi_epi32(v, o);
    const __m128i col[4] = {_mm_unpacklo_epi64(yu0, vo0), _mm_unpackhi_epi64(yu0, vo0),
                            _mm_unpacklo_epi64(yu1, vo1), _mm_unpackhi_epi64(yu1, vo1)};
    for (int i = 0; i < 4; ++i) {
      run = _mm_add_epi32(run, col[i]);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(row + 4 * (c + i + 1)), run);
    }
  }
#endif
  for (; c < cols; ++c) {
    const std::int32_t* left = row + 4 * c;
    std::int32_t* q = row + 4 * (c + 1);
    q[0] = left[0] + sy[c];
    q[1] = left[1] + su[c];
    q[2] = left[2] + sv[c];
    q[3] = left[3] + so[c];
  }
}

void portable(const float* y, const float* u, const float* v, const std::uint8_t* ok, int cols, int one,
              std::int32_t* planes, std::int32_t* row) {
  const auto plane = static_cast<std::size_t>(cols + 4);
  std::int32_t* sy = planes;
  std::int32_t* su = sy + plane;
  std::int32_t* sv = su + plane;
  std::int32_t* so = sv + plane;
  toFixed(y, cols, one, sy);
  toFixed(u, cols, one, su);
  toFixed(v, cols, one, sv);
  for (int c = 0; c < cols; ++c) so[c] = ok[c] ? 0 : 1;
  for (int k = 0; k < 4; ++k) row[k] = 0;
  prefixRow(sy, su, sv, so, cols, row);
}

#if NATLM_ROW_SUMS_X86
__attribute__((target("avx2"))) inline __m256i fixed8(const float* x, __m256 f, __m256 half, __m256i centre) {
  // (x * f is exact, so no fused multiply-add could change the sum: target "avx2" alone has none)
  return _mm256_sub_epi32(_mm256_cvttps_epi32(_mm256_add_ps(_mm256_mul_ps(_mm256_loadu_ps(x), f), half)),
                          centre);
}

__attribute__((target("avx2"))) void avx2(const float* y, const float* u, const float* v,
                                          const std::uint8_t* ok, int cols, int one, std::int32_t* row) {
  const __m256 f = _mm256_set1_ps(static_cast<float>(one)), half = _mm256_set1_ps(0.5f);
  const __m256i centre = _mm256_set1_epi32(128 * one), zero = _mm256_setzero_si256();
  for (int k = 0; k < 4; ++k) row[k] = 0;
  __m256i run = zero;  // the sums of the columns before c, in both lanes
  int c = 0;
  for (; c + 8 <= cols; c += 8) {
    const __m256i qy = fixed8(y + c, f, half, centre), qu = fixed8(u + c, f, half, centre),
                  qv = fixed8(v + c, f, half, centre);
    const __m256i okv = _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(ok + c)));
    const __m256i qo = _mm256_sub_epi32(zero, _mm256_cmpeq_epi32(okv, zero));  // 1 where not ok
    // Per 128-bit lane (columns c..c+3 low, c+4..c+7 high) the SSE transpose: x_i = column i's (Y, U, V, o).
    const __m256i yu0 = _mm256_unpacklo_epi32(qy, qu), yu1 = _mm256_unpackhi_epi32(qy, qu);
    const __m256i vo0 = _mm256_unpacklo_epi32(qv, qo), vo1 = _mm256_unpackhi_epi32(qv, qo);
    __m256i s0 = _mm256_unpacklo_epi64(yu0, vo0);
    __m256i s1 = _mm256_add_epi32(s0, _mm256_unpackhi_epi64(yu0, vo0));
    __m256i s2 = _mm256_add_epi32(s1, _mm256_unpacklo_epi64(yu1, vo1));
    __m256i s3 = _mm256_add_epi32(s2, _mm256_unpackhi_epi64(yu1, vo1));
    // The low lane's total carries into the high lane; the run so far into both.
    const __m256i add = _mm256_add_epi32(run, _mm256_permute2x128_si256(s3, s3, 0x08));
    s0 = _mm256_add_epi32(s0, add);
    s1 = _mm256_add_epi32(s1, add);
    s2 = _mm256_add_epi32(s2, add);
    s3 = _mm256_add_epi32(s3, add);
    auto* out = reinterpret_cast<__m256i*>(row + 4 * (c + 1));
    _mm256_storeu_si256(out, _mm256_permute2x128_si256(s0, s1, 0x20));      // columns c, c + 1
    _mm256_storeu_si256(out + 1, _mm256_permute2x128_si256(s2, s3, 0x20));  // c + 2, c + 3
    _mm256_storeu_si256(out + 2, _mm256_permute2x128_si256(s0, s1, 0x31));  // c + 4, c + 5
    _mm256_storeu_si256(out + 3, _mm256_permute2x128_si256(s2, s3, 0x31));  // c + 6, c + 7
    run = _mm256_permute2x128_si256(s3, s3, 0x11);
  }
  const float fs = static_cast<float>(one);
  const std::int32_t cs = 128 * one;
  for (; c < cols; ++c) {
    const std::int32_t* left = row + 4 * c;
    std::int32_t* q = row + 4 * (c + 1);
    q[0] = left[0] + (static_cast<std::int32_t>(y[c] * fs + 0.5f) - cs);
    q[1] = left[1] + (static_cast<std::int32_t>(u[c] * fs + 0.5f) - cs);
    q[2] = left[2] + (static_cast<std::int32_t>(v[c] * fs + 0.5f) - cs);
    q[3] = left[3] + (ok[c] ? 0 : 1);
  }
}
#endif

}  // namespace

bool bandRowSumsSupported(KernelIsa isa) {
  if (isa == KernelIsa::kPortable) return true;
#if NATLM_ROW_SUMS_X86
  if (isa == KernelIsa::kSse2) return true;  // (the portable code, built for the x86-64 baseline)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

void bandRowSums(KernelIsa isa, const float* y, const float* u, const float* v, const std::uint8_t* ok,
                 int cols, int one, std::int32_t* planes, std::int32_t* row) {
#if NATLM_ROW_SUMS_X86
  if (isa == KernelIsa::kAvx2 || isa == KernelIsa::kAvx512) {
    avx2(y, u, v, ok, cols, one, row);
    return;
  }
#endif
  portable(y, u, v, ok, cols, one, planes, row);
}

}  // namespace natlm::heading
