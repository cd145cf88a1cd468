// The default estimator's sampling of the band: the integral image of a frame, each hypothesis's
// geometry (which columns and rows every line sample covers) and the line samples themselves.
// See horizon_matcher.hpp and docs/heading.md.
#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/heading/horizon_matcher.hpp"

namespace natlm::heading {
namespace {
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }
constexpr int kY = 0, kG = 3;
}  // namespace

void HorizonMatcher::integrate(const HorizonScan& scan) {
  // One integral image of (Y, U, V centred on 128 for float precision, invalid count), interleaved
  // so that a box of the band is four 4-float lookups. Built column sums first (vectorises across
  // columns), then prefix sums along each row (independent chains the core overlaps).
  const auto w = sz(scan.cols + 1), h = sz(scan.rows + 1);
  integral_.resize(4 * w * h);
  float* I = integral_.data();
  std::fill(I, I + 4 * w, 0.0f);
  for (int r = 0; r < scan.rows; ++r) {
    float* row = I + 4 * sz(r + 1) * w;
    const float* up = row - 4 * w;
    row[0] = row[1] = row[2] = row[3] = 0.0f;
    const std::size_t base = scan.at(r, 0);
    const float* y = scan.y.data() + base;
    const float* u = scan.u.data() + base;
    const float* v = scan.v.data() + base;
    const std::uint8_t* ok = scan.valid.data() + base;
    for (int c = 0; c < scan.cols; ++c) {  // column sums: up + this row's value
      float* q = row + 4 * sz(c + 1);
      const float* p = up + 4 * sz(c + 1);
      q[0] = p[0] + (y[c] - 128.0f);
      q[1] = p[1] + (u[c] - 128.0f);
      q[2] = p[2] + (v[c] - 128.0f);
      q[3] = p[3] + (ok[c] ? 0.0f : 1.0f);
    }
  }
  for (std::size_t r = 1; r < h; ++r) {  // then along each row
    float* row = I + 4 * r * w;
    for (std::size_t c = 1; c < w; ++c)
      for (std::size_t q = 0; q < 4; ++q) row[4 * c + q] += row[4 * (c - 1) + q];
  }
  stride_ = w;
}

namespace {
// The scan rows within half_px of offset_px (at least the nearest row); rows are evenly spaced.
// A window wholly outside the band gives r0 = r1 = -1: the sample is not seen.
void rowWindow(float row0, float row1, int rows, double offset_px, double half_px, int& r0, int& r1) {
  const double sp = rows > 1 ? (static_cast<double>(row1) - row0) / (rows - 1) : 1.0;
  const double lo = (offset_px - half_px - row0) / sp, hi = (offset_px + half_px - row0) / sp;
  if (lo > rows - 0.5 || hi < -0.5) {
    r0 = r1 = -1;
    return;
  }
  r0 = std::max(0, static_cast<int>(std::ceil(lo - 1e-9)));
  r1 = std::min(rows - 1, static_cast<int>(std::floor(hi + 1e-9)));
  if (r1 < r0) r0 = r1 = std::clamp(static_cast<int>(std::lround((offset_px - row0) / sp)), 0, rows - 1);
}
}  // namespace

void HorizonMatcher::buildGeometry(const HorizonScan& scan, const Hypothesis& h, Geometry& g) const {
  // Line sample j is ring offset d = j * step_ from the centre-heading, seen at view bearing beta(d),
  // its template rows magnified vertically by vscale(d).
  // Scale warp: beta(d) = scale * d * (1 + skew * scale * d / 30 deg), vscale = scale: magnification
  // for parallax, and a skew for oblique views (one side compressed, the other stretched).
  // Circle warp: the surroundings lie on a circle of radius 1 about the centre; the robot stands at
  // P = A - L v, L = 1 / scale, where A is the point at the centre-heading and v the optical axis,
  // oblique_deg off the radial direction at A. Then beta(d) is the bearing of the circle point at d
  // seen from P, and vscale(d) = 1 / |Q(d) - P| (nearer things look taller). Both are exact for a
  // round world and capture the two effects a scale alone cannot: an oblique view compresses the
  // view horizontally (cos of the obliquity) but not vertically, and the magnification changes
  // across the view.
  // Each sample covers the columns whose bearing falls in its footprint [beta(d - step/2),
  // beta(d + step/2)] (anti-aliasing).
  const std::vector<float>& bearing = scan.bearing_deg;
  const int cols = static_cast<int>(bearing.size());
  const bool circle = !p_.obliques_deg.empty();
  const double L = 1.0 / h.scale, gam = (h.oblique_deg) * kRadPerDeg;
  const double vx = std::cos(gam), vy = std::sin(gam), px = 1.0 - L * vx, py = -L * vy;
  auto beta = [&](double d) {
    if (circle) {
      const double t = (d)*kRadPerDeg, qx = std::cos(t) - px, qy = std::sin(t) - py;
      return kDegPerRad * std::atan2(vx * qy - vy * qx, vx * qx + vy * qy);
    }
    const double b = h.scale * d;
    return b * (1.0 + h.skew * std::clamp(b / 30.0, -1.5, 1.5));
  };
  auto vscale = [&](double d) {
    if (!circle) return h.scale;
    const double t = (d)*kRadPerDeg;
    return 1.0 / std::hypot(std::cos(t) - px, std::sin(t) - py);
  };
  g.front = bearing.front();
  g.back = bearing.back();
  g.cols = cols;
  g.rows = scan.rows;
  g.row0 = scan.row_offset_px.front();
  g.row1 = scan.row_offset_px.back();
  const double left = std::min(p_.view_half_deg, static_cast<double>(g.front));
  const double right = std::max(-p_.view_half_deg, static_cast<double>(g.back));
  // Circle warp: beyond +-90 deg of the centre-heading the mapping is no longer needed (or monotonic
  // for a robot near the circle); the view never spans that much of the ring.
  const int reach = circle ? std::min(n_ / 4, static_cast<int>(90.0 / step_)) : n_ / 4;
  g.jmax = 0;
  while (g.jmax < reach && beta((g.jmax + 1.5) * step_) <= left) ++g.jmax;
  g.jmin = 0;
  while (g.jmin > -reach && beta((g.jmin - 1.5) * step_) >= right) --g.jmin;
  const double s2 = 2.0 * p_.centre_sigma_deg * p_.centre_sigma_deg;
  int col = cols - 1;  // bearings decrease with the column index: walk from the right
  for (int j = g.jmin; j <= g.jmax; ++j) {
    const auto sj = sz(j - g.jmin);
    const double lo = beta((j - 0.5) * step_), hi = beta((j + 0.5) * step_);
    while (col > 0 && bearing[sz(col)] < lo) --col;
    int k0 = col;
    while (k0 > 0 && bearing[sz(k0 - 1)] <= hi) --k0;
    g.k0[sj] = k0;
    g.k1[sj] = std::max(k0, col);
    const double b = 0.5 * (lo + hi);
    g.w[sj] = static_cast<float>(std::exp(-b * b / s2));
    const double vs = vscale(j * step_);
    for (std::size_t k = 0; k < p_.ring_rows_px.size(); ++k)
      rowWindow(g.row0, g.row1, g.rows, vs * p_.ring_rows_px[k] + h.offset_px,
                std::max(vs * p_.band_half_px, 1.0), g.r0[k * maxLen_ + sj], g.r1[k * maxLen_ + sj]);
  }
}

bool HorizonMatcher::sampleLine(const HorizonScan& scan, const Hypothesis& h, std::size_t row) {
  Geometry& g = geom_[h.index];
  const std::vector<float>& bearing = scan.bearing_deg;
  if (g.cols != static_cast<int>(bearing.size()) || g.front != bearing.front() || g.back != bearing.back() ||
      g.rows != scan.rows || g.row0 != scan.row_offset_px.front() || g.row1 != scan.row_offset_px.back())
    buildGeometry(scan, h, g);  // the camera's bearings changed (first frame, other horizon slope)
  jmin_ = g.jmin;
  jmax_ = g.jmax;
  const int len = jmax_ - jmin_ + 1;
  if (len < 5) return false;
  for (auto& l : line_) l.resize(sz(len));
  lineW_.resize(sz(len));
  const int* r0 = g.r0.data() + row * maxLen_;
  const int* r1 = g.r1.data() + row * maxLen_;
  const HorizonMatcher& owner = shared_ ? *shared_ : *this;
  const float* band = owner.integral_.data();
  const std::size_t stride = owner.stride_;
  for (int j = 0; j < len; ++j) {
    const auto sj = sz(j);
    const auto k0 = sz(g.k0[sj]), k1 = sz(g.k1[sj] + 1);
    if (r0[sj] < 0) {  // this template row falls outside the band at this sample's magnification
      for (int c = 0; c < 3; ++c) line_[sz(c)][sj] = 128.0f;
      lineW_[sj] = 0.0f;
      continue;
    }
    const std::size_t top = sz(r0[sj]) * stride, bottom = sz(r1[sj] + 1) * stride;
    const int cnt = static_cast<int>(k1 - k0) * (r1[sj] - r0[sj] + 1);
    const float* a = band + 4 * (bottom + k1);
    const float* b = band + 4 * (top + k1);
    const float* c0 = band + 4 * (bottom + k0);
    const float* d = band + 4 * (top + k0);
    float box[4];
    for (int q = 0; q < 4; ++q) box[q] = a[q] - b[q] - c0[q] + d[q];
    const float inv = 1.0f / static_cast<float>(cnt);
    for (int c = 0; c < 3; ++c) line_[sz(c)][sj] = 128.0f + box[c] * inv;
    lineW_[sj] = 2.0f * box[3] <= static_cast<float>(cnt) + 0.5f ? g.w[sj] : 0.0f;
  }
  for (int j = 0; j < len; ++j) {
    const int jl = std::max(0, j - 1), jr = std::min(len - 1, j + 1);
    line_[kG][sz(j)] = (lineW_[sz(jl)] > 0 && lineW_[sz(jr)] > 0 && jr > jl)
                           ? (line_[kY][sz(jr)] - line_[kY][sz(jl)]) / static_cast<float>(jr - jl)
                           : 0.0f;
  }
  a0_ = 0;
  a1_ = len - 1;
  while (a0_ <= a1_ && lineW_[sz(a0_)] <= 0.0f) ++a0_;
  while (a1_ >= a0_ && lineW_[sz(a1_)] <= 0.0f) --a1_;
  wsum_ = 0.0;
  for (float w : lineW_) wsum_ += w;
  return a1_ - a0_ >= 4 && wsum_ >= 3.0;
}

}  // namespace natlm::heading
