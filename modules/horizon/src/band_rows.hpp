#pragma once
// One band row of the horizon sampler: the portable version (also the fallback at the image's
// borders), and AVX2 and SSE2 versions for x86 that compute the very same values eight or four
// samples at a time (same operations in the same order, no fused multiply-adds: bit-identical, tested).
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "natlm/horizon/yuv.hpp"
#include "natlm/interfaces/camera.hpp"

namespace natlm::horizon::detail {

/// Row samples c in [0, cols): image point (lu[c] + ou * kc[c], lv[c] + ov * kc[c]); outputs Y, U, V
/// and validity (inside the image) per sample.
struct BandRow {
  const float* lu;
  const float* lv;
  const float* kc;
  float ou, ov;
  int cols;
  float* y;
  float* u;
  float* v;
  std::uint8_t* ok;
};

/// Bilinear sample of a BGR8 or YUYV image at (u, v); false outside [0, w-1] x [0, h-1].
template <PixelFormat F>
inline bool sampleYuv(const ImageView& im, float u, float v, float& y, float& cu, float& cv) {
  if (!(u >= 0.0f) || !(v >= 0.0f) || u > static_cast<float>(im.width - 1) ||
      v > static_cast<float>(im.height - 1))
    return false;
  const int u0 = std::min(static_cast<int>(u), im.width - 2 < 0 ? 0 : im.width - 2);
  const int v0 = std::min(static_cast<int>(v), im.height - 2 < 0 ? 0 : im.height - 2);
  const float fu = u - static_cast<float>(u0), fv = v - static_cast<float>(v0);
  const int u1 = std::min(u0 + 1, im.width - 1);
  const std::size_t dv = v0 + 1 < im.height ? im.stride : 0;
  const float w00 = (1 - fu) * (1 - fv), w10 = fu * (1 - fv), w01 = (1 - fu) * fv, w11 = fu * fv;
  const std::uint8_t* r0 = im.data + static_cast<std::size_t>(v0) * im.stride;
  const std::uint8_t* r1 = r0 + dv;
  if constexpr (F == PixelFormat::kBgr8) {
    float c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = w00 * r0[u0 * 3 + k] + w10 * r0[u1 * 3 + k] + w01 * r1[u0 * 3 + k] + w11 * r1[u1 * 3 + k];
    }
    const Yuv o = bgrToYuv(c[0], c[1], c[2]);
    y = o.y;
    cu = o.u;
    cv = o.v;
  } else {
    // YUYV: Y at every pixel (byte 2u), U at byte 4*(u/2)+1 and V at 4*(u/2)+3 shared by a pixel pair.
    auto yAt = [](const std::uint8_t* row, int x) { return static_cast<float>(row[2 * x]); };
    auto uAt = [](const std::uint8_t* row, int x) { return static_cast<float>(row[4 * (x / 2) + 1]); };
    auto vAt = [](const std::uint8_t* row, int x) { return static_cast<float>(row[4 * (x / 2) + 3]); };
    y = w00 * yAt(r0, u0) + w10 * yAt(r0, u1) + w01 * yAt(r1, u0) + w11 * yAt(r1, u1);
    cu = w00 * uAt(r0, u0) + w10 * uAt(r0, u1) + w01 * uAt(r1, u0) + w11 * uAt(r1, u1);
    cv = w00 * vAt(r0, u0) + w10 * vAt(r0, u1) + w01 * vAt(r1, u0) + w11 * vAt(r1, u1);
  }
  return true;
}

/// Samples [c0, c1) of the row with sampleYuv; returns how many were inside the image.
template <PixelFormat F>
inline int sampleRowPortable(const ImageView& im, const BandRow& r, int c0, int c1) {
  int valid = 0;
  for (int c = c0; c < c1; ++c) {
    float sy = 0.0f, su = 0.0f, sv = 0.0f;
    const bool in = sampleYuv<F>(im, r.lu[c] + r.ou * r.kc[c], r.lv[c] + r.ov * r.kc[c], sy, su, sv);
    r.y[c] = sy;
    r.u[c] = su;
    r.v[c] = sv;
    r.ok[c] = in ? 1 : 0;
    valid += in;
  }
  return valid;
}

/// Whether this CPU and build run the AVX2 rows.
bool avx2RowsAvailable();
/// The whole row, eight samples at a time where all eight lie inside the image with a pixel to
/// spare, the rest with sampleRowPortable. Precondition: avx2RowsAvailable().
int sampleRowAvx2(const ImageView& im, const BandRow& r);
/// Whether this build runs the SSE2 rows (every x86-64 CPU).
bool sse2RowsAvailable();
/// The whole row as sampleRowAvx2, four samples at a time with SSE2. Precondition: sse2RowsAvailable().
int sampleRowSse2(const ImageView& im, const BandRow& r);

}  // namespace natlm::horizon::detail
