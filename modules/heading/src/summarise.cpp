// Confidence and top modes of a heading likelihood, shared by every method.
#include <algorithm>
#include <array>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/heading/estimator.hpp"
#include "natlm/heading/fast_math.hpp"

namespace natlm::heading {

void summarise(HeadingLikelihood& h) {
  const int n = h.bins();
  h.n_modes = 0;
  h.confidence = 0.0f;
  if (n < 3) return;
  // Confidence: 1 - normalised entropy (0 for uniform, 1 for a single bin).
  // (single-precision fastLn, within 2e-5 of std::log: the per-frame path; four partial sums keep
  // it vectorisable)
  float part[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (int k = 0; k < n; ++k) {
    const float x = h.p[static_cast<std::size_t>(k)];
    part[k & 3] -= x > 0.0f ? x * fastLn(x) : 0.0f;
  }
  const double ent = static_cast<double>((part[0] + part[1]) + (part[2] + part[3]));
  // (below 1e-5 it is the rounding of the single-precision sum: a flat distribution reads 0 exactly)
  const double conf = 1.0 - ent / std::log(static_cast<double>(n));
  h.confidence = conf < 1e-5 ? 0.0f : static_cast<float>(std::min(conf, 1.0));
  const double w = h.binWidthDeg();
  const int win = std::max(1, static_cast<int>(std::lround(10.0 / w)));  // +-10 deg: a mode's extent
  const int sup = std::max(1, static_cast<int>(std::lround(15.0 / w)));  // modes at least 15 deg apart
  // Greedy: take the largest remaining local maximum that is at least `sup` from the modes taken.
  // The local maxima are listed once (in bin order, so ties go to the lower bin as a full scan
  // would); a distribution with more of them than the list holds is scanned bin by bin.
  constexpr int kMaxPeaks = 512;
  std::array<int, kMaxPeaks> peaks{};
  int nPeaks = 0;
  bool listed = true;
  for (int k = 0; k < n && listed; ++k) {
    const float x = h.p[static_cast<std::size_t>(k)];
    // (the neighbours without a modulo: this loop runs over every bin of every frame)
    if (x <= 0.0f || x < h.p[static_cast<std::size_t>(k > 0 ? k - 1 : n - 1)] ||
        x < h.p[static_cast<std::size_t>(k + 1 < n ? k + 1 : 0)])
      continue;
    if (nPeaks == kMaxPeaks)
      listed = false;
    else
      peaks[static_cast<std::size_t>(nPeaks++)] = k;
  }
  const int candidates = listed ? nPeaks : n;
  for (int m = 0; m < HeadingLikelihood::kMaxModes; ++m) {
    int best = -1;
    float bestP = 0.0f;
    for (int i = 0; i < candidates; ++i) {
      const int k = listed ? peaks[static_cast<std::size_t>(i)] : i;
      const float x = h.p[static_cast<std::size_t>(k)];
      if (x <= bestP) continue;
      bool far = true;
      for (int t = 0; t < h.n_modes && far; ++t) {
        const int c =
            static_cast<int>(std::lround(h.modes[static_cast<std::size_t>(t)].centre_heading_deg / w));
        far = std::abs(wrapIndex(k - c + n / 2, n) - n / 2) >= sup;
      }
      if (!far) continue;
      // must be a local maximum
      const float l = h.p[static_cast<std::size_t>(wrapIndex(k - 1, n))],
                  r = h.p[static_cast<std::size_t>(wrapIndex(k + 1, n))];
      if (x < l || x < r) continue;
      best = k;
      bestP = x;
    }
    if (best < 0) break;
    double mass = 0.0, m1 = 0.0, m2 = 0.0;
    for (int d = -win; d <= win; ++d) {
      const double p = h.p[static_cast<std::size_t>(wrapIndex(best + d, n))];
      mass += p;
      m1 += p * d * w;
      m2 += p * d * w * d * w;
    }
    const double mean = mass > 0 ? m1 / mass : 0.0;
    const double var = mass > 0 ? std::max(0.0, m2 / mass - mean * mean) : 0.0;
    auto& md = h.modes[static_cast<std::size_t>(h.n_modes++)];
    md.centre_heading_deg = static_cast<float>(wrap360(best * w + mean));
    md.mass = static_cast<float>(mass);
    md.spread_deg = static_cast<float>(std::sqrt(var));
  }
}

}  // namespace natlm::heading
