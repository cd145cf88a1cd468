#pragma once
// Synthetic horizons for tests: a 1-D world of coloured segments around the centre, seen by a level
// pinhole camera standing on the centre spot (no image needed).
#include <cmath>
#include <random>
#include <vector>

#include "natlm/core/angles.hpp"
#include "natlm/interfaces/horizon_scan.hpp"
#include "natlm/ring/ring.hpp"

namespace natlm::test {

struct SegmentWorld {
  std::vector<double> start_deg;  // segment k covers [start_deg[k], start_deg[k+1])
  std::vector<float> y, u, v;

  static SegmentWorld random(unsigned seed, int segments) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> col(40.0, 215.0);
    SegmentWorld w;
    for (int k = 0; k < segments; ++k) {
      w.start_deg.push_back(360.0 * k / segments +
                            (k ? std::uniform_real_distribution<double>(-3, 3)(rng) : 0.0));
      w.y.push_back(static_cast<float>(col(rng)));
      w.u.push_back(static_cast<float>(col(rng)));
      w.v.push_back(static_cast<float>(col(rng)));
    }
    return w;
  }
  static SegmentWorld uniform(float y, float u, float v) {
    SegmentWorld w;
    w.start_deg = {0.0};
    w.y = {y};
    w.u = {u};
    w.v = {v};
    return w;
  }
  [[nodiscard]] int at(double deg) const {
    const double d = wrap360(deg);
    int k = 0;
    while (k + 1 < static_cast<int>(start_deg.size()) && start_deg[static_cast<std::size_t>(k + 1)] <= d) ++k;
    return k;
  }
};

/// A scan of `rows` identical rows (offsets spaced 2 px) seen with the optical axis at heading_deg.
inline HorizonScan scanOf(const SegmentWorld& w, double heading_deg, int cols = 320, double fx = 299.0,
                          int rows = 45) {
  HorizonScan s;
  s.resize(rows, cols);
  const double cx = 0.5 * (cols - 1);
  for (int r = 0; r < rows; ++r)
    s.row_offset_px[static_cast<std::size_t>(r)] = static_cast<float>(2.0 * (r - rows / 2));
  for (int c = 0; c < cols; ++c) {
    const double b = std::atan2(cx - c, fx) * kDegPerRad;
    s.bearing_deg[static_cast<std::size_t>(c)] = static_cast<float>(b);
    const auto k = static_cast<std::size_t>(w.at(heading_deg + b));
    for (int r = 0; r < rows; ++r) {
      const std::size_t i = s.at(r, c);
      s.y[i] = w.y[k];
      s.u[i] = w.u[k];
      s.v[i] = w.v[k];
      s.valid[i] = 1;
    }
  }
  return s;
}

/// The ring a calibration of nine frames (left borders at 0, 40, ..., 320 deg) would give.
inline ring::Ring ringOf(const SegmentWorld& w, double resolution = 0.25, int rows = 45) {
  std::vector<HorizonScan> scans;
  std::vector<ring::CalibrationView> views;
  const double half = std::atan2(159.5, 299.0) * kDegPerRad;
  for (int i = 0; i < 9; ++i) scans.push_back(scanOf(w, 40.0 * i - half, 320, 299.0, rows));
  for (int i = 0; i < 9; ++i) views.push_back({&scans[static_cast<std::size_t>(i)], 40.0 * i - half});
  return ring::buildRing(views, resolution);
}

inline int argmax(const std::vector<float>& p) {
  int best = 0;
  for (int k = 1; k < static_cast<int>(p.size()); ++k)
    if (p[static_cast<std::size_t>(k)] > p[static_cast<std::size_t>(best)]) best = k;
  return best;
}

}  // namespace natlm::test
