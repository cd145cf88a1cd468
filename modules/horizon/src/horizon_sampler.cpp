#include "natlm/horizon/horizon_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natlm/core/angles.hpp"
#include "natlm/horizon/yuv.hpp"

namespace natlm::horizon {

double bearingAlongHorizon(double s_px, double d_px, double f_px) {
  // The horizon is the image of the horizontal directions at camera height. The ray through the foot
  // p0 of the perpendicular from the principal point is horizontal, with length sqrt(f^2 + d^2) in
  // pixel units, and the line's direction is horizontal and perpendicular to it: so a point s pixels
  // along the line looks atan2(s, sqrt(f^2 + d^2)) away from the optical axis's azimuth.
  return std::atan2(s_px, std::sqrt(f_px * f_px + d_px * d_px)) * kDegPerRad;
}

HorizonSampler::HorizonSampler(const SamplerParams& params)
    : params_(params), mask_(params.occluders, params.max_cols) {
  if (params_.band_rows < 1 || params_.band_rows > 63)
    throw std::invalid_argument("band_rows must be in [1, 63]");
  if (!(params_.row_spacing_px > 0.0) || !(params_.column_step_px >= 0.25))
    throw std::invalid_argument("row_spacing_px must be > 0 and column_step_px >= 0.25");
}

namespace {

// Bilinear sample of a BGR8 or YUYV image at (u, v); false outside [0, w-1] x [0, h-1]. The format
// is a template parameter so that the per-sample path has no format branch.
template <PixelFormat F>
inline bool sampleYuv(const ImageView& im, double u, double v, Yuv& out) {
  if (!(u >= 0.0) || !(v >= 0.0) || u > im.width - 1 || v > im.height - 1) return false;
  const int u0 = std::min(static_cast<int>(u), im.width - 2 < 0 ? 0 : im.width - 2);
  const int v0 = std::min(static_cast<int>(v), im.height - 2 < 0 ? 0 : im.height - 2);
  const float fu = static_cast<float>(u - u0), fv = static_cast<float>(v - v0);
  const int u1 = std::min(u0 + 1, im.width - 1), v1 = std::min(v0 + 1, im.height - 1);
  const float w00 = (1 - fu) * (1 - fv), w10 = fu * (1 - fv), w01 = (1 - fu) * fv, w11 = fu * fv;
  const std::uint8_t* r0 = im.data + static_cast<std::size_t>(v0) * im.stride;
  const std::uint8_t* r1 = im.data + static_cast<std::size_t>(v1) * im.stride;
  if constexpr (F == PixelFormat::kBgr8) {
    float c[3];
    for (int k = 0; k < 3; ++k) {
      c[k] = w00 * r0[u0 * 3 + k] + w10 * r0[u1 * 3 + k] + w01 * r1[u0 * 3 + k] + w11 * r1[u1 * 3 + k];
    }
    out = bgrToYuv(c[0], c[1], c[2]);
    return true;
  } else {
    // YUYV: Y at every pixel (byte 2u), U at byte 4*(u/2)+1 and V at 4*(u/2)+3 shared by a pixel pair.
    auto yAt = [](const std::uint8_t* row, int x) { return static_cast<float>(row[2 * x]); };
    auto uAt = [](const std::uint8_t* row, int x) { return static_cast<float>(row[4 * (x / 2) + 1]); };
    auto vAt = [](const std::uint8_t* row, int x) { return static_cast<float>(row[4 * (x / 2) + 3]); };
    out.y = w00 * yAt(r0, u0) + w10 * yAt(r0, u1) + w01 * yAt(r1, u0) + w11 * yAt(r1, u1);
    out.u = w00 * uAt(r0, u0) + w10 * uAt(r0, u1) + w01 * uAt(r1, u0) + w11 * uAt(r1, u1);
    out.v = w00 * vAt(r0, u0) + w10 * vAt(r0, u1) + w01 * vAt(r1, u0) + w11 * vAt(r1, u1);
    return true;
  }
}

// Every band sample: row r at offset o along the normal from the line point of column c.
template <PixelFormat F>
int sampleBand(const ImageView& im, double pu, double pv, double du, double dv, double nu, double nv,
               double sMin, double step, double f_px, double dist, double rowScale, bool elevation,
               HorizonScan& out) {
  int validCount = 0;
  for (int c = 0; c < out.cols; ++c) {
    const double s = sMin + c * step;
    // s grows to the right; bearings grow to the left (CCW).
    out.bearing_deg[static_cast<std::size_t>(c)] = static_cast<float>(bearingAlongHorizon(-s, dist, f_px));
    const double lu = pu + s * du, lv = pv + s * dv;
    // Constant elevation: a ray s pixels along the line is sqrt(f^2 + d^2 + s^2) long, so the same
    // angle above the horizon lies that much farther from the line than at the foot (s = 0).
    const double k = elevation ? std::sqrt(1.0 + s * s / (f_px * f_px + dist * dist)) : 1.0;
    for (int r = 0; r < out.rows; ++r) {
      const double o = k * rowScale * out.row_offset_px[static_cast<std::size_t>(r)];  // image pixels
      Yuv yuv{0, 0, 0};
      const bool ok = sampleYuv<F>(im, lu + o * nu, lv + o * nv, yuv);
      const std::size_t i = out.at(r, c);
      out.y[i] = yuv.y;
      out.u[i] = yuv.u;
      out.v[i] = yuv.v;
      out.valid[i] = ok ? 1 : 0;
      validCount += ok;
    }
  }
  return validCount;
}

}  // namespace

void HorizonSampler::sample(const CameraFrame& frame, HorizonScan& out) const {
  const ImageView& im = frame.image;
  const CameraIntrinsics& k = frame.intrinsics;
  if (!im.data || im.width < 2 || im.height < 2) throw std::invalid_argument("empty image");
  const std::size_t bpp = im.format == PixelFormat::kBgr8 ? 3 : 2;
  if (im.stride < static_cast<std::size_t>(im.width) * bpp)
    throw std::invalid_argument("image stride too small");
  if (im.format == PixelFormat::kYuyv && im.width % 2 != 0)
    throw std::invalid_argument("YUYV width must be even");
  const HorizonLine& h = frame.horizon;
  if (!std::isfinite(h.u0) || !std::isfinite(h.v0) || !std::isfinite(h.u1) || !std::isfinite(h.v1))
    throw std::invalid_argument("horizon line is not finite");
  if (!(k.fx > 0.0) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
    throw std::invalid_argument("bad intrinsics");
  double du = h.u1 - h.u0, dv = h.v1 - h.v0;
  const double len = std::hypot(du, dv);
  if (len < 1.0) throw std::invalid_argument("horizon line points coincide");
  du /= len;
  dv /= len;
  if (du < 0.0) {  // direction points to the image's right
    du = -du;
    dv = -dv;
  }
  if (du < 0.2) throw NoHorizonInView("horizon line is nearly vertical (|roll| > 78 deg)");
  const double nu = -dv, nv = du;  // normal, pointing down in the image
  // Foot of the perpendicular from the principal point, and the distance to it.
  const double t0 = (k.cx - h.u0) * du + (k.cy - h.v0) * dv;
  const double pu = h.u0 + t0 * du, pv = h.v0 + t0 * dv;
  const double dist = std::hypot(k.cx - pu, k.cy - pv);
  // Reference pixels (see SamplerParams) to image pixels.
  const double pxScale = params_.reference_focal_px > 0.0 ? k.fx / params_.reference_focal_px : 1.0;
  const double colStep = params_.column_step_px * pxScale;
  // Columns: the part of the line with u in [0, w-1], at column_step_px along the line.
  const double sMin = (0.0 - pu) / du, sMax = (im.width - 1 - pu) / du;
  const int cols =
      std::clamp(static_cast<int>(std::floor((sMax - sMin) / colStep + 1e-9)) + 1, 1, params_.max_cols);
  const int rows = params_.band_rows;
  if (out.rows * out.cols < rows * cols) out.reserve(rows, std::max(cols, params_.max_cols));
  out.resize(rows, cols);
  out.stamp_us = frame.stamp_us;
  out.constant_elevation = params_.constant_elevation;
  const double mid = 0.5 * (rows - 1);
  for (int r = 0; r < rows; ++r)
    out.row_offset_px[static_cast<std::size_t>(r)] = static_cast<float>((r - mid) * params_.row_spacing_px);
  const int validCount = im.format == PixelFormat::kBgr8
                             ? sampleBand<PixelFormat::kBgr8>(im, pu, pv, du, dv, nu, nv, sMin, colStep, k.fx,
                                                              dist, pxScale, params_.constant_elevation, out)
                             : sampleBand<PixelFormat::kYuyv>(im, pu, pv, du, dv, nu, nv, sMin, colStep, k.fx,
                                                              dist, pxScale, params_.constant_elevation, out);
  if (validCount == 0) throw NoHorizonInView("horizon line lies outside the image");
  masked_ = mask_.apply(im, BandGeometry{pu, pv, du, dv, nu, nv, sMin, colStep}, out);
}

}  // namespace natlm::horizon
