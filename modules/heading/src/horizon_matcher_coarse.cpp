// The default estimator's coarse-to-fine search (Params::coarse_peaks): a coarse pass over every
// shift, the full model near its best peaks for their best magnifications, the coarse score fitted
// to the full model's elsewhere. See horizon_matcher.hpp and docs/heading.md ("Coarse to fine").
#include <algorithm>
#include <cmath>
#include <limits>

#include "natlm/heading/horizon_matcher.hpp"

namespace natlm::heading {
namespace {
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }
}  // namespace

void HorizonMatcher::prepareCoarse(const ring::Ring& ring) {
  const std::size_t groups = hyps_.size() / p_.offsets_px.size();
  groupOn_.assign(groups, 1);
  inWindow_.assign(sz(n_), 1);
  coarse_.reset();
  if (p_.coarse_peaks <= 0) return;
  Params c = p_;  // the same template, colours and terms; its own shifts, one rigid part, one offset
  c.work_bins = std::clamp(static_cast<int>(std::lround(360.0 / p_.coarse_step_deg)), 36, p_.work_bins);
  c.parts = 1;
  c.coarse_peaks = 0;
  c.adaptive_offsets = false;
  c.prescreen_keep = 0;
  c.horizon_track_rate = 0.0;
  c.gap_quantile = 0.0;
  c.calibration_temperature.clear();
  c.calibration_floor.clear();
  coarse_ = std::make_unique<HorizonMatcher>(c);
  coarse_->useBandOf(shared_ != nullptr ? shared_ : this);  // (score() integrates the band first)
  coarse_->allSpans_ = true;
  coarse_->prepare(ring);
  coarse_->coarseScore_.assign(groups * sz(coarse_->n_), 0.0f);
  coarseAll_.assign(sz(coarse_->n_), 0.0f);
  coarseOn_.assign(sz(coarse_->n_), 0.0f);
  peaks_.reserve(sz(p_.coarse_peaks));
}

bool HorizonMatcher::coarsePass(const HorizonScan& scan, std::size_t offset) {
  buildColumnBoxes(scan);
  const std::size_t nOff = p_.offsets_px.size(), groups = hyps_.size() / nOff;
  bool any = false;
  for (std::size_t g = 0; g < groups; ++g) {
    scoreHypothesis(scan, hyps_[g * nOff + offset], 0, p_.ring_rows_px.size());
    any |= terms_ > 0;
    std::copy(scoreF_.begin(), scoreF_.begin() + n_,
              coarseScore_.begin() + static_cast<std::ptrdiff_t>(g * sz(n_)));
  }
  return any;
}

void HorizonMatcher::selectFine() {
  const int nc = coarse_->n_;
  const std::size_t groups = groupOn_.size();
  const float* cs = coarse_->coarseScore_.data();
  for (int k = 0; k < nc; ++k) {
    float m = cs[k];
    for (std::size_t g = 1; g < groups; ++g) m = std::max(m, cs[g * sz(nc) + sz(k)]);
    coarseAll_[sz(k)] = m;
  }
  // The best local maxima, at least coarse_separation_deg apart, best first.
  const int sep = static_cast<int>(std::ceil(p_.coarse_separation_deg * nc / 360.0));
  peaks_.clear();
  for (int pk = 0; pk < p_.coarse_peaks; ++pk) {
    int best = -1;
    for (int k = 0; k < nc; ++k) {
      const float v = coarseAll_[sz(k)];
      if (v < coarseAll_[sz((k + nc - 1) % nc)] || v < coarseAll_[sz((k + 1) % nc)]) continue;
      bool near = false;
      for (const int q : peaks_) {
        const int d = std::abs(k - q);
        near |= std::min(d, nc - d) < sep;
      }
      if (!near && (best < 0 || v > coarseAll_[sz(best)])) best = k;
    }
    if (best < 0) break;
    peaks_.push_back(best);
  }
  std::fill(groupOn_.begin(), groupOn_.end(), 0);
  std::fill(inWindow_.begin(), inWindow_.end(), 0);
  const double ratio = static_cast<double>(n_) / nc;
  for (const int k : peaks_) {
    // The peak's best magnifications there (groups already on for an earlier peak count too).
    std::uint32_t picked = 0;  // (groups of this peak; at most 32 are ranked)
    for (int pick = 0; pick < p_.coarse_scales; ++pick) {
      std::size_t top = groups;
      for (std::size_t g = 0; g < groups && g < 32; ++g)
        if (!(picked >> g & 1u) && (top == groups || cs[g * sz(nc) + sz(k)] > cs[top * sz(nc) + sz(k)]))
          top = g;
      if (top == groups) break;
      picked |= 1u << top;
      groupOn_[top] = 1;
    }
    // Its window of work bins.
    const int centre = static_cast<int>(std::lround(k * ratio));
    for (int d = -p_.fine_reach_bins; d <= p_.fine_reach_bins; ++d)
      inWindow_[sz(((centre + d) % n_ + n_) % n_)] = 1;
  }
  for (int k = 0; k < nc; ++k) {
    float m = -std::numeric_limits<float>::infinity();
    for (std::size_t g = 0; g < groups; ++g)
      if (groupOn_[g]) m = std::max(m, cs[g * sz(nc) + sz(k)]);
    coarseOn_[sz(k)] = m;
  }
}

void HorizonMatcher::fillFromCoarse() {
  // best_ holds the full model's best over the magnifications evaluated, at every shift. Fitted on
  // them: the coarse scores of the same magnifications (interpolated to the work bins), s = a + b
  // coarse; a heading outside the windows then scores at least the fit of the coarse pass's best
  // over all magnifications there (a mode the fine pass did not look at keeps a score of its size).
  const int nc = coarse_->n_;
  const double step = static_cast<double>(nc) / n_;
  auto at = [&](const std::vector<float>& c, int i) {
    const double pos = i * step;
    const int k = static_cast<int>(pos);
    const double f = pos - k;
    return (1.0 - f) * c[sz(k % nc)] + f * c[sz((k + 1) % nc)];
  };
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int c = 0; c < n_; ++c) {
    const double x = at(coarseOn_, c), y = best_[sz(c)];
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  const double mx = sx / n_, my = sy / n_, vx = sxx / n_ - mx * mx, cxy = sxy / n_ - mx * my;
  const double b = vx > 1e-9 ? std::clamp(cxy / vx, 0.1, 10.0) : 1.0, a = my - b * mx;
  for (int c = 0; c < n_; ++c)
    if (!inWindow_[sz(c)]) best_[sz(c)] = std::max(best_[sz(c)], a + b * at(coarseAll_, c));
}

}  // namespace natlm::heading
