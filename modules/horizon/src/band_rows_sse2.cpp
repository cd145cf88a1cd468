// The SSE2 band row (band_rows.hpp): the AVX2 version's steps four samples at a time, for x86-64 CPUs
// without AVX2 (a Nao V6's Atom E3845). SSE2 has no gather, so each sample's four pixels are read
// one by one; the arithmetic is the portable sampleYuv's in the same order (no fused multiply-adds
// in the x86-64 baseline), so the values are bit-identical (tested).
#include <cstring>

#include "band_rows.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <emmintrin.h>
#define NATLM_BAND_ROWS_SSE2 1
#endif

namespace natlm::horizon::detail {

#if defined(NATLM_BAND_ROWS_SSE2)
namespace {

inline __m128 byteAt(__m128i x, int shift) {
  return _mm_cvtepi32_ps(_mm_and_si128(_mm_srli_epi32(x, shift), _mm_set1_epi32(0xFF)));
}

// w00 * a + w10 * b + w01 * c + w11 * d, left to right as in sampleYuv.
inline __m128 blend(__m128 w00, __m128 w10, __m128 w01, __m128 w11, __m128 a, __m128 b, __m128 c, __m128 d) {
  __m128 s = _mm_add_ps(_mm_mul_ps(w00, a), _mm_mul_ps(w10, b));
  s = _mm_add_ps(s, _mm_mul_ps(w01, c));
  return _mm_add_ps(s, _mm_mul_ps(w11, d));
}

// k0 * x0 + k1 * x1 + k2 * x2, left to right (bgrToYuv's terms).
inline __m128 lin(__m128 x0, float k0, __m128 x1, float k1, __m128 x2, float k2) {
  return _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_set1_ps(k0), x0), _mm_mul_ps(_mm_set1_ps(k1), x1)),
                    _mm_mul_ps(_mm_set1_ps(k2), x2));
}

// The four bytes at data + off[i] for the four lanes (what the AVX2 version gathers).
inline __m128i load4(const std::uint8_t* data, const std::size_t (&off)[4], std::size_t extra) {
  std::int32_t w[4];
  for (int i = 0; i < 4; ++i) std::memcpy(&w[i], data + off[i] + extra, sizeof w[i]);
  return _mm_setr_epi32(w[0], w[1], w[2], w[3]);
}

template <PixelFormat F>
int rowSse2(const ImageView& im, const BandRow& r) {
  int valid = 0, c = 0;
  const __m128 ou = _mm_set1_ps(r.ou), ov = _mm_set1_ps(r.ov), one = _mm_set1_ps(1.0f);
  // Inside with a pixel to spare, as the AVX2 rows: u0 <= w - 3 and v0 <= h - 2.
  const __m128 zero = _mm_setzero_ps(), uLim = _mm_set1_ps(static_cast<float>(im.width - 2)),
               vLim = _mm_set1_ps(static_cast<float>(im.height - 1));
  for (; c + 4 <= r.cols; c += 4) {
    const __m128 kc = _mm_loadu_ps(r.kc + c);
    const __m128 u = _mm_add_ps(_mm_loadu_ps(r.lu + c), _mm_mul_ps(ou, kc));
    const __m128 v = _mm_add_ps(_mm_loadu_ps(r.lv + c), _mm_mul_ps(ov, kc));
    const __m128 in = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(u, zero), _mm_cmplt_ps(u, uLim)),
                                 _mm_and_ps(_mm_cmpge_ps(v, zero), _mm_cmplt_ps(v, vLim)));
    if (_mm_movemask_ps(in) != 0xF) {
      valid += sampleRowPortable<F>(im, r, c, c + 4);
      continue;
    }
    const __m128i u0 = _mm_cvttps_epi32(u), v0 = _mm_cvttps_epi32(v);
    const __m128 fu = _mm_sub_ps(u, _mm_cvtepi32_ps(u0)), fv = _mm_sub_ps(v, _mm_cvtepi32_ps(v0));
    const __m128 gu = _mm_sub_ps(one, fu), gv = _mm_sub_ps(one, fv);
    const __m128 w00 = _mm_mul_ps(gu, gv), w10 = _mm_mul_ps(fu, gv), w01 = _mm_mul_ps(gu, fv),
                 w11 = _mm_mul_ps(fu, fv);
    alignas(16) std::int32_t iu[4], iv[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(iu), u0);
    _mm_store_si128(reinterpret_cast<__m128i*>(iv), v0);
    std::size_t row0[4];
    for (int i = 0; i < 4; ++i) row0[i] = static_cast<std::size_t>(iv[i]) * im.stride;
    const std::size_t stride = im.stride;
    float* y = r.y + c;
    float* cu = r.u + c;
    float* cv = r.v + c;
    if constexpr (F == PixelFormat::kBgr8) {
      std::size_t o00[4];
      for (int i = 0; i < 4; ++i) o00[i] = row0[i] + 3 * static_cast<std::size_t>(iu[i]);
      const __m128i p00 = load4(im.data, o00, 0), p10 = load4(im.data, o00, 3);
      const __m128i p01 = load4(im.data, o00, stride), p11 = load4(im.data, o00, stride + 3);
      __m128 ch[3];
      for (int k = 0; k < 3; ++k)
        ch[k] = blend(w00, w10, w01, w11, byteAt(p00, 8 * k), byteAt(p10, 8 * k), byteAt(p01, 8 * k),
                      byteAt(p11, 8 * k));
      const __m128 b = ch[0], g = ch[1], rr = ch[2];
      const __m128 off = _mm_set1_ps(128.0f);  // bgrToYuv, term by term
      _mm_storeu_ps(y, lin(rr, 0.299f, g, 0.587f, b, 0.114f));
      _mm_storeu_ps(cu, _mm_add_ps(lin(rr, -0.168736f, g, -0.331264f, b, 0.5f), off));
      _mm_storeu_ps(cv, _mm_add_ps(lin(rr, 0.5f, g, -0.418688f, b, -0.081312f), off));
    } else {
      // YUYV: the 4 bytes at 2 u0 hold Y(u0) and Y(u0 + 1) (bytes 0 and 2); a pair's 4 bytes at
      // 4 (x / 2) hold its U (byte 1) and V (byte 3).
      std::size_t oy[4], pair0[4], pair1[4];
      for (int i = 0; i < 4; ++i) {
        const auto x = static_cast<std::size_t>(iu[i]);
        oy[i] = row0[i] + 2 * x;
        pair0[i] = row0[i] + 4 * (x / 2);
        pair1[i] = row0[i] + 4 * ((x + 1) / 2);
      }
      const __m128i a0 = load4(im.data, oy, 0), a1 = load4(im.data, oy, stride);
      const __m128i q00 = load4(im.data, pair0, 0), q10 = load4(im.data, pair1, 0);
      const __m128i q01 = load4(im.data, pair0, stride), q11 = load4(im.data, pair1, stride);
      _mm_storeu_ps(y,
                    blend(w00, w10, w01, w11, byteAt(a0, 0), byteAt(a0, 16), byteAt(a1, 0), byteAt(a1, 16)));
      _mm_storeu_ps(
          cu, blend(w00, w10, w01, w11, byteAt(q00, 8), byteAt(q10, 8), byteAt(q01, 8), byteAt(q11, 8)));
      _mm_storeu_ps(
          cv, blend(w00, w10, w01, w11, byteAt(q00, 24), byteAt(q10, 24), byteAt(q01, 24), byteAt(q11, 24)));
    }
    for (int i = 0; i < 4; ++i) r.ok[c + i] = 1;
    valid += 4;
  }
  return valid + sampleRowPortable<F>(im, r, c, r.cols);
}

}  // namespace

bool sse2RowsAvailable() { return true; }

int sampleRowSse2(const ImageView& im, const BandRow& r) {
  return im.format == PixelFormat::kBgr8 ? rowSse2<PixelFormat::kBgr8>(im, r)
                                         : rowSse2<PixelFormat::kYuyv>(im, r);
}
#else
bool sse2RowsAvailable() { return false; }
int sampleRowSse2(const ImageView& im, const BandRow& r) {
  return im.format == PixelFormat::kBgr8 ? sampleRowPortable<PixelFormat::kBgr8>(im, r, 0, r.cols)
                                         : sampleRowPortable<PixelFormat::kYuyv>(im, r, 0, r.cols);
}
#endif

}  // namespace natlm::horizon::detail
