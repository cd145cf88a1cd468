// The default estimator as it was before the coarse-to-fine search and the per-ring tables (commit
// 98245fb, namespace natlm::heading::reference): test_full_search.cpp checks that the full search
// (coarse_peaks: 0) still gives its likelihoods bit for bit. Not built into the library.
// The default estimator's horizon: the offset of the winning hypothesis, refined, and its tracking
// over frames (Params::horizon_track_rate). See horizon_matcher.hpp and docs/heading.md ("The
// horizon from the image").
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "reference/horizon_matcher.hpp"

namespace natlm::heading::reference {

void HorizonMatcher::refineHorizon() {
  // The winner's offset, refined by a parabola through the best scores of its warp at the
  // neighbouring offsets when both were evaluated (the offsets sit on an even grid in the shipped
  // config; an uneven one gets the parabola through its three points).
  const std::size_t nOff = p_.offsets_px.size(), wo = winner_ % nOff;
  horizonPx_ = p_.offsets_px[wo];
  if (wo == 0 || wo + 1 >= nOff) return;
  const double l = hypTop_[winner_ - 1], c = hypTop_[winner_], r = hypTop_[winner_ + 1];
  if (!std::isfinite(l) || !std::isfinite(r)) return;
  const double x0 = p_.offsets_px[wo - 1], x1 = p_.offsets_px[wo], x2 = p_.offsets_px[wo + 1];
  // Vertex of the parabola through (x0, l), (x1, c), (x2, r); c is the largest, so it is a maximum
  // between x0 and x2 unless the three are collinear.
  const double d0 = (c - l) / (x1 - x0), d1 = (r - c) / (x2 - x1), curv = (d1 - d0) / (x2 - x0);
  if (!(curv < 0.0)) return;
  horizonPx_ = std::clamp(0.5 * (x0 + x1) - d0 / (2.0 * curv), x0, x2);
}

void HorizonMatcher::measureQuality() {
  // The winner's score per term it correlated, its margin over the best heading more than 15
  // degrees from its peak, and the share of its view it could use.
  Quality& q = quality_;
  q.terms = hypTerms_[winner_];
  q.usable = hypUsable_[winner_];
  q.per_term = q.terms > 0.0 ? hypTop_[winner_] / q.terms : 0.0;
  int peak = 0;
  for (int c = 1; c < n_; ++c)
    if (best_[static_cast<std::size_t>(c)] > best_[static_cast<std::size_t>(peak)]) peak = c;
  const int away = static_cast<int>(std::ceil(15.0 / step_));
  double other = -std::numeric_limits<double>::infinity();
  for (int c = 0; c < n_; ++c) {
    const int d = std::abs(c - peak), dist = std::min(d, n_ - d);
    if (dist > away) other = std::max(other, best_[static_cast<std::size_t>(c)]);
  }
  q.margin = std::isfinite(other) ? best_[static_cast<std::size_t>(peak)] - other : 0.0;
}

std::pair<double, double> HorizonMatcher::calibrated() const {
  // What the match's quality says of how far to trust it (Params::calibration_*): a poor match gets a
  // flatter peak, one that stands out little above the rest more uniform mass.
  const Quality& q = quality_;
  int colours = 0;
  for (int c = 0; c < 3; ++c) colours += p_.channel_weight[static_cast<std::size_t>(c)] > 0.0 ? 1 : 0;
  const double maxTerms =
      std::max(1.0, static_cast<double>(colours * static_cast<int>(p_.ring_rows_px.size())));
  double temperature = p_.temperature, floor = p_.uniform_floor;
  if (const auto& t = p_.calibration_temperature; t.size() == 4)
    temperature *= std::exp(std::clamp(
        t[0] + t[1] * (0.75 - q.per_term) + t[2] * (1.0 - q.usable) + t[3] * (1.0 - q.terms / maxTerms), -3.0,
        3.0));
  if (const auto& f = p_.calibration_floor; f.size() == 4) {
    const double z = f[0] + f[1] * q.margin + f[2] * (q.per_term - 0.75) + f[3] * (1.0 - q.usable);
    floor += (1.0 - floor) / (1.0 + std::exp(-std::clamp(z, -40.0, 40.0)));
  }
  return {temperature, floor};
}

void HorizonMatcher::trackHorizon(double offset_px) {
  // A running mean at first (the first frames find a calibration error quickly), then an
  // exponential one at the rate asked (it follows a head that slowly changes). It starts with four
  // frames' worth of 0, and no frame moves it by more than a fifth of the offsets' span: one frame
  // whose winner is a false fit far up or down must not move the search.
  ++tracked_;
  const auto [omin, omax] = std::minmax_element(p_.offsets_px.begin(), p_.offsets_px.end());
  const double reach = 0.2 * (*omax - *omin);
  const double rate = std::max(p_.horizon_track_rate, 1.0 / (tracked_ + 4));
  const double innovation = std::clamp(offset_px - centrePx_, -reach, reach);
  centrePx_ += rate * innovation;
  spreadPx2_ += rate * (innovation * innovation - spreadPx2_);
  // The search's middle offset moves once the centre lies clearly nearer another offset (by half the
  // spacing, so that it does not go back and forth) and clearly away from the present one for the
  // frames' own scatter (three times the standard error of the mean: an error either way, frame by frame,
  // averages out and must not move it).
  const std::size_t nOff = p_.offsets_px.size();
  std::size_t nearest = midOffset_;
  for (std::size_t i = 0; i < nOff; ++i)
    if (std::fabs(p_.offsets_px[i] - centrePx_) < std::fabs(p_.offsets_px[nearest] - centrePx_)) nearest = i;
  if (nearest == midOffset_) return;
  const double here = std::fabs(p_.offsets_px[midOffset_] - centrePx_),
               there = std::fabs(p_.offsets_px[nearest] - centrePx_);
  const double spacing = std::fabs(p_.offsets_px[nearest] - p_.offsets_px[midOffset_]);
  const double meanSe = std::sqrt(spreadPx2_ * rate / (2.0 - rate));  // (the mean's, exponential weights)
  if (here - there > 0.5 * spacing && here > 3.0 * meanSe) midOffset_ = nearest;
}

}  // namespace natlm::heading::reference
