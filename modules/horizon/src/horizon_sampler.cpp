#include "natlm/horizon/horizon_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "band_rows.hpp"
#include "natlm/core/angles.hpp"
#include "natlm/horizon/yuv.hpp"
#include "natlm/interfaces/representations.hpp"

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
  if (params_.max_cols < 1) throw std::invalid_argument("max_cols must be >= 1");
  for (auto* v : {&lineU_, &lineV_, &rowStretch_})
    v->assign(static_cast<std::size_t>(params_.max_cols), 0.0f);
  avx2_ = params_.simd && params_.avx2 && detail::avx2RowsAvailable();
  sse2_ = params_.simd && !avx2_ && detail::sse2RowsAvailable();
  if (!(params_.row_spacing_px > 0.0) || !(params_.column_step_px >= 0.25))
    throw std::invalid_argument("row_spacing_px must be > 0 and column_step_px >= 0.25");
}

namespace {

// Every band sample, one band row at a time (the scan's rows lie contiguous in memory): row r at
// offset o_r * k_c along the normal (nu, nv) from the line point (lu_c, lv_c) of column c. Single
// precision is ample: image coordinates below 4096 carry about 2e-4 px of rounding.
int sampleBand(const ImageView& im, const float* lu, const float* lv, const float* kc, float nu, float nv,
               float rowScale, bool avx2, bool sse2, HorizonScan& out) {
  int validCount = 0;
  for (int r = 0; r < out.rows; ++r) {
    const float o = rowScale * out.row_offset_px[static_cast<std::size_t>(r)];  // image pixels
    const std::size_t base = out.at(r, 0);
    const detail::BandRow row{lu,
                              lv,
                              kc,
                              o * nu,
                              o * nv,
                              out.cols,
                              out.y.data() + base,
                              out.u.data() + base,
                              out.v.data() + base,
                              out.valid.data() + base};
    if (avx2)
      validCount += detail::sampleRowAvx2(im, row);
    else if (sse2)
      validCount += detail::sampleRowSse2(im, row);
    else if (im.format == PixelFormat::kBgr8)
      validCount += detail::sampleRowPortable<PixelFormat::kBgr8>(im, row, 0, row.cols);
    else
      validCount += detail::sampleRowPortable<PixelFormat::kYuyv>(im, row, 0, row.cols);
  }
  return validCount;
}

// The band samples inside the framework's occluder boxes (CameraFrame::occluders) become invalid, at
// the positions sampleBand read them from; returns how many valid samples that removed.
int maskBoxes(const CameraFrame& frame, const float* lu, const float* lv, const float* kc, float nu, float nv,
              float rowScale, HorizonScan& out) {
  int removed = 0;
  const float oFirst = rowScale * out.row_offset_px.front(), oLast = rowScale * out.row_offset_px.back();
  for (int i = 0; i < frame.n_occluders; ++i) {
    const ImageBox& b = frame.occluders[static_cast<std::size_t>(i)];
    for (int c = 0; c < out.cols; ++c) {
      // (the column's samples lie on a segment from its first row's point to its last row's)
      const float ua = lu[c] + oFirst * nu * kc[c], ub = lu[c] + oLast * nu * kc[c];
      if (std::max(ua, ub) < b.u0 || std::min(ua, ub) > b.u1) continue;
      for (int r = 0; r < out.rows; ++r) {
        const float o = rowScale * out.row_offset_px[static_cast<std::size_t>(r)];
        const float u = lu[c] + (o * nu) * kc[c], v = lv[c] + (o * nv) * kc[c];
        if (u < b.u0 || u > b.u1 || v < b.v0 || v > b.v1) continue;
        std::uint8_t& ok = out.valid[out.at(r, c)];
        removed += ok;
        ok = 0;
      }
    }
  }
  return removed;
}

}  // namespace

const char HorizonSampler::kBadOccluders[] = "bad occluder box";

const char* HorizonSampler::trySample(const CameraFrame& frame, HorizonScan& out, bool* no_horizon) const {
  if (no_horizon != nullptr) *no_horizon = false;
  out.finite = false;  // (until the band is written)
  const ImageView& im = frame.image;
  const CameraIntrinsics& k = frame.intrinsics;
  if (!im.data || im.width < 2 || im.height < 2) return "empty image";
  const std::size_t bpp = im.format == PixelFormat::kBgr8 ? 3 : 2;
  if (im.stride < static_cast<std::size_t>(im.width) * bpp) return "image stride too small";
  if (im.format == PixelFormat::kYuyv && im.width % 2 != 0) return "YUYV width must be even";
  const HorizonLine& h = frame.horizon;
  if (!std::isfinite(h.u0) || !std::isfinite(h.v0) || !std::isfinite(h.u1) || !std::isfinite(h.v1))
    return "horizon line is not finite";
  if (!(k.fx > 0.0) || !std::isfinite(k.fx) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
    return "bad intrinsics";
  if (int box = -1; occluderProblem(frame, box) != nullptr) return kBadOccluders;
  double du = h.u1 - h.u0, dv = h.v1 - h.v0;
  const double len = std::hypot(du, dv);
  if (len < 1.0) return "horizon line points coincide";
  du /= len;
  dv /= len;
  if (du < 0.0) {  // direction points to the image's right
    du = -du;
    dv = -dv;
  }
  if (du < 0.2) {
    if (no_horizon != nullptr) *no_horizon = true;
    return "horizon line is nearly vertical (|roll| > 78 deg)";
  }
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
  // Per column: its bearing, its point on the line and (constant elevation) how much farther from
  // the line a row's elevation lies there: a ray s pixels along the line is sqrt(f^2 + d^2 + s^2)
  // long, so the same angle above the horizon lies that much farther out than at the foot (s = 0).
  float* lu = lineU_.data();
  float* lv = lineV_.data();
  float* kc = rowStretch_.data();
  for (int c = 0; c < cols; ++c) {
    const double s = sMin + c * colStep;
    // s grows to the right; bearings grow to the left (CCW).
    out.bearing_deg[static_cast<std::size_t>(c)] = static_cast<float>(bearingAlongHorizon(-s, dist, k.fx));
    lu[c] = static_cast<float>(pu + s * du);
    lv[c] = static_cast<float>(pv + s * dv);
    kc[c] = params_.constant_elevation
                ? static_cast<float>(std::sqrt(1.0 + s * s / (k.fx * k.fx + dist * dist)))
                : 1.0f;
  }
  const auto fnu = static_cast<float>(nu), fnv = static_cast<float>(nv), fs = static_cast<float>(pxScale);
  const int validCount = sampleBand(im, lu, lv, kc, fnu, fnv, fs, avx2_, sse2_, out);
  if (validCount == 0) {
    if (no_horizon != nullptr) *no_horizon = true;
    return "horizon line lies outside the image";
  }
  boxed_ = frame.n_occluders > 0 ? maskBoxes(frame, lu, lv, kc, fnu, fnv, fs, out) : 0;
  masked_ = mask_.apply(im, BandGeometry{pu, pv, du, dv, nu, nv, sMin, colStep}, out);
  out.finite = true;  // (interpolated 8-bit pixels and finite geometry: the estimators need not check)
  return nullptr;
}

void HorizonSampler::sample(const CameraFrame& frame, HorizonScan& out) const {
  bool no_horizon = false;
  const char* why = trySample(frame, out, &no_horizon);
  if (why == nullptr) return;
  if (no_horizon) throw NoHorizonInView(why);
  if (why == kBadOccluders) {  // (the details only here: building them allocates)
    int box = -1;
    const char* what = occluderProblem(frame, box);
    throw std::invalid_argument(box < 0 ? std::string(what) + " (" + std::to_string(frame.n_occluders) +
                                              ", at most " + std::to_string(CameraFrame::kMaxOccluders) + ")"
                                        : "occluder box " + std::to_string(box) + ": " + what +
                                              " (u0 <= u1, v0 <= v1, finite)");
  }
  throw std::invalid_argument(why);
}

}  // namespace natlm::horizon
