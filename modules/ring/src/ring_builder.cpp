// Ring stitching (source report, 4.1): calibration views taken on the centre spot are placed at the
// bearing of each column and averaged where they overlap.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "natlm/core/angles.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::ring {

Ring buildRing(const std::vector<CalibrationView>& views, double resolution_deg, RingBuildReport* report) {
  if (views.empty()) throw std::invalid_argument("no calibration views");
  if (!(resolution_deg >= 0.01 && resolution_deg <= 10.0))
    throw std::invalid_argument("resolution_deg must be in [0.01, 10]");
  const double binsD = 360.0 / resolution_deg;
  const int bins = static_cast<int>(std::lround(binsD));
  if (std::fabs(binsD - bins) > 1e-6) throw std::invalid_argument("resolution_deg must divide 360");
  const int rows = views.front().scan->rows;
  for (const auto& v : views) {
    if (!v.scan || v.scan->rows != rows) throw std::invalid_argument("calibration views differ in band rows");
    if (!std::isfinite(v.heading_deg)) throw std::invalid_argument("calibration heading is not finite");
    if (!(v.y_gain > 0.0) || !std::isfinite(v.y_gain) || !std::isfinite(v.u_offset) ||
        !std::isfinite(v.v_offset) || !std::isfinite(v.horizon_px))
      throw std::invalid_argument("calibration view: y_gain must be > 0 and the offsets finite");
  }
  Ring ring;
  ring.resolution_deg = resolution_deg;
  ring.bins = bins;
  ring.rows = rows;
  ring.row_offset_px = views.front().scan->row_offset_px;
  const auto n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(bins);
  std::vector<double> sy(n, 0.0), su(n, 0.0), sv(n, 0.0), sw(n, 0.0);
  // Per bin of the centre row: per-view means, to measure how well overlapping views agree.
  std::vector<double> wsum(static_cast<std::size_t>(bins), 0.0);
  std::vector<double> disagreeSum(static_cast<std::size_t>(bins), 0.0),
      disagreeW(static_cast<std::size_t>(bins), 0.0);
  std::vector<double> vy(static_cast<std::size_t>(bins)), vu(vy.size()), vv(vy.size()), vw(vy.size());
  const int cr = rows / 2;
  double overlapSum = 0.0;
  long overlapCount = 0;
  for (const auto& view : views) {
    const HorizonScan& s = *view.scan;
    // (band rows are evenly spaced: the horizon's offset in rows)
    const double spacing =
        rows > 1 ? (static_cast<double>(s.row_offset_px.back()) - s.row_offset_px.front()) / (rows - 1) : 1.0;
    const double shiftRows = view.horizon_px / spacing;
    std::fill(vw.begin(), vw.end(), 0.0);
    std::fill(vy.begin(), vy.end(), 0.0);
    std::fill(vu.begin(), vu.end(), 0.0);
    std::fill(vv.begin(), vv.end(), 0.0);
    for (int c = 0; c < s.cols; ++c) {
      const double pos =
          wrap360(view.heading_deg + s.bearing_deg[static_cast<std::size_t>(c)]) / resolution_deg;
      const int k0 = static_cast<int>(std::floor(pos));
      const double f = pos - k0;
      const int ks[2] = {wrapIndex(k0, bins), wrapIndex(k0 + 1, bins)};
      const double ws[2] = {1.0 - f, f};
      for (int r = 0; r < rows; ++r) {
        // The view's band at this ring row's offset plus its horizon (between two band rows), or
        // nothing where that leaves the band.
        const double q = r + shiftRows;
        const int ra = static_cast<int>(std::floor(q + 1e-9));
        if (ra < 0 || ra >= rows) continue;
        const int rb = std::min(ra + 1, rows - 1);
        const double g = std::clamp(q - ra, 0.0, 1.0);
        const std::size_t i = s.at(ra, c), i1 = s.at(rb, c);
        if (!s.valid[i] || (g > 1e-9 && !s.valid[i1])) continue;
        const double y = std::clamp(((1 - g) * s.y[i] + g * s.y[i1]) / view.y_gain, 0.0, 255.0);
        const double u = std::clamp((1 - g) * s.u[i] + g * s.u[i1] - view.u_offset, 0.0, 255.0);
        const double v = std::clamp((1 - g) * s.v[i] + g * s.v[i1] - view.v_offset, 0.0, 255.0);
        for (int t = 0; t < 2; ++t) {
          const std::size_t j = ring.at(r, ks[t]);
          sy[j] += ws[t] * y;
          su[j] += ws[t] * u;
          sv[j] += ws[t] * v;
          sw[j] += ws[t];
          if (r == cr) {
            const auto kk = static_cast<std::size_t>(ks[t]);
            vy[kk] += ws[t] * y;
            vu[kk] += ws[t] * u;
            vv[kk] += ws[t] * v;
            vw[kk] += ws[t];
          }
        }
      }
    }
    // Compare this view's mean colour per bin with the running mean of the views before it.
    for (int k = 0; k < bins; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (vw[kk] <= 0.0) continue;
      const std::size_t j = ring.at(cr, k);
      const double prevW = sw[j] - vw[kk];
      if (prevW > 1e-9) {
        const double d = std::fabs((sy[j] - vy[kk]) / prevW - vy[kk] / vw[kk]) +
                         std::fabs((su[j] - vu[kk]) / prevW - vu[kk] / vw[kk]) +
                         std::fabs((sv[j] - vv[kk]) / prevW - vv[kk] / vw[kk]);
        disagreeSum[kk] += d;
        disagreeW[kk] += 1.0;
        overlapSum += d;
        ++overlapCount;
      }
      wsum[kk] += vw[kk];
    }
  }
  ring.y.assign(n, 0.0f);
  ring.u.assign(n, 0.0f);
  ring.v.assign(n, 0.0f);
  ring.weight.assign(static_cast<std::size_t>(bins), 0.0f);
  ring.stability.assign(static_cast<std::size_t>(bins), 1.0f);
  for (int k = 0; k < bins; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    ring.weight[kk] = static_cast<float>(wsum[kk]);
    if (disagreeW[kk] > 0.0)
      ring.stability[kk] = static_cast<float>(std::exp(-disagreeSum[kk] / disagreeW[kk] / 30.0));
    for (int r = 0; r < rows; ++r) {
      const std::size_t j = ring.at(r, k);
      if (sw[j] > 0.0) {
        ring.y[j] = static_cast<float>(sy[j] / sw[j]);
        ring.u[j] = static_cast<float>(su[j] / sw[j]);
        ring.v[j] = static_cast<float>(sv[j] / sw[j]);
      }
    }
  }
  // Fill band rows that a view did not reach from the centre row, then gaps by circular interpolation.
  for (int k = 0; k < bins; ++k) {
    for (int r = 0; r < rows; ++r) {
      const std::size_t j = ring.at(r, k), c = ring.at(cr, k);
      if (sw[j] <= 0.0 && sw[c] > 0.0) {
        ring.y[j] = ring.y[c];
        ring.u[j] = ring.u[c];
        ring.v[j] = ring.v[c];
      }
    }
  }
  int gaps = 0, longest = 0, run = 0;
  int firstValid = -1;
  for (int k = 0; k < bins; ++k)
    if (ring.valid(k)) {
      firstValid = k;
      break;
    }
  if (firstValid < 0) throw std::invalid_argument("calibration views contain no valid pixels");
  for (int step = 1; step <= bins; ++step) {
    const int k = wrapIndex(firstValid + step, bins);
    if (!ring.valid(k)) {
      ++run;
      ++gaps;
      continue;
    }
    if (run > 0) {  // interpolate the gap between the previous valid bin and k
      const int a = wrapIndex(k - run - 1, bins);
      for (int g = 1; g <= run; ++g) {
        const float f = static_cast<float>(g) / static_cast<float>(run + 1);
        const int kg = wrapIndex(a + g, bins);
        for (int r = 0; r < rows; ++r) {
          const std::size_t ja = ring.at(r, a), jb = ring.at(r, k), jg = ring.at(r, kg);
          ring.y[jg] = (1 - f) * ring.y[ja] + f * ring.y[jb];
          ring.u[jg] = (1 - f) * ring.u[ja] + f * ring.u[jb];
          ring.v[jg] = (1 - f) * ring.v[ja] + f * ring.v[jb];
        }
        ring.stability[static_cast<std::size_t>(kg)] = 0.0f;
      }
      longest = std::max(longest, run);
      run = 0;
    }
  }
  if (report) {
    report->gap_bins = gaps;
    report->largest_gap_deg = longest * resolution_deg;
    report->mean_overlap_disagreement = overlapCount ? overlapSum / static_cast<double>(overlapCount) : 0.0;
  }
  return ring;
}

std::string bandMismatch(const Ring& ring, int band_rows, double row_spacing_px) {
  if (ring.row_offset_px.empty()) return {};
  const double half = 0.5 * (band_rows - 1) * row_spacing_px;
  const double lo = ring.row_offset_px.front(), hi = ring.row_offset_px.back();
  if (lo >= -half - 0.5 && hi <= half + 0.5) return {};
  char buf[256];
  std::snprintf(
      buf, sizeof buf,
      "the ring was recorded with band rows from %.1f to %.1f px, the horizon sampler's band reaches "
      "only +-%.1f px (band_rows %d, row_spacing_px %.2f): rebuild the ring with this horizon.yml",
      lo, hi, half, band_rows, row_spacing_px);
  return buf;
}

}  // namespace natlm::ring
