#include "natlm/heading/line_resample.hpp"

#include <algorithm>
#include <cmath>

namespace natlm::heading {

void ResampledLine::reserve(int n) {
  const auto s = static_cast<std::size_t>(n);
  y.reserve(s);
  u.reserve(s);
  v.reserve(s);
  valid.reserve(s);
}

void resampleByBearing(const HorizonScan& scan, int row, double step_deg, ResampledLine& out) {
  const int cols = scan.cols;
  out.step_deg = step_deg;
  out.count = 0;
  if (cols < 2) return;
  // Bearings decrease with the column index.
  const double bRight = scan.bearing_deg[static_cast<std::size_t>(cols - 1)];
  const double bLeft = scan.bearing_deg[0];
  out.start_deg = bRight;
  const int n = static_cast<int>(std::floor((bLeft - bRight) / step_deg)) + 1;
  out.count = n;
  const auto sn = static_cast<std::size_t>(n);
  out.y.resize(sn);
  out.u.resize(sn);
  out.v.resize(sn);
  out.valid.resize(sn);
  int c = cols - 1;  // walks leftwards: bearing_deg[c] <= b <= bearing_deg[c-1]
  for (int j = 0; j < n; ++j) {
    const double b = bRight + j * step_deg;
    while (c > 1 && scan.bearing_deg[static_cast<std::size_t>(c - 1)] < b) --c;
    const double b0 = scan.bearing_deg[static_cast<std::size_t>(c)],
                 b1 = scan.bearing_deg[static_cast<std::size_t>(c - 1)];
    const float f = static_cast<float>(b1 > b0 ? std::clamp((b - b0) / (b1 - b0), 0.0, 1.0) : 0.0);
    float sy = 0, su = 0, sv = 0;
    int cnt = 0;
    const int r0 = row < 0 ? 0 : row, r1 = row < 0 ? scan.rows - 1 : row;
    for (int r = r0; r <= r1; ++r) {
      const std::size_t i0 = scan.at(r, c), i1 = scan.at(r, c - 1);
      if (!scan.valid[i0] || !scan.valid[i1]) continue;
      sy += (1 - f) * scan.y[i0] + f * scan.y[i1];
      su += (1 - f) * scan.u[i0] + f * scan.u[i1];
      sv += (1 - f) * scan.v[i0] + f * scan.v[i1];
      ++cnt;
    }
    const auto sj = static_cast<std::size_t>(j);
    out.valid[sj] = cnt > 0 ? 1 : 0;
    const float inv = cnt > 0 ? 1.0f / static_cast<float>(cnt) : 0.0f;
    out.y[sj] = sy * inv;
    out.u[sj] = su * inv;
    out.v[sj] = sv * inv;
  }
}

}  // namespace natlm::heading
