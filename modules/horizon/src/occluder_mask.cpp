// Occluder mask from the field boundary: see occluder_mask.hpp.
#include "natlm/horizon/occluder_mask.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natlm/horizon/yuv.hpp"

namespace natlm::horizon {
namespace {
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// Nearest pixel, YUV; the caller keeps (x, y) inside the image.
Yuv pixelAt(const ImageView& im, int x, int y) {
  const std::uint8_t* row = im.data + sz(y) * im.stride;
  if (im.format == PixelFormat::kBgr8) return bgrToYuv(row[3 * x], row[3 * x + 1], row[3 * x + 2]);
  return {static_cast<float>(row[2 * x]), static_cast<float>(row[4 * (x / 2) + 1]),
          static_cast<float>(row[4 * (x / 2) + 3])};
}
}  // namespace

OccluderMask::OccluderMask(const OccluderParams& p, int max_cols) : p_(p) {
  if (!(p_.column_step_px >= 1.0) || !(p_.scan_step_px >= 0.5) || !(p_.gap_px >= 0.0) || p_.dilate_px < 0)
    throw std::invalid_argument(
        "occluder mask: column_step_px >= 1, scan_step_px >= 0.5, gap_px >= 0, "
        "dilate_px >= 0");
  const auto n = sz(max_cols + 2);
  x_.reserve(n);
  b_.reserve(n);
  hull_.reserve(n);
  idx_.reserve(n);
  occluded_.reserve(n);
  fy_.reserve(n);
  fu_.reserve(n);
  fv_.reserve(n);
}

int OccluderMask::apply(const ImageView& im, const BandGeometry& g, HorizonScan& scan) {
  if (!p_.enabled || scan.cols < 2) return 0;
  x_.clear();
  b_.clear();
  int withField = 0;
  const int every = std::max(1, static_cast<int>(std::lround(p_.column_step_px / g.step)));
  // The frame's field colour: the median of the green pixels where each scanned column leaves the
  // image (the ground nearest the robot). Green surroundings differ from it in shade.
  fy_.clear();
  fu_.clear();
  fv_.clear();
  auto edgeDepth = [&](double u0, double v0) {
    double t = g.nv > 1e-9 ? (im.height - 1 - v0) / g.nv : 0.0;
    if (g.nu > 1e-9) t = std::min(t, (im.width - 1 - u0) / g.nu);
    if (g.nu < -1e-9) t = std::min(t, -u0 / g.nu);
    return t;
  };
  auto pixel = [&](double u0, double v0, double t) {
    const int x = std::clamp(static_cast<int>(std::lround(u0 + t * g.nu)), 0, im.width - 1);
    const int y = std::clamp(static_cast<int>(std::lround(v0 + t * g.nv)), 0, im.height - 1);
    return pixelAt(im, x, y);
  };
  auto greenish = [&](const Yuv& q) {
    return q.u <= p_.max_chroma && q.v <= p_.max_chroma && q.y >= p_.min_luma;
  };
  for (int c = 0; c < scan.cols; c += every) {
    const double s = g.s_min + c * g.step;
    const double u0 = g.pu + s * g.du, v0 = g.pv + s * g.dv, tMax = edgeDepth(u0, v0);
    if (tMax <= p_.min_depth_px) continue;
    const Yuv q = pixel(u0, v0, tMax);
    if (!greenish(q)) continue;
    fy_.push_back(q.y);
    fu_.push_back(q.u);
    fv_.push_back(q.v);
  }
  if (fy_.size() < 3) return 0;  // no field at the image's bottom: nothing to measure against
  auto median = [](std::vector<float>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const float my = median(fy_), mu = median(fu_), mv = median(fv_);
  auto field = [&](const Yuv& q) {
    return greenish(q) && std::fabs(q.u - mu) <= p_.chroma_tolerance &&
           std::fabs(q.v - mv) <= p_.chroma_tolerance && std::fabs(q.y - my) <= p_.luma_tolerance;
  };
  for (int c = 0; c < scan.cols; c += every) {
    const double s = g.s_min + c * g.step;
    const double u0 = g.pu + s * g.du, v0 = g.pv + s * g.dv;
    // Depth below the horizon at which this column's normal leaves the image.
    const double tMax = edgeDepth(u0, v0);
    if (tMax <= p_.min_depth_px) continue;  // the horizon is at or below the image's bottom here
    // Walk up from the image's edge; the field ends where a non-green run exceeds gap_px.
    double top = -1.0, lastGreen = tMax + p_.scan_step_px;
    for (double t = tMax; t >= p_.min_depth_px; t -= p_.scan_step_px) {
      if (field(pixel(u0, v0, t))) {
        lastGreen = t;
        top = t;
      } else if (lastGreen - t > p_.gap_px) {
        break;
      }
    }
    withField += top >= 0.0 ? 1 : 0;
    x_.push_back(c);
    b_.push_back(top >= 0.0 ? top : tMax);  // no field at all: something fills the column to the edge
  }
  if (x_.size() < 3 || withField < p_.min_field_share * static_cast<double>(x_.size())) return 0;
  // Lower convex hull (in depth) of (column, boundary depth): the field's own boundary.
  idx_.clear();
  for (int i = 0; i < static_cast<int>(x_.size()); ++i) {
    while (idx_.size() >= 2) {
      const int a = idx_[idx_.size() - 2], b = idx_.back();
      const double cross = (x_[sz(b)] - x_[sz(a)]) * (b_[sz(i)] - b_[sz(a)]) -
                           (b_[sz(b)] - b_[sz(a)]) * (x_[sz(i)] - x_[sz(a)]);
      if (cross <= 0.0)
        idx_.pop_back();  // b lies on or above the chord a-i: not on the lower hull
      else
        break;
    }
    idx_.push_back(i);
  }
  hull_.assign(x_.size(), 0.0);
  for (std::size_t k = 0; k + 1 < idx_.size(); ++k) {
    const int a = idx_[k], b = idx_[k + 1];
    for (int i = a; i <= b; ++i) {
      const double f = b > a ? (x_[sz(i)] - x_[sz(a)]) / (x_[sz(b)] - x_[sz(a)]) : 0.0;
      hull_[sz(i)] = b_[sz(a)] + f * (b_[sz(b)] - b_[sz(a)]);
    }
  }
  // Columns whose field ends well below the boundary: occluded; spread to the band's columns.
  occluded_.assign(sz(scan.cols), 0);
  const int grow = static_cast<int>(std::ceil(p_.dilate_px / g.step)) + every / 2;
  for (std::size_t i = 0; i < x_.size(); ++i) {
    if (b_[i] - hull_[i] <= p_.margin_px + p_.margin_share * std::max(0.0, hull_[i])) continue;
    const int c = static_cast<int>(x_[i]);
    for (int k = std::max(0, c - grow); k <= std::min(scan.cols - 1, c + grow); ++k) occluded_[sz(k)] = 1;
  }
  int masked = 0;
  for (int c = 0; c < scan.cols; ++c) masked += occluded_[sz(c)];
  if (masked > p_.max_masked_share * scan.cols) return 0;
  for (int c = 0; c < scan.cols; ++c) {
    if (!occluded_[sz(c)]) continue;
    for (int r = 0; r < scan.rows; ++r) scan.valid[scan.at(r, c)] = 0;
  }
  return masked;
}

}  // namespace natlm::horizon
