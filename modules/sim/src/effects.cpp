// Photometric effects, in the order a camera applies them: motion blur (the scene smears during
// the exposure), vignetting (lens), exposure gain and white balance (lighting change), YUV422
// chroma sharing (the Nao's pixel format), sensor noise, then quantisation to 8 bits.
#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "natlm/sim/renderer.hpp"

namespace natlm::sim {
namespace {
std::uint8_t toByte(double v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }
}  // namespace

void Renderer::applyEffects(int v_min, int v_max, const Effects& fx, Rng& rng) {
  const int w = cam_.intr.width;
  const int blur = std::min(fx.blur_px, w);
  const float gain[3] = {static_cast<float>(fx.gain * fx.wb_b), static_cast<float>(fx.gain * fx.wb_g),
                         static_cast<float>(fx.gain * fx.wb_r)};
  const float vig = static_cast<float>(std::clamp(fx.vignetting, 0.0, 0.99));
  if (fx.lens_blur_sigma_px > 0.05) {  // the optics first: a soft lens, rows outside the band clamped
    cv::Mat band = fimg_.rowRange(v_min, v_max + 1);
    cv::GaussianBlur(band, band, cv::Size(0, 0), fx.lens_blur_sigma_px, fx.lens_blur_sigma_px,
                     cv::BORDER_REPLICATE);
  }
  if (fx.blur_v_px > 1) {
    // Vertical box blur of blur_v_px rows (a walk's bob during the exposure), rows clamped to the
    // rendered ones; a running window down each column.
    const int len = std::min(fx.blur_v_px, v_max - v_min + 1), up = len / 2, down = len - 1 - up;
    std::vector<float>& col = colTmp_;
    col.resize(static_cast<std::size_t>(v_max - v_min + 1));
    for (int u = 0; u < w; ++u)
      for (int ch = 0; ch < 3; ++ch) {
        for (int v = v_min; v <= v_max; ++v)
          col[static_cast<std::size_t>(v - v_min)] = fimg_.ptr<float>(v)[3 * u + ch];
        for (int v = v_min; v <= v_max; ++v) {
          const int a = std::max(v_min, v - up), b = std::min(v_max, v + down);
          float sum = 0.0F;
          for (int t = a; t <= b; ++t) sum += col[static_cast<std::size_t>(t - v_min)];
          fimg_.ptr<float>(v)[3 * u + ch] = sum / static_cast<float>(b - a + 1);
        }
      }
  }
  for (int v = v_min; v <= v_max; ++v) {
    float* row = fimg_.ptr<float>(v);
    if (blur > 1) {
      // Horizontal box blur of `blur` pixels by a running sum over prefix sums; edges clamp.
      float* pre = row_tmp_.data();  // (w + 1) x 3 prefix sums
      pre[0] = pre[1] = pre[2] = 0.0F;
      for (int u = 0; u < w; ++u)
        for (int ch = 0; ch < 3; ++ch) pre[3 * (u + 1) + ch] = pre[3 * u + ch] + row[3 * u + ch];
      const int left = blur / 2, right = blur - 1 - left;
      for (int u = 0; u < w; ++u) {
        const int a = std::max(0, u - left), b = std::min(w - 1, u + right);
        const float inv = 1.0F / static_cast<float>(b - a + 1);
        for (int ch = 0; ch < 3; ++ch) row[3 * u + ch] = (pre[3 * (b + 1) + ch] - pre[3 * a + ch]) * inv;
      }
    }
    const float* vmap = &vignette_[static_cast<std::size_t>(v * w)];
    for (int u = 0; u < w; ++u) {
      const float k = 1.0F - vig * vmap[u];
      for (int ch = 0; ch < 3; ++ch) row[3 * u + ch] *= k * gain[ch];
    }
    if (fx.chroma_422) {
      // Pairs of pixels keep their own luma but share the mean chroma (BT.601 weights).
      for (int u = 0; u + 1 < w; u += 2) {
        float* p = row + 3 * u;
        float* q = p + 3;
        const float yp = 0.114F * p[0] + 0.587F * p[1] + 0.299F * p[2];
        const float yq = 0.114F * q[0] + 0.587F * q[1] + 0.299F * q[2];
        const float cb = ((p[0] - yp) + (q[0] - yq)) / 2, cr = ((p[2] - yp) + (q[2] - yq)) / 2;
        for (auto [px, yy] : {std::pair{p, yp}, std::pair{q, yq}}) {
          px[0] = yy + cb;
          px[2] = yy + cr;
          px[1] = (yy - 0.114F * px[0] - 0.299F * px[2]) / 0.587F;
        }
      }
    }
    auto* out = out_.ptr<std::uint8_t>(v);
    if (fx.noise_sigma > 0.0) {
      for (int i = 0; i < 3 * w; ++i) out[i] = toByte(row[i] + fx.noise_sigma * rng.normal());
    } else {
      for (int i = 0; i < 3 * w; ++i) out[i] = toByte(row[i]);
    }
  }
}

}  // namespace natlm::sim
