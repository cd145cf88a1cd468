// The default estimator's per-ring tables: the ring windows' statistics per window span (1 / std,
// the parts' mean term, ln 1 / std, the mean colours) and the warps' bearings and column weights.
// They depend on the ring and the warp only, so a frame reads them instead of computing them: on
// real frames the samples move with every pitch and the visible spans change from frame to frame.
// See horizon_matcher.hpp and docs/heading.md ("Speed").
#include <algorithm>
#include <cmath>

#include "natlm/core/angles.hpp"
#include "natlm/heading/fast_math.hpp"
#include "natlm/heading/horizon_matcher.hpp"

namespace natlm::heading {
namespace {
constexpr int kY = 0, kU = 1, kV = 2;
constexpr float kChromaFloorY = 16.0f;  // the brightness below which chroma is not scaled up further
constexpr int kSharedBandSpans = 8;     // spans tabulated at a time by a matcher reading another's band
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// inv[c] = 1 / sqrt(max(var, min_var)) of the ring window [c, c + span) for c < n, from the prefix
// sums s1 (of r) and s2 (of r^2), and, when mi is not null, mi[c] = inv[c] * (window mean - zero)
// (the parts' mean term). An AVX2 clone (four doubles per instruction; the same operations, so the
// same values).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void windowInverseStds(const double* s1, const double* s2, int span, int n, double min_var, float* inv, float* mi,
                       double zero) {
  for (int c = 0; c < n; ++c) {
    const double m = (s1[c + span] - s1[c]) / span;
    const double rv = std::max((s2[c + span] - s2[c]) / span - m * m, min_var);
    inv[c] = static_cast<float>(1.0 / std::sqrt(rv));
    if (mi != nullptr) mi[c] = inv[c] * static_cast<float>(m - zero);
  }
}

// The means of the ring windows [c, c + span) for c < n from the prefix sums sy, su, sv: ln Y (Y at
// least 1) and the chroma relative to the brightness, 128 (U - 128) / Y and 128 (V - 128) / Y (Y at
// least kChromaFloorY), which an exposure change leaves alone.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void windowMeans(const double* sy, const double* su, const double* sv, int span, int n, float* lnY, float* u,
                 float* v) {
  const double inv = 1.0 / span;
  for (int c = 0; c < n; ++c) {
    const float y = static_cast<float>((sy[c + span] - sy[c]) * inv);
    const float k = 128.0f / std::max(y, kChromaFloorY);
    lnY[c] = fastLn(std::max(y, 1.0f));
    u[c] = (static_cast<float>((su[c + span] - su[c]) * inv) - 128.0f) * k;
    v[c] = (static_cast<float>((sv[c + span] - sv[c]) * inv) - 128.0f) * k;
  }
}

// out[c] = ln(inv[c]) for c < n.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void lnOf(const float* inv, int n, float* out) {
  for (int c = 0; c < n; ++c) out[c] = fastLn(inv[c]);
}
}  // namespace

void HorizonMatcher::prepareTables() {
  // A window starts at pad_ + jmin + b0 (jmin >= -n_ / 4, b0 >= 0) and at most a line's length past
  // pad_ + jmax (jmax <= n_ / 4); the kernels read roundUpToShiftBlock(n_) shifts from there.
  tableBase_ = pad_ - n_ / 4;
  tableLen_ = n_ + 4 + roundUpToShiftBlock(n_);
  tableChannel_.assign(ring_.size(), -1);
  tableChannels_ = 0;
  for (std::size_t ch = 0; ch < ring_.size(); ++ch)
    if (p_.channel_weight[ch % kChannels] > 0.0) tableChannel_[ch] = tableChannels_++;
  const std::size_t rows = p_.ring_rows_px.size(), len = sz(tableLen_);
  const bool means = p_.mean_weight > 0.0 || p_.contrast_weight > 0.0;
  // Every span a line can have, except in a matcher that reads another's band (one of many positions,
  // PositionMatcher): a few, the least recently used replaced.
  const std::size_t spans = maxLen_ + 1;
  tables_.assign(shared_ == nullptr || allSpans_ ? spans : std::min(spans, sz(kSharedBandSpans)),
                 SpanTable{});
  for (auto& t : tables_) {
    t.inv.assign(sz(tableChannels_) * len, 0.0f);
    if (p_.parts > 1) t.mi.assign(sz(tableChannels_) * len, 0.0f);
    if (p_.contrast_weight > 0.0) t.lnInv.assign(sz(tableChannels_) * len, 0.0f);
    for (auto* v : {&t.lnY, &t.u, &t.v}) v->assign(means ? rows * len : 0, 0.0f);
    t.done.assign(sz(tableChannels_) + rows, 0);
  }
  tableOfSpan_.assign(maxLen_ + 2, -1);
  tableClock_ = 0;
}

HorizonMatcher::SpanTable& HorizonMatcher::tableFor(int span) {
  int& slot = tableOfSpan_[sz(span)];
  if (slot < 0) {  // the least recently used table takes this span
    slot = 0;
    for (std::size_t i = 1; i < tables_.size(); ++i)
      if (tables_[i].used < tables_[sz(slot)].used) slot = static_cast<int>(i);
    SpanTable& t = tables_[sz(slot)];
    if (t.span >= 0) tableOfSpan_[sz(t.span)] = -1;
    t.span = span;
    std::fill(t.done.begin(), t.done.end(), 0);
  }
  SpanTable& t = tables_[sz(slot)];
  t.used = ++tableClock_;
  return t;
}

HorizonMatcher::WindowStats HorizonMatcher::windowStats(std::size_t ch, int first, int span, double minStd) {
  SpanTable& t = tableFor(span);
  const auto tc = sz(tableChannel_[ch]);
  const std::size_t base = tc * sz(tableLen_);
  if (!t.done[tc]) {  // every start of this span at once (the windows that fit in the padded ring)
    const Channel& ring = ring_[ch];
    const int total = static_cast<int>(ring.sum.size()) - 1;
    const int count = std::min(tableLen_, total - span - tableBase_ + 1);
    float* mi = t.mi.empty() ? nullptr : t.mi.data() + base;
    windowInverseStds(ring.sum.data() + tableBase_, ring.sum2.data() + tableBase_, span, count,
                      minStd * minStd, t.inv.data() + base, mi, p_.fixed_point ? 128.0 : 0.0);
    if (!t.lnInv.empty()) lnOf(t.inv.data() + base, count, t.lnInv.data() + base);
    t.done[tc] = 1;
  }
  const std::size_t at = base + sz(first - tableBase_);
  return {t.inv.data() + at, t.mi.empty() ? nullptr : t.mi.data() + at,
          t.lnInv.empty() ? nullptr : t.lnInv.data() + at};
}

HorizonMatcher::WindowMeans HorizonMatcher::windowMeansOf(std::size_t k, int first, int span) {
  SpanTable& t = tableFor(span);
  const std::size_t base = k * sz(tableLen_), flag = sz(tableChannels_) + k;
  if (!t.done[flag]) {
    const auto& y = ring_[k * kChannels + kY].sum;
    const int count = std::min(tableLen_, static_cast<int>(y.size()) - 1 - span - tableBase_ + 1);
    windowMeans(y.data() + tableBase_, ring_[k * kChannels + kU].sum.data() + tableBase_,
                ring_[k * kChannels + kV].sum.data() + tableBase_, span, count, t.lnY.data() + base,
                t.u.data() + base, t.v.data() + base);
    t.done[flag] = 1;
  }
  const std::size_t at = base + sz(first - tableBase_);
  return {t.lnY.data() + at, t.u.data() + at, t.v.data() + at};
}

void HorizonMatcher::prepareWarps() {
  // buildGeometry's bearings beta(d) and magnifications vscale(d) of each geometry (see there), for
  // every sample it can use.
  const bool circle = !p_.obliques_deg.empty();
  geoReach_ = circle ? std::min(n_ / 4, static_cast<int>(90.0 / step_)) : n_ / 4;
  const std::size_t offsets = p_.offsets_px.size();
  warps_.assign(hyps_.size() / offsets, WarpTable{});
  const double s2 = 2.0 * p_.centre_sigma_deg * p_.centre_sigma_deg;
  for (std::size_t gi = 0; gi < warps_.size(); ++gi) {
    const Hypothesis& h = hyps_[gi * offsets];
    const double L = 1.0 / h.scale, gam = (h.oblique_deg) * kRadPerDeg;
    const double vx = std::cos(gam), vy = std::sin(gam), px = 1.0 - L * vx, py = -L * vy;
    auto beta = [&](double d) {
      if (circle) {
        const double t = (d)*kRadPerDeg, qx = std::cos(t) - px, qy = std::sin(t) - py;
        return kDegPerRad * std::atan2(vx * qy - vy * qx, vx * qx + vy * qy);
      }
      const double b = h.scale * d;
      return b * (1.0 + h.skew * std::clamp(b / 30.0, -1.5, 1.5));
    };
    auto vscale = [&](double d) {
      if (!circle) return h.scale;
      const double t = (d)*kRadPerDeg;
      return 1.0 / std::hypot(std::cos(t) - px, std::sin(t) - py);
    };
    WarpTable& w = warps_[gi];
    w.edge.assign(sz(2 * geoReach_ + 2), 0.0);
    for (int m = -geoReach_; m <= geoReach_ + 1; ++m) w.edge[sz(m + geoReach_)] = beta((m - 0.5) * step_);
    w.w.assign(sz(2 * geoReach_ + 1), 0.0f);
    w.vs.assign(sz(2 * geoReach_ + 1), 1.0f);
    for (int j = -geoReach_; j <= geoReach_; ++j) {
      const double b = 0.5 * (w.edge[sz(j + geoReach_)] + w.edge[sz(j + 1 + geoReach_)]);
      w.w[sz(j + geoReach_)] = static_cast<float>(std::exp(-b * b / s2));
      w.vs[sz(j + geoReach_)] = static_cast<float>(vscale(j * step_));
    }
  }
}

}  // namespace natlm::heading
