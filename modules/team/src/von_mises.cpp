// Von Mises modes of a heading likelihood (von_mises.hpp).
#include "natlm/team/von_mises.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "natlm/core/angles.hpp"

namespace natlm::team {

double kappaFromResultant(double r) {
  // Best & Fisher (1981), the usual piecewise approximation of the inverse of I1/I0.
  r = std::clamp(r, 0.0, 0.9999);
  if (r < 0.53) return 2.0 * r + r * r * r + 5.0 * std::pow(r, 5) / 6.0;
  if (r < 0.85) return -0.4 + 1.39 * r + 0.43 / (1.0 - r);
  return 1.0 / (r * r * r - 4.0 * r * r + 3.0 * r);
}

int fitVonMises(std::span<const float> p, std::span<VonMisesMode> out, const VonMisesFitParams& params) {
  const int n = static_cast<int>(p.size());
  if (n < 8 || out.empty()) return 0;
  const double bin_deg = 360.0 / n;
  // Floor = 10th percentile, found without allocating: the smallest value v with at least n/10
  // bins <= v (n is small, 360, so the quadratic scan costs ~0.1 ms only on the team path).
  const int rank = std::max(1, n / 10);
  float floor_p = 0.0f;
  {
    float lo = *std::min_element(p.begin(), p.end());
    float hi = *std::max_element(p.begin(), p.end());
    for (int it = 0; it < 40; ++it) {  // bisection on the value
      const float mid = 0.5f * (lo + hi);
      const auto below = std::count_if(p.begin(), p.end(), [mid](float x) { return x <= mid; });
      (below >= rank ? hi : lo) = mid;
    }
    floor_p = hi;
  }
  const int half = std::max(1, static_cast<int>(std::lround(params.window_deg / bin_deg)));
  const int max_modes = std::min<int>(params.max_modes, static_cast<int>(out.size()));
  // A bin within +-window of an earlier mode belongs to that mode: it neither seeds nor feeds another.
  const auto claimed = [&](int k, int count_so_far) {
    for (int j = 0; j < count_so_far; ++j)
      if (angularDistance(k * bin_deg, out[static_cast<std::size_t>(j)].mean_deg) <= params.window_deg) return true;
    return false;
  };
  const auto at = [&](int k) { return p[static_cast<std::size_t>(wrapIndex(k, n))]; };
  int count = 0;
  for (int m = 0; m < max_modes; ++m) {
    // Seed: the highest local maximum further than min_separation from every earlier mode.
    int best = -1;
    for (int k = 0; k < n; ++k) {
      const bool local_max = at(k) >= at(k - 1) && at(k) >= at(k + 1) && at(k) > floor_p;
      bool near = false;
      for (int j = 0; j < count; ++j)
        near = near || angularDistance(k * bin_deg, out[static_cast<std::size_t>(j)].mean_deg) < params.min_separation_deg;
      if (local_max && !near && !claimed(k, count) && (best < 0 || at(k) > at(best))) best = k;
    }
    if (best < 0) break;
    double mass = 0.0, c = 0.0, s = 0.0;
    for (int d = -half; d <= half; ++d) {
      const int k = wrapIndex(best + d, n);
      if (claimed(k, count)) continue;
      const double q = std::max(0.0, static_cast<double>(p[static_cast<std::size_t>(k)]) - floor_p);
      const double a = k * bin_deg * kRadPerDeg;
      mass += q;
      c += q * std::cos(a);
      s += q * std::sin(a);
    }
    if (mass < params.min_weight) break;
    auto& mode = out[static_cast<std::size_t>(count)];
    mode.mean_deg = static_cast<float>(wrap360(std::atan2(s, c) * kDegPerRad));
    mode.kappa = static_cast<float>(std::min(1e4, kappaFromResultant(std::hypot(c, s) / mass)));
    mode.weight = static_cast<float>(std::min(1.0, mass));
    ++count;
  }
  // Weights of overlapping windows can add above 1 on a very peaked input: scale them back.
  double total = 0.0;
  for (int i = 0; i < count; ++i) total += out[static_cast<std::size_t>(i)].weight;
  if (total > 1.0)
    for (int i = 0; i < count; ++i) out[static_cast<std::size_t>(i)].weight = static_cast<float>(out[static_cast<std::size_t>(i)].weight / total);
  return count;
}

void reconstructLikelihood(std::span<const VonMisesMode> modes, std::span<float> p) {
  const int n = static_cast<int>(p.size());
  if (n == 0) return;
  double wsum = 0.0;
  for (const auto& m : modes) wsum += std::clamp(static_cast<double>(m.weight), 0.0, 1.0);
  const double uniform = std::max(0.0, 1.0 - wsum) / n;
  std::fill(p.begin(), p.end(), static_cast<float>(uniform));
  for (const auto& m : modes) {
    // exp(kappa (cos d - 1)) avoids overflow for large kappa; normalised over the bins.
    double norm = 0.0;
    for (int k = 0; k < n; ++k) norm += std::exp(m.kappa * (std::cos((k * 360.0 / n - m.mean_deg) * kRadPerDeg) - 1.0));
    if (!(norm > 0.0)) continue;
    const double w = std::clamp(static_cast<double>(m.weight), 0.0, 1.0) / norm;
    for (int k = 0; k < n; ++k)
      p[static_cast<std::size_t>(k)] += static_cast<float>(
          w * std::exp(m.kappa * (std::cos((k * 360.0 / n - m.mean_deg) * kRadPerDeg) - 1.0)));
  }
  double total = 0.0;
  for (float x : p) total += x;
  if (total > 0.0)
    for (auto& x : p) x = static_cast<float>(x / total);
}

}  // namespace natlm::team
