#include "natlm/landmarks/ring_distance.hpp"

#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"

namespace natlm::landmarks {

std::vector<float> ringDistances(const std::vector<Landmark>& landmarks, int bins, double resolution_deg,
                                 const RingDistanceParams& params) {
  std::vector<float> out(static_cast<std::size_t>(std::max(bins, 0)), 0.0f);
  if (bins <= 0) return out;
  // Evidence per bin: inverse-variance weighted range (variance taken along the line of sight from
  // the centre: the covariance projected on the radial direction).
  std::vector<double> sw(out.size(), 0.0), swr(out.size(), 0.0);
  for (const Landmark& l : landmarks) {
    const double rng = std::hypot(l.x_m, l.y_m);
    if (rng < params.min_distance_m) continue;
    const double ex = l.x_m / rng, ey = l.y_m / rng;
    const double var = ex * ex * l.cov[0] + 2.0 * ex * ey * l.cov[1] + ey * ey * l.cov[2];
    const double sig = std::sqrt(std::max(l.cov[0], l.cov[2]));
    if (!(sig <= params.max_sigma_m)) continue;
    const int k = wrapIndex(static_cast<int>(std::lround(wrap360(std::atan2(l.y_m, l.x_m) * kDegPerRad) / resolution_deg)), bins);
    const double w = 1.0 / std::max(var, 1e-4);
    sw[static_cast<std::size_t>(k)] += w;
    swr[static_cast<std::size_t>(k)] += w * rng;
  }
  std::vector<int> known;
  for (int k = 0; k < bins; ++k)
    if (sw[static_cast<std::size_t>(k)] > 0.0) known.push_back(k);
  if (known.empty()) return out;
  auto rangeAt = [&](int k) { return swr[static_cast<std::size_t>(k)] / sw[static_cast<std::size_t>(k)]; };
  const int max_gap_bins = static_cast<int>(std::floor(params.max_gap_deg / resolution_deg));
  // Walk the circle from each known bin to the next (wrapping); fill linearly when close enough,
  // else leave unknown beyond half the allowed gap on each side.
  const std::size_t n = known.size();
  for (std::size_t i = 0; i < n; ++i) {
    const int k0 = known[i];
    const int k1 = known[(i + 1) % n];
    int gap = wrapIndex(k1 - k0, bins);
    if (gap == 0) gap = bins;  // a single landmark: the whole circle
    const double r0 = rangeAt(k0), r1 = rangeAt(k1);
    for (int s = 0; s < gap; ++s) {
      const int k = wrapIndex(k0 + s, bins);
      double r;
      if (gap <= max_gap_bins) {
        r = r0 + (r1 - r0) * static_cast<double>(s) / static_cast<double>(gap);
      } else if (s <= max_gap_bins / 2) {
        r = r0;
      } else if (gap - s <= max_gap_bins / 2) {
        r = r1;
      } else {
        continue;
      }
      out[static_cast<std::size_t>(k)] = static_cast<float>(r);
    }
  }
  return out;
}

void warpRingBearing(const std::vector<float>& distance_m, double resolution_deg, double x_m, double y_m,
                     std::vector<float>& out) {
  out.resize(distance_m.size());
  for (std::size_t k = 0; k < distance_m.size(); ++k) {
    const double phi_deg = static_cast<double>(k) * resolution_deg;
    const double d = distance_m[k];
    if (d <= 0.0) { out[k] = static_cast<float>(wrap360(phi_deg)); continue; }
    // Surroundings point S = d (cos phi, sin phi); its bearing from (x, y).
    const double sx = d * std::cos(phi_deg * kRadPerDeg), sy = d * std::sin(phi_deg * kRadPerDeg);
    out[k] = static_cast<float>(wrap360(std::atan2(sy - y_m, sx - x_m) * kDegPerRad));
  }
}

std::vector<float> warpRingBearing(const std::vector<float>& distance_m, double resolution_deg, double x_m,
                                   double y_m) {
  std::vector<float> out;
  warpRingBearing(distance_m, resolution_deg, x_m, y_m, out);
  return out;
}

double centreHeadingFromPose(const std::vector<float>& distance_m, double resolution_deg, double x_m, double y_m,
                             double heading_deg, double fallback_distance_m) {
  const int bins = static_cast<int>(distance_m.size());
  if (bins == 0) return wrap360(heading_deg);
  // The optical axis from P meets the surroundings where the warped bearing of a bin equals the
  // heading: find the bin where warped - heading changes sign (from P inside the surroundings the
  // warped bearing increases monotonically around the ring), and interpolate.
  auto warped = [&](int k) {
    const double phi = static_cast<double>(k) * resolution_deg;
    double d = distance_m[static_cast<std::size_t>(wrapIndex(k, bins))];
    if (d <= 0.0) d = fallback_distance_m;
    if (d <= 0.0) return wrap360(phi);
    return wrap360(std::atan2(d * std::sin(phi * kRadPerDeg) - y_m, d * std::cos(phi * kRadPerDeg) - x_m) * kDegPerRad);
  };
  double best = wrap360(heading_deg), best_err = 1e9;
  double prev = wrap180(warped(0) - heading_deg);
  for (int k = 1; k <= bins; ++k) {
    const double cur = wrap180(warped(k) - heading_deg);
    if (std::fabs(cur) < best_err) { best_err = std::fabs(cur); best = static_cast<double>(k) * resolution_deg; }
    if (prev <= 0.0 && cur >= 0.0 && cur - prev < 90.0) {
      const double t = cur - prev > 1e-12 ? -prev / (cur - prev) : 0.0;
      return wrap360((static_cast<double>(k - 1) + t) * resolution_deg);
    }
    prev = cur;
  }
  return wrap360(best);
}

}  // namespace natlm::landmarks
