#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/heading/baselines.hpp"

namespace natlm::heading {

void RegionBinning::prepare(const ring::Ring& ring) {
  requireUsableRing(ring, "binning");
  ring_ = &ring;
  votes_.assign(static_cast<std::size_t>(p_.regions), 0.0);
}

void RegionBinning::estimate(const HorizonScan& scan, HeadingLikelihood& out) {
  requireConsistentScan(scan, "binning");
  const ring::Ring& ring = *ring_;
  const int n = ring.bins, regions = p_.regions;
  out.p.resize(static_cast<std::size_t>(p_.bins));
  out.stamp_us = scan.stamp_us;
  out.horizon_offset_deg = 0.0f;  // (the report's method does not look for the horizon)
  std::fill(votes_.begin(), votes_.end(), 0.0);
  const int lr = scan.rows / 2, rr = ring.centreRow();
  // for every pixel in current_horizon_line / for every region / for every pixel_region in region:
  //   if equal(pixel, pixel_region) region->votes++      (report, 3.2)
  for (int c = 0; c < scan.cols; ++c) {
    const std::size_t i = scan.at(lr, c);
    if (!scan.valid[i]) continue;
    const float py = scan.y[i], pu = scan.u[i], pv = scan.v[i];
    for (int reg = 0; reg < regions; ++reg) {
      const int k0 = static_cast<int>(static_cast<long>(reg) * n / regions);
      const int k1 = static_cast<int>(static_cast<long>(reg + 1) * n / regions);
      long votes = 0;
      for (int k = k0; k < k1; ++k) {
        const std::size_t j = ring.at(rr, k);
        const float d = std::fabs(py - ring.y[j]) + std::fabs(pu - ring.u[j]) + std::fabs(pv - ring.v[j]);
        votes += d <= p_.equal_threshold ? 1 : 0;
      }
      votes_[static_cast<std::size_t>(reg)] += static_cast<double>(votes);
    }
  }
  // The region centres carry the votes; bins between them are interpolated linearly.
  const double regionDeg = 360.0 / regions, binDeg = 360.0 / p_.bins;
  double sum = 0.0;
  for (int k = 0; k < p_.bins; ++k) {
    const double pos = wrap360(k * binDeg - 0.5 * regionDeg) / regionDeg;
    const int a = static_cast<int>(std::floor(pos));
    const double f = pos - a;
    const double val = (1 - f) * votes_[static_cast<std::size_t>(wrapIndex(a, regions))] +
                       f * votes_[static_cast<std::size_t>(wrapIndex(a + 1, regions))];
    out.p[static_cast<std::size_t>(k)] = static_cast<float>(val);
    sum += val;
  }
  for (auto& x : out.p) x = sum > 0 ? static_cast<float>(x / sum) : 1.0f / static_cast<float>(p_.bins);
  summarise(out);
}

}  // namespace natlm::heading
