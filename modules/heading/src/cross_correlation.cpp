#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/heading/baselines.hpp"
#include "natlm/heading/line_resample.hpp"

namespace natlm::heading {

void CrossCorrelation::prepare(const ring::Ring& ring) {
  requireUsableRing(ring, "xcorr");
  ring_ = &ring;
  cc_.assign(static_cast<std::size_t>(ring.bins), 0.0);
  line_.reserve(4096);
}

void CrossCorrelation::estimate(const HorizonScan& scan, HeadingLikelihood& out) {
  requireConsistentScan(scan, "xcorr");
  const ring::Ring& ring = *ring_;
  const int n = ring.bins;
  out.p.assign(static_cast<std::size_t>(p_.bins), 0.0f);
  out.stamp_us = scan.stamp_us;
  out.horizon_offset_deg = 0.0f;  // (the report's method does not look for the horizon)
  // The current horizon line at the ring's resolution (the report compares pixel with ring pixel).
  ResampledLine& line = line_;
  resampleByBearing(scan, scan.rows / 2, ring.resolution_deg, line);
  const int rr = ring.centreRow();
  const float* ry = &ring.y[ring.at(rr, 0)];
  const float* ru = &ring.u[ring.at(rr, 0)];
  const float* rv = &ring.v[ring.at(rr, 0)];
  // for i in ring: for j in line: cross_corr[i] += diff(ring[(i+j) % N], line[j])   (report, 3.3)
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int j = 0; j < line.count; ++j) {
      const auto sj = static_cast<std::size_t>(j);
      if (!line.valid[sj]) continue;
      const auto k = static_cast<std::size_t>((i + j) % n);
      s += std::fabs(ry[k] - line.y[sj]) + std::fabs(ru[k] - line.u[sj]) + std::fabs(rv[k] - line.v[sj]);
    }
    cc_[static_cast<std::size_t>(i)] = s;
  }
  // Best match at the minimum; invert into a distribution. Displacement i puts the optical axis at
  // centre-heading i * res - line.start_deg (line sample 0 is the rightmost column).
  const double mx = *std::max_element(cc_.begin(), cc_.end());
  const double binDeg = 360.0 / p_.bins;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double heading = wrap360(i * ring.resolution_deg - line.start_deg);
    const int k = wrapIndex(static_cast<int>(std::lround(heading / binDeg)), p_.bins);
    const double val = mx - cc_[static_cast<std::size_t>(i)];
    out.p[static_cast<std::size_t>(k)] += static_cast<float>(val);
    sum += val;
  }
  for (auto& x : out.p) x = sum > 0 ? static_cast<float>(x / sum) : 1.0f / static_cast<float>(p_.bins);
  summarise(out);
}

}  // namespace natlm::heading
