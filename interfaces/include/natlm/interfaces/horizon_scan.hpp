#pragma once
// HorizonScan: the pixels of a band of rows along the horizon line, in YUV, with the bearing of
// every sample relative to the optical axis and a validity mask.
#include <cstdint>
#include <vector>

namespace natlm {

/// A band of `rows` lines parallel to the horizon, each sampled at `cols` points along it.
/// Row r lies at perpendicular offset `row_offset_px[r]` from the kinematic horizon (positive
/// is down in the image). Sample (r, c) is stored at index r * cols + c. Columns run left to right
/// in the image, so `bearing_deg` decreases with c. Buffers are sized once (`reserve`) and reused.
struct HorizonScan {
  std::int64_t stamp_us = 0;
  int rows = 0;
  int cols = 0;
  /// [rows], pixels perpendicular to the line, + is down: image pixels, or reference pixels when
  /// the sampler has a reference focal length (horizon::SamplerParams::reference_focal_px)
  std::vector<float> row_offset_px;
  /// true: each row keeps one elevation across the band (the offsets are those at the foot of the
  /// perpendicular from the principal point); false: each row is a line parallel to the horizon.
  bool constant_elevation = false;
  std::vector<float> bearing_deg;   ///< [cols], bearing relative to the optical axis, CCW (left) +
  std::vector<float> y, u, v;       ///< [rows*cols], 0..255
  std::vector<std::uint8_t> valid;  ///< [rows*cols], 1 = inside the image and usable
  /// true: every value is finite by construction (horizon::HorizonSampler sets it on each sample), so
  /// the estimators skip their per-frame check for NaN and infinities. Leave it false in a scan filled
  /// by other code: the check then runs (about a microsecond per frame).
  bool finite = false;

  void reserve(int max_rows, int max_cols) {
    const auto n = static_cast<std::size_t>(max_rows) * static_cast<std::size_t>(max_cols);
    row_offset_px.reserve(static_cast<std::size_t>(max_rows));
    bearing_deg.reserve(static_cast<std::size_t>(max_cols));
    y.reserve(n);
    u.reserve(n);
    v.reserve(n);
    valid.reserve(n);
  }
  /// Resize within the reserved capacity (no allocation after the first frame of that size).
  void resize(int r, int c) {
    rows = r;
    cols = c;
    const auto n = static_cast<std::size_t>(r) * static_cast<std::size_t>(c);
    row_offset_px.resize(static_cast<std::size_t>(r));
    bearing_deg.resize(static_cast<std::size_t>(c));
    y.resize(n);
    u.resize(n);
    v.resize(n);
    valid.resize(n);
  }
  [[nodiscard]] std::size_t at(int r, int c) const {
    return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c);
  }
};

}  // namespace natlm
