#include "natlm/mhkf/simulated_heading.hpp"

#include <cmath>
#include <algorithm>
#include <numbers>
#include <vector>

#include "natlm/core/angles.hpp"

namespace natlm::mhkf {

SimulatedHeading::SimulatedHeading(const SimulatedHeadingParams& params) : params_(params), rng_(params.seed) {}

double SimulatedHeading::uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

double SimulatedHeading::gaussian() {
  const double u1 = 1.0 - uniform(), u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

void SimulatedHeading::make(double truth_deg, std::int64_t stamp_us, std::uint8_t player, HeadingLikelihood& out) {
  const int n = params_.bins;
  out.p.resize(static_cast<std::size_t>(n));
  out.stamp_us = stamp_us;
  out.player = player;
  out.n_modes = 0;
  const double bin = 360.0 / n;
  if (uniform() < params_.flat_prob) {
    for (float& v : out.p) v = 1.0f / static_cast<float>(n);
    out.confidence = 0.0f;
    return;
  }
  double peak = truth_deg + params_.sigma_deg * gaussian();
  if (uniform() < params_.wrong_mode_prob) peak = truth_deg + 30.0 + 300.0 * uniform();
  const bool second = uniform() < params_.second_mode_prob;
  const double second_at = truth_deg + 30.0 + 300.0 * uniform();
  const double m1 = second ? 0.6 : 0.9, m2 = second ? 0.3 : 0.0;
  const double floor_m = 1.0 - m1 - m2;
  const double s = params_.sigma_deg;
  double sum = 0.0;
  std::vector<float>& p = out.p;
  for (int k = 0; k < n; ++k) {
    const double d1 = wrap180(k * bin - peak), d2 = wrap180(k * bin - second_at);
    const double g1 = std::exp(-0.5 * d1 * d1 / (s * s)) * bin / (std::sqrt(2.0 * std::numbers::pi) * s);
    const double g2 = second ? std::exp(-0.5 * d2 * d2 / (s * s)) * bin / (std::sqrt(2.0 * std::numbers::pi) * s) : 0.0;
    const double v = m1 * g1 + m2 * g2 + floor_m / n;
    p[static_cast<std::size_t>(k)] = static_cast<float>(v);
    sum += v;
  }
  double entropy = 0.0;
  for (float& v : p) {
    v = static_cast<float>(v / sum);
    if (v > 0.0f) entropy -= static_cast<double>(v) * std::log(static_cast<double>(v));
  }
  // Confidence: 1 - normalised entropy (0 flat, towards 1 concentrated).
  out.confidence = static_cast<float>(std::max(0.0, 1.0 - entropy / std::log(static_cast<double>(n))));
  out.modes[0] = HeadingMode{static_cast<float>(wrap360(peak)), static_cast<float>(m1), static_cast<float>(s)};
  out.n_modes = 1;
  if (second) {
    out.modes[1] = HeadingMode{static_cast<float>(wrap360(second_at)), static_cast<float>(m2), static_cast<float>(s)};
    out.n_modes = 2;
  }
}

bool SimulatedHeadingSource::headingFor(std::size_t /*row_index*/, const TrackRow& row, std::int64_t stamp_us,
                                        HeadingLikelihood& out) {
  if (!row.centre_heading_deg) return false;
  sim_.make(*row.centre_heading_deg, stamp_us, static_cast<std::uint8_t>(row.robot), out);
  return true;
}

}  // namespace natlm::mhkf
