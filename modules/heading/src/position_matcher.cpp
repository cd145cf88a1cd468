// The default estimator with a ring that knows distances: see position_matcher.hpp.
#include "natlm/heading/position_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "natlm/core/angles.hpp"

namespace natlm::heading {
namespace {
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }
}  // namespace

ring::Ring warpRing(const ring::Ring& r, double x_m, double y_m, double fallback_m,
                    std::vector<float>& centre_deg) {
  const int n = r.bins, rows = r.rows;
  const double res = r.resolution_deg;
  ring::Ring w;
  w.resolution_deg = res;
  w.bins = n;
  w.rows = rows;
  w.row_offset_px = r.row_offset_px;
  w.y.assign(sz(rows * n), 0.0f);
  w.u = w.y;
  w.v = w.y;
  w.weight.assign(sz(n), 0.0f);
  w.stability.assign(sz(n), 1.0f);
  centre_deg.assign(sz(n), 0.0f);
  // Every ring bin's surroundings point, seen from (x, y): bearing, distance, vertical magnification.
  std::vector<double> psi(sz(n)), dist(sz(n)), mag(sz(n));
  for (int k = 0; k < n; ++k) {
    const double th = k * res * kRadPerDeg;
    const double known = r.distance_m.empty() ? 0.0 : r.distance_m[sz(k)];
    const double d = known > 0.0 ? known : fallback_m;
    const double dx = d * std::cos(th) - x_m, dy = d * std::sin(th) - y_m;
    psi[sz(k)] = wrap360(std::atan2(dy, dx) * kDegPerRad);
    dist[sz(k)] = std::max(0.05, std::hypot(dx, dy));
    mag[sz(k)] = d / dist[sz(k)];
  }
  const double o0 = r.row_offset_px.front();
  const double sp = rows > 1 ? (static_cast<double>(r.row_offset_px.back()) - o0) / (rows - 1) : 1.0;
  std::vector<double> zbuf(sz(n), std::numeric_limits<double>::infinity());
  auto paint = [&](int k, double f, int b) {
    const int k2 = wrapIndex(k + 1, n);
    const double dd = (1.0 - f) * dist[sz(k)] + f * dist[sz(k2)];
    const auto bw = sz(wrapIndex(b, n));
    if (dd >= zbuf[bw]) return;  // a nearer surface already covers this bearing
    zbuf[bw] = dd;
    const double m = (1.0 - f) * mag[sz(k)] + f * mag[sz(k2)];
    centre_deg[bw] = static_cast<float>(wrap360((k + f) * res));
    w.weight[bw] = 1.0f;
    for (int row = 0; row < rows; ++row) {
      // The content at view offset o comes from ring offset o / m (nearer: taller).
      const double fr = std::clamp((r.row_offset_px[sz(row)] / m - o0) / sp, 0.0, rows - 1.0);
      const int r0 = std::min(static_cast<int>(fr), rows - 1), r1 = std::min(r0 + 1, rows - 1);
      const double g = fr - r0;
      auto at = [&](const std::vector<float>& c) {
        const double a = (1.0 - f) * c[r.at(r0, k)] + f * c[r.at(r0, k2)];
        const double b2 = (1.0 - f) * c[r.at(r1, k)] + f * c[r.at(r1, k2)];
        return static_cast<float>((1.0 - g) * a + g * b2);
      };
      const std::size_t i = w.at(row, static_cast<int>(bw));
      w.y[i] = at(r.y);
      w.u[i] = at(r.u);
      w.v[i] = at(r.v);
    }
  };
  for (int k = 0; k < n; ++k) {
    const double a = psi[sz(k)], delta = wrap180(psi[sz(wrapIndex(k + 1, n))] - a);
    if (std::fabs(delta) > 20.0) continue;  // a depth jump seen edge-on: nothing in between
    const double lo = std::min(a, a + delta), hi = std::max(a, a + delta);
    bool any = false;
    for (int b = static_cast<int>(std::ceil(lo / res)); b * res <= hi; ++b) {
      paint(k, delta != 0.0 ? std::clamp((b * res - a) / delta, 0.0, 1.0) : 0.0, b);
      any = true;
    }
    if (!any) paint(k, 0.0, static_cast<int>(std::lround(a / res)));
  }
  // Bearings nothing mapped to (none inside closed surroundings): the nearest painted neighbour.
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < n; ++k) {
      if (w.weight[sz(k)] > 0.0f) continue;
      const int src = wrapIndex(k - 1, n);
      if (w.weight[sz(src)] <= 0.0f) continue;
      for (int row = 0; row < rows; ++row) {
        w.y[w.at(row, k)] = w.y[w.at(row, src)];
        w.u[w.at(row, k)] = w.u[w.at(row, src)];
        w.v[w.at(row, k)] = w.v[w.at(row, src)];
      }
      centre_deg[sz(k)] = centre_deg[sz(src)];
      w.weight[sz(k)] = 0.5f;
    }
  return w;
}

PositionMatcher::PositionMatcher(const Params& p) : p_(p), plain_(p.plain) {
  if (!(p_.spacing_m >= 0.0) || !(p_.half_length_m >= 0.0) || !(p_.half_width_m >= 0.0))
    throw std::invalid_argument("positions: spacing_m, half_length_m and half_width_m must be >= 0");
  if (p_.spacing_m > 0.0 && p_.spacing_m < 0.2)
    throw std::invalid_argument("positions: spacing_m must be >= 0.2");
  HorizonMatcher check(p_.warped);  // validates the warped parameters now, not at prepare()
}

void PositionMatcher::prepare(const ring::Ring& ring) {
  at_.clear();
  positions_.clear();
  std::vector<float> known;
  for (float d : ring.distance_m)
    if (d > 0.0f) known.push_back(d);
  const double coverage = ring.bins > 0 ? static_cast<double>(known.size()) / ring.bins : 0.0;
  plain_.prepare(ring);
  if (p_.spacing_m <= 0.0 || coverage < p_.min_coverage) return;  // no distances: the plain matcher
  std::nth_element(known.begin(), known.begin() + static_cast<std::ptrdiff_t>(known.size() / 2), known.end());
  const double fallback = known[known.size() / 2];
  n_ = p_.warped.work_bins;
  const double step = 360.0 / n_;
  const int ix = static_cast<int>(std::floor(p_.half_length_m / p_.spacing_m + 1e-9));
  const int iy = static_cast<int>(std::floor(p_.half_width_m / p_.spacing_m + 1e-9));
  std::vector<float> centre;
  for (int i = -ix; i <= ix; ++i)
    for (int j = -iy; j <= iy; ++j) {
      const double x = i * p_.spacing_m, y = j * p_.spacing_m;
      // Inside the surroundings, with some clearance, in the direction of the position.
      const int k = wrapIndex(
          static_cast<int>(std::lround(wrap360(std::atan2(y, x) * kDegPerRad) / ring.resolution_deg)),
          ring.bins);
      const double d = ring.distance_m[sz(k)] > 0.0f ? ring.distance_m[sz(k)] : fallback;
      if (std::hypot(x, y) + p_.min_clearance_m > d) continue;
      const ring::Ring w = warpRing(ring, x, y, fallback, centre);
      Position pos;
      pos.matcher = std::make_unique<HorizonMatcher>(p_.warped);
      pos.matcher->useBandOf(&plain_);  // one integral image of the band per frame, not one per position
      pos.matcher->prepare(w);
      pos.centre_bin.resize(sz(n_));
      for (int b = 0; b < n_; ++b) {
        const int rb = wrapIndex(static_cast<int>(std::lround(b * step / ring.resolution_deg)), ring.bins);
        pos.centre_bin[sz(b)] = wrapIndex(static_cast<int>(std::lround(centre[sz(rb)] / step)), n_);
      }
      at_.push_back(std::move(pos));
      positions_.emplace_back(x, y);
    }
  best_.assign(sz(n_), 0.0);
  screened_.reserve(at_.size());
}

void PositionMatcher::setRowFocalPx(double focal_px) {
  plain_.setRowFocalPx(focal_px);
  for (auto& pos : at_) pos.matcher->setRowFocalPx(focal_px);
  p_.plain.row_focal_px = p_.warped.row_focal_px = focal_px;
}

void PositionMatcher::estimate(const HorizonScan& scan, HeadingLikelihood& out) {
  requireConsistentScan(scan, "default");
  if (at_.empty()) {
    plain_.estimate(scan, out);
    return;
  }
  out.p.resize(sz(p_.plain.bins));
  out.stamp_us = scan.stamp_us;
  constexpr double kUnset = -std::numeric_limits<double>::infinity();
  std::fill(best_.begin(), best_.end(), kUnset);
  bool informative = false;
  plain_.integrateBand(scan);
  // Optionally a cheap look at every position first (the horizon row only), then the full template
  // for the most promising ones.
  screened_.clear();
  const bool prune = p_.keep_positions > 0 && sz(p_.keep_positions) < at_.size();
  for (std::size_t i = 0; i < at_.size(); ++i)
    screened_.emplace_back(prune ? at_[i].matcher->screen(scan) : 0.0, i);
  if (prune) {
    std::partial_sort(screened_.begin(), screened_.begin() + p_.keep_positions, screened_.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    screened_.resize(sz(p_.keep_positions));
  }
  double top = -std::numeric_limits<double>::infinity(), horizonPx = 0.0;
  for (const auto& [screenScore, index] : screened_) {
    auto& pos = at_[index];
    if (!pos.matcher->score(scan)) continue;
    informative = true;
    if (pos.matcher->topScore() > top) {  // the horizon the best-fitting position found
      top = pos.matcher->topScore();
      horizonPx = pos.matcher->horizonOffsetPx();
    }
    const auto& s = pos.matcher->workScores();
    // Robot heading b at this position puts the optical axis on centre-heading centre_bin[b]; where
    // consecutive headings skip centre bins (the far side, seen compressed), interpolate.
    for (int b = 0; b < n_; ++b) {
      const int c0 = pos.centre_bin[sz(b)], c1 = pos.centre_bin[sz(wrapIndex(b + 1, n_))];
      const double s0 = s[sz(b)], s1 = s[sz(wrapIndex(b + 1, n_))];
      const int gap = wrapIndex(c1 - c0, n_);
      const int span = gap <= n_ / 8 ? gap : 0;
      for (int t = 0; t <= std::max(0, span - 1); ++t) {
        const double f = span > 0 ? static_cast<double>(t) / span : 0.0;
        double& dst = best_[sz(wrapIndex(c0 + t, n_))];
        dst = std::max(dst, (1.0 - f) * s0 + f * s1);
      }
    }
  }
  double lowest = std::numeric_limits<double>::infinity();
  for (double v : best_)
    if (v != kUnset) lowest = std::min(lowest, v);
  for (double& v : best_)
    if (v == kUnset) v = informative ? lowest : 0.0;
  if (!informative) std::fill(best_.begin(), best_.end(), 0.0);
  likelihoodFromScores(best_, informative, p_.warped.temperature, p_.warped.uniform_floor, out);
  out.horizon_offset_deg =
      informative ? static_cast<float>(kDegPerRad * std::atan(horizonPx / p_.warped.row_focal_px)) : 0.0f;
}

}  // namespace natlm::heading
