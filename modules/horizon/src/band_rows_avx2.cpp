// The AVX2 band row (band_rows.hpp): the portable sampleYuv, eight samples per step. Every float
// operation is the portable one in the same order (no FMA: the target is "avx2" alone, so nothing
// is contracted), so the values are bit-identical.
#include "band_rows.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define NATLM_BAND_ROWS_AVX2 1
#endif

namespace natlm::horizon::detail {

#if defined(NATLM_BAND_ROWS_AVX2)
namespace {

__attribute__((target("avx2"))) inline __m256 byteAt(__m256i x, int shift) {
  return _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(x, shift), _mm256_set1_epi32(0xFF)));
}

// w00 * a + w10 * b + w01 * c + w11 * d, left to right as in sampleYuv.
__attribute__((target("avx2"))) inline __m256 blend(__m256 w00, __m256 w10, __m256 w01, __m256 w11, __m256 a,
                                                    __m256 b, __m256 c, __m256 d) {
  __m256 s = _mm256_add_ps(_mm256_mul_ps(w00, a), _mm256_mul_ps(w10, b));
  s = _mm256_add_ps(s, _mm256_mul_ps(w01, c));
  return _mm256_add_ps(s, _mm256_mul_ps(w11, d));
}

// k0 * x0 + k1 * x1 + k2 * x2, left to right (bgrToYuv's terms).
__attribute__((target("avx2"))) inline __m256 lin(__m256 x0, float k0, __m256 x1, float k1, __m256 x2,
                                                  float k2) {
  return _mm256_add_ps(
      _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(k0), x0), _mm256_mul_ps(_mm256_set1_ps(k1), x1)),
      _mm256_mul_ps(_mm256_set1_ps(k2), x2));
}

template <PixelFormat F>
__attribute__((target("avx2"))) int rowAvx2(const ImageView& im, const BandRow& r) {
  int valid = 0, c = 0;
  const __m256 ou = _mm256_set1_ps(r.ou), ov = _mm256_set1_ps(r.ov), one = _mm256_set1_ps(1.0f);
  // Inside with a pixel to spare: u0 <= w - 3 and v0 <= h - 2, so every 4-byte read below stays
  // within the image (a BGR pixel's read takes one byte of its right neighbour).
  const __m256 zero = _mm256_setzero_ps(), uLim = _mm256_set1_ps(static_cast<float>(im.width - 2)),
               vLim = _mm256_set1_ps(static_cast<float>(im.height - 1));
  const __m256i stride = _mm256_set1_epi32(static_cast<int>(im.stride));
  const auto* base = reinterpret_cast<const int*>(im.data);
  for (; c + 8 <= r.cols; c += 8) {
    const __m256 kc = _mm256_loadu_ps(r.kc + c);
    const __m256 u = _mm256_add_ps(_mm256_loadu_ps(r.lu + c), _mm256_mul_ps(ou, kc));
    const __m256 v = _mm256_add_ps(_mm256_loadu_ps(r.lv + c), _mm256_mul_ps(ov, kc));
    const __m256 in =
        _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(u, zero, _CMP_GE_OQ), _mm256_cmp_ps(u, uLim, _CMP_LT_OQ)),
                      _mm256_and_ps(_mm256_cmp_ps(v, zero, _CMP_GE_OQ), _mm256_cmp_ps(v, vLim, _CMP_LT_OQ)));
    if (_mm256_movemask_ps(in) != 0xFF) {
      valid += sampleRowPortable<F>(im, r, c, c + 8);
      continue;
    }
    const __m256i u0 = _mm256_cvttps_epi32(u), v0 = _mm256_cvttps_epi32(v);
    const __m256 fu = _mm256_sub_ps(u, _mm256_cvtepi32_ps(u0)), fv = _mm256_sub_ps(v, _mm256_cvtepi32_ps(v0));
    const __m256 gu = _mm256_sub_ps(one, fu), gv = _mm256_sub_ps(one, fv);
    const __m256 w00 = _mm256_mul_ps(gu, gv), w10 = _mm256_mul_ps(fu, gv), w01 = _mm256_mul_ps(gu, fv),
                 w11 = _mm256_mul_ps(fu, fv);
    const __m256i row0 = _mm256_mullo_epi32(v0, stride);
    float* y = r.y + c;
    float* cu = r.u + c;
    float* cv = r.v + c;
    if constexpr (F == PixelFormat::kBgr8) {
      const __m256i o00 = _mm256_add_epi32(row0, _mm256_mullo_epi32(u0, _mm256_set1_epi32(3)));
      const __m256i o01 = _mm256_add_epi32(o00, stride);
      const __m256i p00 = _mm256_i32gather_epi32(base, o00, 1);
      const __m256i p10 = _mm256_i32gather_epi32(base, _mm256_add_epi32(o00, _mm256_set1_epi32(3)), 1);
      const __m256i p01 = _mm256_i32gather_epi32(base, o01, 1);
      const __m256i p11 = _mm256_i32gather_epi32(base, _mm256_add_epi32(o01, _mm256_set1_epi32(3)), 1);
      __m256 ch[3];
      for (int k = 0; k < 3; ++k)
        ch[k] = blend(w00, w10, w01, w11, byteAt(p00, 8 * k), byteAt(p10, 8 * k), byteAt(p01, 8 * k),
                      byteAt(p11, 8 * k));
      const __m256 b = ch[0], g = ch[1], rr = ch[2];
      // bgrToYuv, term by term
      const __m256 off = _mm256_set1_ps(128.0f);
      _mm256_storeu_ps(y, lin(rr, 0.299f, g, 0.587f, b, 0.114f));
      _mm256_storeu_ps(cu, _mm256_add_ps(lin(rr, -0.168736f, g, -0.331264f, b, 0.5f), off));
      _mm256_storeu_ps(cv, _mm256_add_ps(lin(rr, 0.5f, g, -0.418688f, b, -0.081312f), off));
    } else {
      // YUYV: the 4 bytes at 2 u0 hold Y(u0) and Y(u0 + 1) (bytes 0 and 2); a pair's 4 bytes at
      // 4 (x / 2) hold its U (byte 1) and V (byte 3).
      const __m256i oy0 = _mm256_add_epi32(row0, _mm256_add_epi32(u0, u0));
      const __m256i oy1 = _mm256_add_epi32(oy0, stride);
      const __m256i pair0 = _mm256_slli_epi32(_mm256_srli_epi32(u0, 1), 2);
      const __m256i pair1 =
          _mm256_slli_epi32(_mm256_srli_epi32(_mm256_add_epi32(u0, _mm256_set1_epi32(1)), 1), 2);
      const __m256i a0 = _mm256_i32gather_epi32(base, oy0, 1), a1 = _mm256_i32gather_epi32(base, oy1, 1);
      const __m256i q00 = _mm256_i32gather_epi32(base, _mm256_add_epi32(row0, pair0), 1);
      const __m256i q10 = _mm256_i32gather_epi32(base, _mm256_add_epi32(row0, pair1), 1);
      const __m256i row1 = _mm256_add_epi32(row0, stride);
      const __m256i q01 = _mm256_i32gather_epi32(base, _mm256_add_epi32(row1, pair0), 1);
      const __m256i q11 = _mm256_i32gather_epi32(base, _mm256_add_epi32(row1, pair1), 1);
      _mm256_storeu_ps(
          y, blend(w00, w10, w01, w11, byteAt(a0, 0), byteAt(a0, 16), byteAt(a1, 0), byteAt(a1, 16)));
      _mm256_storeu_ps(
          cu, blend(w00, w10, w01, w11, byteAt(q00, 8), byteAt(q10, 8), byteAt(q01, 8), byteAt(q11, 8)));
      _mm256_storeu_ps(
          cv, blend(w00, w10, w01, w11, byteAt(q00, 24), byteAt(q10, 24), byteAt(q01, 24), byteAt(q11, 24)));
    }
    for (int i = 0; i < 8; ++i) r.ok[c + i] = 1;
    valid += 8;
  }
  return valid + sampleRowPortable<F>(im, r, c, r.cols);
}

}  // namespace

bool avx2RowsAvailable() { return __builtin_cpu_supports("avx2"); }

int sampleRowAvx2(const ImageView& im, const BandRow& r) {
  return im.format == PixelFormat::kBgr8 ? rowAvx2<PixelFormat::kBgr8>(im, r)
                                         : rowAvx2<PixelFormat::kYuyv>(im, r);
}
#else
bool avx2RowsAvailable() { return false; }
int sampleRowAvx2(const ImageView& im, const BandRow& r) {
  return im.format == PixelFormat::kBgr8 ? sampleRowPortable<PixelFormat::kBgr8>(im, r, 0, r.cols)
                                         : sampleRowPortable<PixelFormat::kYuyv>(im, r, 0, r.cols);
}
#endif

}  // namespace natlm::horizon::detail
