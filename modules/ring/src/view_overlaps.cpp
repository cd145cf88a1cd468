// The measurements on a pair of calibration views (view_overlaps.hpp).
#include "view_overlaps.hpp"

#include <opencv2/core.hpp>

#include "natlm/core/angles.hpp"

namespace natlm::ring::detail {

Profile resample(const HorizonScan& s, double step) {
  Profile p;
  if (s.cols < 2) return p;
  const double lo = std::min(s.bearing_deg.front(), s.bearing_deg.back());
  const double hi = std::max(s.bearing_deg.front(), s.bearing_deg.back());
  p.b0 = lo;
  p.count = static_cast<int>(std::floor((hi - lo) / step)) + 1;
  p.rows = s.rows;
  for (auto& c : p.ch) c.assign(sz(p.rows) * sz(p.count), 0.0f);
  p.valid.assign(sz(p.rows) * sz(p.count), 0);
  // Profile rows keep one elevation: a row at offset o from the horizon at the optical axis lies at
  // o / cos(bearing) towards the image's sides (unless the sampler already kept the elevation), and
  // the two frames of a pair see their overlap at different bearings from their axes.
  const double row0 = s.row_offset_px.front();
  const double sp = s.rows > 1 ? (s.row_offset_px.back() - row0) / (s.rows - 1) : 1.0;
  // Bearings decrease with the column: walk the columns from the right (lowest bearing).
  int c = s.cols - 1;
  for (int m = 0; m < p.count; ++m) {
    const double b = lo + m * step;
    while (c > 1 && s.bearing_deg[sz(c - 1)] <= b) --c;
    const double b1 = s.bearing_deg[sz(c)], b0 = s.bearing_deg[sz(c - 1)];  // b1 <= b <= b0
    const double f = b0 > b1 ? std::clamp((b - b1) / (b0 - b1), 0.0, 1.0) : 0.0;
    const double k = s.constant_elevation ? 1.0 : 1.0 / std::cos(b * kRadPerDeg);
    for (int r = 0; r < s.rows; ++r) {
      const double q = s.rows > 1 ? (k * s.row_offset_px[sz(r)] - row0) / sp : 0.0;
      if (q < -1e-9 || q > s.rows - 1 + 1e-9) continue;  // this elevation leaves the band here
      const int ra = std::min(static_cast<int>(std::floor(q + 1e-9)), s.rows - 1),
                rb = std::min(ra + 1, s.rows - 1);
      const double g = std::clamp(q - ra, 0.0, 1.0);
      const std::size_t a1 = s.at(ra, c), a0 = s.at(ra, c - 1), c1 = s.at(rb, c), c0 = s.at(rb, c - 1);
      if (!s.valid[a1] || !s.valid[a0] || !s.valid[c1] || !s.valid[c0]) continue;
      const std::size_t j = p.at(r, m);
      auto at = [&](const std::vector<float>& ch) {
        const double top = (1 - f) * ch[a1] + f * ch[a0], bottom = (1 - f) * ch[c1] + f * ch[c0];
        return static_cast<float>((1 - g) * top + g * bottom);
      };
      p.ch[0][j] = at(s.y);
      p.ch[1][j] = at(s.u);
      p.ch[2][j] = at(s.v);
      p.valid[j] = 1;
    }
  }
  return p;
}

// Normalised correlation, pooled over the channels with contrast, of view a's samples against view b's
// at b-bearing = a-bearing - shift (linear interpolation in b). Every row is centred on its own mean
// over the overlap, so only what changes along the horizon counts: a blank wall above a floor has
// strong vertical structure but says nothing about the turn. -2 when nothing overlaps or nothing has
// contrast.
double overlapScore(const Profile& a, const Profile& b, double shift, double step, double minStd,
                    int minCount) {
  const OverlapGrid g(a, b, shift, step);
  // Pooled over the channels with contrast: a channel counts by its variance along the horizon, so
  // a nearly flat chroma channel's noise cannot outvote the luma's edges.
  double tab = 0.0, taa = 0.0, tbb = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    const std::vector<float>& ca = a.ch[ch];
    const std::vector<float>& cb = b.ch[ch];
    double n = 0, cab = 0, caa = 0, cbb = 0;
    for (int r = 0; r < a.rows; ++r) {
      double nr = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      g.row(a, b, r, [&](std::size_t ia, std::size_t ib0, std::size_t ib1) {
        const double x = ca[ia], y = (1 - g.f) * cb[ib0] + g.f * cb[ib1];
        nr += 1;
        sa += x;
        sb += y;
        saa += x * x;
        sbb += y * y;
        sab += x * y;
      });
      if (nr < 2) continue;
      n += nr;
      cab += sab - sa * sb / nr;
      caa += saa - sa * sa / nr;
      cbb += sbb - sb * sb / nr;
    }
    if (n < minCount * a.rows) return -2.0;
    if (caa < n * minStd * minStd || cbb < n * minStd * minStd) continue;
    tab += cab;
    taa += caa;
    tbb += cbb;
  }
  return taa > 0.0 && tbb > 0.0 ? tab / std::sqrt(taa * tbb) : -2.0;
}

OverlapMeans overlapMeans(const Profile& a, const Profile& b, double shift, double step, double rows_shift) {
  OverlapMeans o;
  forOverlap(a, b, shift, step, rows_shift, [&](std::size_t ia, const double* yb) {
    o.n += 1;
    for (int ch = 0; ch < 3; ++ch) {
      o.a[ch] += a.ch[ch][ia];
      o.b[ch] += yb[ch];
    }
  });
  if (o.n > 0)
    for (int ch = 0; ch < 3; ++ch) {
      o.a[ch] /= o.n;
      o.b[ch] /= o.n;
    }
  return o;
}

// Normalised 2-D correlation, pooled over the channels with contrast, of view a's samples against
// view b's at b-bearing = a-bearing - shift and b-offset = a-offset + rows_shift band rows (linear
// interpolation in both): the whole overlap centred on one mean per channel, so that a change down the
// rows (a floor meeting a wall, the top of a panel) says where the horizons lie. -2 when too little
// overlaps or nothing has contrast.
double verticalScore(const Profile& a, const Profile& b, double shift, double step, double rows_shift,
                     double minStd, int minCount) {
  double n = 0, sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0}, saa[3] = {0, 0, 0}, sbb[3] = {0, 0, 0},
         sab[3] = {0, 0, 0};
  forOverlap(a, b, shift, step, rows_shift, [&](std::size_t ia, const double* yb) {
    n += 1;
    for (int ch = 0; ch < 3; ++ch) {
      const double x = a.ch[ch][ia], y = yb[ch];
      sa[ch] += x;
      sb[ch] += y;
      saa[ch] += x * x;
      sbb[ch] += y * y;
      sab[ch] += x * y;
    }
  });
  if (n < 0.5 * minCount * a.rows) return -2.0;
  double tab = 0.0, taa = 0.0, tbb = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    const double caa = saa[ch] - sa[ch] * sa[ch] / n, cbb = sbb[ch] - sb[ch] * sb[ch] / n,
                 cab = sab[ch] - sa[ch] * sb[ch] / n;
    if (caa < n * minStd * minStd || cbb < n * minStd * minStd) continue;
    tab += cab;
    taa += caa;
    tbb += cbb;
  }
  return taa > 0.0 && tbb > 0.0 ? tab / std::sqrt(taa * tbb) : -2.0;
}

// Weighted least squares x_a - x_b = d over the pairs (weight w = 1 / sd^2 each), with a prior
// pulling every x towards 0.
std::vector<double> solvePairs(int n, const std::vector<int>& pa, const std::vector<int>& pb,
                               const std::vector<double>& d, const std::vector<double>& w,
                               double priorSigma) {
  cv::Mat A = cv::Mat::eye(n, n, CV_64F) / (priorSigma * priorSigma);
  cv::Mat rhs(n, 1, CV_64F, cv::Scalar(0)), x;
  for (std::size_t k = 0; k < d.size(); ++k) {
    A.at<double>(pa[k], pa[k]) += w[k];
    A.at<double>(pb[k], pb[k]) += w[k];
    A.at<double>(pa[k], pb[k]) -= w[k];
    A.at<double>(pb[k], pa[k]) -= w[k];
    rhs.at<double>(pa[k]) += w[k] * d[k];
    rhs.at<double>(pb[k]) -= w[k] * d[k];
  }
  cv::solve(A, rhs, x, cv::DECOMP_CHOLESKY);
  std::vector<double> out(sz(n));
  for (int i = 0; i < n; ++i) out[sz(i)] = x.at<double>(i);
  return out;
}

}  // namespace natlm::ring::detail
