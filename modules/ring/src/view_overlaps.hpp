#pragma once
// What the registration of calibration views (view_alignment.cpp) measures on a pair of views: each
// view resampled onto an even grid of bearings, and its overlap with another view compared at a turn
// (and a vertical shift). Internal to the ring module.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "natlm/interfaces/horizon_scan.hpp"

namespace natlm::ring::detail {

inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// One view resampled onto an even grid of bearings (its own frame, degrees from the optical axis):
// sample m of row r at bearing b0 + m * step, channels Y, U, V; valid where both neighbouring
// columns were.
struct Profile {
  double b0 = 0.0;
  int count = 0, rows = 0;
  std::vector<float> ch[3];
  std::vector<std::uint8_t> valid;
  [[nodiscard]] std::size_t at(int r, int m) const { return sz(r) * sz(count) + sz(m); }
};

/// The view's band on that grid (rows kept at one elevation).
Profile resample(const HorizonScan& s, double step);

// Where view b's samples fall under view a's at b-bearing = a-bearing - shift: a's sample m of a row
// sits between b's samples base + m and base + m + 1, at fraction f.
struct OverlapGrid {
  int base;
  double f;
  OverlapGrid(const Profile& a, const Profile& b, double shift, double step) {
    const double off = (a.b0 - shift - b.b0) / step;  // b index of a's sample 0
    base = static_cast<int>(std::floor(off));
    f = off - base;
  }
  // fn(ia, ib0, ib1) for every sample of row r valid in both views, in order along the row.
  template <class Fn>
  void row(const Profile& a, const Profile& b, int r, Fn&& fn) const {
    for (int m = std::max(0, -base); m < a.count; ++m) {
      const int k = base + m;
      if (k + 1 >= b.count) break;
      const std::size_t ia = a.at(r, m), ib0 = b.at(r, k), ib1 = b.at(r, k + 1);
      if (a.valid[ia] && b.valid[ib0] && b.valid[ib1]) fn(ia, ib0, ib1);
    }
  }
};

// Normalised correlation of the overlap at b-bearing = a-bearing - shift, every row centred on its
// own mean (what changes along the horizon: the turn); -2 when nothing overlaps or has contrast.
double overlapScore(const Profile& a, const Profile& b, double shift, double step, double minStd,
                    int minCount);

// fn(ia, yb) for every sample ia of view a whose counterpart in view b (at b-bearing =
// a-bearing - shift, b-offset = a-offset + rows_shift band rows, linear interpolation in both) lies
// between four valid samples of b.
template <class Fn>
void forOverlap(const Profile& a, const Profile& b, double shift, double step, double rows_shift, Fn&& fn) {
  const OverlapGrid g(a, b, shift, step);
  for (int r = 0; r < a.rows; ++r) {
    const double q = r + rows_shift;
    const int rb = static_cast<int>(std::floor(q + 1e-9));
    if (rb < 0 || rb >= b.rows) continue;
    const int rb1 = std::min(rb + 1, b.rows - 1);
    const double f = std::clamp(q - rb, 0.0, 1.0);
    for (int m = std::max(0, -g.base); m < a.count; ++m) {
      const int k = g.base + m;
      if (k + 1 >= b.count) break;
      const std::size_t ia = a.at(r, m), t0 = b.at(rb, k), t1 = b.at(rb, k + 1), d0 = b.at(rb1, k),
                        d1 = b.at(rb1, k + 1);
      if (!a.valid[ia] || !b.valid[t0] || !b.valid[t1] || !b.valid[d0] || !b.valid[d1]) continue;
      double y[3];
      for (int ch = 0; ch < 3; ++ch) {
        const std::vector<float>& cb = b.ch[ch];
        const double top = (1 - g.f) * cb[t0] + g.f * cb[t1], bottom = (1 - g.f) * cb[d0] + g.f * cb[d1];
        y[ch] = (1 - f) * top + f * bottom;
      }
      fn(ia, y);
    }
  }
}

// Mean Y, U, V of the overlap of views a and b at b-bearing = a-bearing - shift and b-offset =
// a-offset + rows_shift band rows, every row; n = 0 when they do not overlap.
struct OverlapMeans {
  double n = 0, a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
};
OverlapMeans overlapMeans(const Profile& a, const Profile& b, double shift, double step, double rows_shift);

// Normalised 2-D correlation of the overlap at that turn and b-offset = a-offset + rows_shift band
// rows, the whole overlap centred on one mean per channel (where the horizons lie); -2 when too little
// overlaps or nothing has contrast.
double verticalScore(const Profile& a, const Profile& b, double shift, double step, double rows_shift,
                     double minStd, int minCount);

// Weighted least squares x_a - x_b = d over the pairs (weight w = 1 / sd^2 each), with a prior
// pulling every x towards 0.
std::vector<double> solvePairs(int n, const std::vector<int>& pa, const std::vector<int>& pb,
                               const std::vector<double>& d, const std::vector<double>& w, double priorSigma);

}  // namespace natlm::ring::detail
