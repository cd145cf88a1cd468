// Registration of the calibration views by their overlaps (view_alignment.hpp).
#include "natlm/ring/view_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <utility>

#include <opencv2/core.hpp>

#include "natlm/core/angles.hpp"
#include "natlm/core/config.hpp"
#include "view_overlaps.hpp"

namespace natlm::ring {
using detail::OverlapMeans;
using detail::Profile;
using detail::sz;

AlignParams loadAlignParams(const Config& c) {
  AlignParams p;
  if (!c.has("align")) return p;
  const Config a = c.section("align");
  p.enabled = a.boolean("enabled");
  p.max_correction_deg = a.number("max_correction_deg", 0.1, 30.0);
  p.step_deg = a.number("step_deg", 0.01, 1.0);
  p.min_overlap_deg = a.number("min_overlap_deg", 0.5, 90.0);
  p.min_score = a.number("min_score", 0.0, 1.0);
  p.measure_sigma_deg = a.number("measure_sigma_deg", 0.01, 10.0);
  p.prior_sigma_deg = a.number("prior_sigma_deg", 0.01, 90.0);
  p.min_contrast = a.number("min_contrast", 0.0, 255.0);
  if (a.has("photometric")) {  // optional (configs before it have none): on
    p.photometric = a.boolean("photometric");
    p.gain_prior = a.number("gain_prior", 0.001, 5.0);
    p.offset_prior = a.number("offset_prior", 0.01, 255.0);
  }
  if (a.has("vertical")) {  // optional (configs before it have none): on
    p.vertical = a.boolean("vertical");
    p.max_vertical_px = a.number("max_vertical_px", 0.5, 40.0);
    p.vertical_min_score = a.number("vertical_min_score", 0.0, 1.0);
    p.vertical_sigma_px = a.number("vertical_sigma_px", 0.01, 20.0);
    p.vertical_prior_px = a.number("vertical_prior_px", 0.01, 100.0);
  }
  a.rejectUnknownKeys();
  return p;
}

namespace {
// The views' horizons (AlignParams::vertical): every used pair's vertical shift at its corrected turn,
// searched in steps of a quarter of a band row and refined by a parabola, then least squares with a
// prior pulling each towards 0 (the views' mean fixes the ring's horizon), reweighted like the turns.
void alignVertically(const std::vector<CalibrationView>& views, const std::vector<Profile>& prof,
                     const AlignParams& p, int minCount, AlignReport& rep) {
  const HorizonScan& s0 = *views.front().scan;
  const double spacing =
      (static_cast<double>(s0.row_offset_px.back()) - s0.row_offset_px.front()) / (s0.rows - 1);
  if (!(spacing > 0.0)) return;
  const double stepRows = 0.25;
  const int reach = static_cast<int>(std::lround(p.max_vertical_px / spacing / stepRows));
  std::vector<int> ia, ib;
  std::vector<double> dv;
  for (auto& m : rep.pairs) {
    if (!m.used) continue;
    const double delta = wrap180(views[sz(m.b)].heading_deg - views[sz(m.a)].heading_deg);
    const double turn = delta + rep.correction_deg[sz(m.b)] - rep.correction_deg[sz(m.a)];
    std::vector<double> sc(sz(2 * reach + 1), -2.0);
    double best = -2.0;
    int bestI = 0;
    for (int i = -reach; i <= reach; ++i) {
      sc[sz(i + reach)] = detail::verticalScore(prof[sz(m.a)], prof[sz(m.b)], turn, p.step_deg, i * stepRows,
                                                p.min_contrast, minCount);
      if (sc[sz(i + reach)] > best) {
        best = sc[sz(i + reach)];
        bestI = i;
      }
    }
    double t = bestI;
    if (bestI > -reach && bestI < reach) {
      const double l = sc[sz(bestI + reach - 1)], c = sc[sz(bestI + reach)], r = sc[sz(bestI + reach + 1)];
      const double den = l - 2 * c + r;
      if (den < 0 && l > -1.5 && r > -1.5) t += std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
    }
    m.vertical_px = t * stepRows * spacing;
    m.vertical_score = best;
    // A peak, not a plateau: a band without vertical structure (the same colours on every row) fits
    // every shift alike and says nothing. Two rows either side must score clearly lower.
    const int side = static_cast<int>(std::lround(2.0 / stepRows));
    const double l2 = bestI - side >= -reach ? sc[sz(bestI - side + reach)] : -2.0,
                 r2 = bestI + side <= reach ? sc[sz(bestI + side + reach)] : -2.0;
    const bool peak = best - std::max(l2, r2) >= 0.02;
    m.vertical_used = peak && best >= p.vertical_min_score && bestI > -reach && bestI < reach;
    if (!m.vertical_used) continue;
    ib.push_back(m.b);
    ia.push_back(m.a);
    dv.push_back(m.vertical_px);
  }
  if (dv.empty()) return;
  const int n = static_cast<int>(views.size());
  const double w0 = 1.0 / (p.vertical_sigma_px * p.vertical_sigma_px);
  std::vector<double> w(dv.size(), w0), h(sz(n), 0.0);
  for (int it = 0; it < 3; ++it) {  // (Huber at two sigmas)
    if (it > 0)
      for (std::size_t k = 0; k < dv.size(); ++k)
        w[k] = w0 * std::min(1.0, 2.0 * p.vertical_sigma_px /
                                      std::max(std::fabs(h[sz(ib[k])] - h[sz(ia[k])] - dv[k]), 1e-9));
    h = detail::solvePairs(n, ib, ia, dv, w, p.vertical_prior_px);
  }
  rep.horizon_px = h;
}
}  // namespace

AlignReport alignViews(const std::vector<CalibrationView>& views, const AlignParams& p) {
  if (!(p.step_deg > 0.0) || !(p.max_correction_deg > 0.0) || !(p.measure_sigma_deg > 0.0) ||
      !(p.prior_sigma_deg > 0.0))
    throw std::invalid_argument("align: step, max_correction, measure_sigma and prior_sigma must be > 0");
  const int n = static_cast<int>(views.size());
  for (const auto& v : views)
    if (!v.scan || v.scan->rows != views.front().scan->rows || !std::isfinite(v.heading_deg))
      throw std::invalid_argument(
          "align: every view needs a scan with the same band rows and a finite heading");
  AlignReport rep;
  rep.correction_deg.assign(sz(n), 0.0);
  rep.y_gain.assign(sz(n), 1.0);
  rep.u_offset.assign(sz(n), 0.0);
  rep.v_offset.assign(sz(n), 0.0);
  rep.horizon_px.assign(sz(n), 0.0);
  if (!p.enabled || n < 2) return rep;
  std::vector<Profile> prof;
  prof.reserve(sz(n));
  for (const auto& v : views) prof.push_back(detail::resample(*v.scan, p.step_deg));
  const int minCount = std::max(3, static_cast<int>(p.min_overlap_deg / p.step_deg));
  const int reach = static_cast<int>(std::lround(p.max_correction_deg / p.step_deg));
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      const Profile &pa = prof[sz(a)], &pb = prof[sz(b)];
      if (pa.count < 2 || pb.count < 2) continue;
      const double delta = wrap180(views[sz(b)].heading_deg - views[sz(a)].heading_deg);
      // Overlap at the recorded headings: a's span against b's span moved by delta.
      const double aLo = pa.b0, aHi = pa.b0 + (pa.count - 1) * p.step_deg;
      const double bLo = pb.b0 + delta, bHi = pb.b0 + (pb.count - 1) * p.step_deg + delta;
      const double overlap = std::min(aHi, bHi) - std::max(aLo, bLo);
      if (overlap < p.min_overlap_deg) continue;
      // Coarse to fine: every `stride`-th turn first, then every turn around the three best.
      const int stride = std::max(1, static_cast<int>(std::lround(0.25 / p.step_deg)));
      std::vector<double> sc(sz(2 * reach + 1), -3.0);  // -3: not evaluated
      auto eval = [&](int i) {
        double& v = sc[sz(i + reach)];
        if (v < -2.5)
          v = detail::overlapScore(pa, pb, delta + i * p.step_deg, p.step_deg, p.min_contrast, minCount);
        return v;
      };
      std::vector<std::pair<double, int>> coarse;
      for (int i = -reach; i <= reach; i += stride) coarse.emplace_back(eval(i), i);
      std::partial_sort(coarse.begin(), coarse.begin() + std::min<std::ptrdiff_t>(3, std::ssize(coarse)),
                        coarse.end(), std::greater<>());
      for (std::size_t q = 0; q < std::min<std::size_t>(3, coarse.size()); ++q)
        for (int i = std::max(-reach, coarse[q].second - stride);
             i <= std::min(reach, coarse[q].second + stride); ++i)
          (void)eval(i);
      double best = -3.0;
      int bestI = 0;
      for (int i = -reach; i <= reach; ++i)
        if (sc[sz(i + reach)] > best) {
          best = sc[sz(i + reach)];
          bestI = i;
        }
      if (best < -1.0) continue;  // no channel with contrast in the overlap
      PairMeasurement m;
      m.a = a;
      m.b = b;
      m.score = best;
      m.overlap_deg = overlap;
      double t = bestI;
      if (bestI > -reach && bestI < reach) {  // parabola through the peak and its neighbours
        const double l = sc[sz(bestI + reach - 1)], c = sc[sz(bestI + reach)], r = sc[sz(bestI + reach + 1)];
        const double den = l - 2 * c + r;
        if (den < 0 && l > -1.5 && r > -1.5) t += std::clamp(0.5 * (l - r) / den, -0.5, 0.5);
      }
      m.turn_error_deg = t * p.step_deg;
      m.used = best >= p.min_score && bestI > -reach && bestI < reach;
      rep.pairs.push_back(m);
    }
  }
  // Least squares with a prior, reweighted twice so one wrong pair cannot drag the ring (Huber, 1 deg):
  // c_b - c_a = measured turn error for every used pair.
  std::vector<int> tb, ta;
  std::vector<double> turn;
  for (const auto& m : rep.pairs)
    if (m.used) {
      tb.push_back(m.b);
      ta.push_back(m.a);
      turn.push_back(m.turn_error_deg);
    }
  const double w0 = 1.0 / (p.measure_sigma_deg * p.measure_sigma_deg);
  std::vector<double> w(turn.size(), w0), c(sz(n), 0.0);
  for (int it = 0; it < 3; ++it) {
    if (it > 0)
      for (std::size_t k = 0; k < turn.size(); ++k)
        w[k] = w0 * std::min(1.0, 1.0 / std::max(std::fabs(c[sz(tb[k])] - c[sz(ta[k])] - turn[k]), 1e-9));
    c = detail::solvePairs(n, tb, ta, turn, w, p.prior_sigma_deg);
  }
  double ss = 0;
  for (std::size_t k = 0; k < turn.size(); ++k) {
    const double r = c[sz(tb[k])] - c[sz(ta[k])] - turn[k];
    ss += r * r;
  }
  rep.rms_residual_deg = turn.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(turn.size()));
  rep.correction_deg = c;
  if (p.vertical && views.front().scan->rows > 1) alignVertically(views, prof, p, minCount, rep);
  const HorizonScan& s0 = *views.front().scan;  // (the views' horizons in band rows)
  const double rowSpacing =
      s0.rows > 1 ? (static_cast<double>(s0.row_offset_px.back()) - s0.row_offset_px.front()) / (s0.rows - 1)
                  : 1.0;
  if (p.photometric) {
    // Mean colours of every overlap at the corrected turn: log Y ratios give the exposure, U and V
    // differences the white balance, each view relative to the others.
    std::vector<int> ia, ib;
    std::vector<double> dy, du, dv;
    for (const auto& m : rep.pairs) {
      const double delta = wrap180(views[sz(m.b)].heading_deg - views[sz(m.a)].heading_deg);
      const OverlapMeans o = overlapMeans(
          prof[sz(m.a)], prof[sz(m.b)], delta + rep.correction_deg[sz(m.b)] - rep.correction_deg[sz(m.a)],
          p.step_deg, (rep.horizon_px[sz(m.b)] - rep.horizon_px[sz(m.a)]) / rowSpacing);
      if (o.n < minCount * prof[sz(m.a)].rows || o.a[0] < 8.0 || o.b[0] < 8.0) continue;
      ia.push_back(m.a);
      ib.push_back(m.b);
      dy.push_back(std::log(o.a[0] / o.b[0]));
      du.push_back(o.a[1] - o.b[1]);
      dv.push_back(o.a[2] - o.b[2]);
    }
    if (!dy.empty()) {
      // sd 0.02 of a log ratio, 1 grey level of an offset per overlap
      const auto ly = detail::solvePairs(n, ia, ib, dy, std::vector<double>(dy.size(), 1.0 / (0.02 * 0.02)),
                                         p.gain_prior);
      const auto ou = detail::solvePairs(n, ia, ib, du, std::vector<double>(du.size(), 1.0), p.offset_prior);
      const auto ov = detail::solvePairs(n, ia, ib, dv, std::vector<double>(dv.size(), 1.0), p.offset_prior);
      for (int i = 0; i < n; ++i) {
        rep.y_gain[sz(i)] = std::exp(ly[sz(i)]);
        rep.u_offset[sz(i)] = ou[sz(i)];
        rep.v_offset[sz(i)] = ov[sz(i)];
      }
    }
  }
  return rep;
}

void applyAlignment(const AlignReport& r, std::vector<CalibrationView>& views) {
  if (r.correction_deg.size() != views.size() || r.y_gain.size() != views.size() ||
      r.u_offset.size() != views.size() || r.v_offset.size() != views.size())
    throw std::invalid_argument("applyAlignment: the report is for another number of views");
  for (std::size_t i = 0; i < views.size(); ++i) {
    views[i].heading_deg += r.correction_deg[i];
    views[i].y_gain = r.y_gain[i];
    views[i].u_offset = r.u_offset[i];
    views[i].v_offset = r.v_offset[i];
    if (i < r.horizon_px.size()) views[i].horizon_px = r.horizon_px[i];
  }
}

std::string describe(const AlignReport& r) {
  std::string out;
  char buf[160];
  int used = 0;
  for (const auto& m : r.pairs) used += m.used;
  std::snprintf(buf, sizeof buf, "align: %d of %zu overlapping pairs measured, rms residual %.2f deg\n", used,
                r.pairs.size(), r.rms_residual_deg);
  out += buf;
  // Every pair for the report's nine frames; with many frames only the pairs left out.
  const bool all = r.pairs.size() <= 16;
  for (const auto& m : r.pairs) {
    if (!all && m.used) continue;
    std::snprintf(buf, sizeof buf, "  views %d-%d: turn error %+.2f deg, score %.2f, overlap %.1f deg%s\n",
                  m.a, m.b, m.turn_error_deg, m.score, m.overlap_deg, m.used ? "" : " (not used)");
    out += buf;
  }
  for (std::size_t i = 0; i < r.correction_deg.size(); ++i) {
    std::snprintf(buf, sizeof buf,
                  "  view %zu: heading %+.2f deg, Y gain %.3f, U %+.1f, V %+.1f, horizon %+.1f px\n", i,
                  r.correction_deg[i], r.y_gain[i], r.u_offset[i], r.v_offset[i],
                  i < r.horizon_px.size() ? r.horizon_px[i] : 0.0);
    out += buf;
  }
  return out;
}

std::vector<int> unmatchedViews(const AlignReport& r) {
  int views = static_cast<int>(r.correction_deg.size());
  for (const auto& m : r.pairs) views = std::max({views, m.a + 1, m.b + 1});
  std::vector<int> pairs(static_cast<std::size_t>(views), 0), used(pairs.size(), 0), out;
  for (const auto& m : r.pairs)
    for (int v : {m.a, m.b}) {
      ++pairs[static_cast<std::size_t>(v)];
      used[static_cast<std::size_t>(v)] += m.used ? 1 : 0;
    }
  for (int v = 0; v < views; ++v)
    if (pairs[static_cast<std::size_t>(v)] > 0 && used[static_cast<std::size_t>(v)] == 0) out.push_back(v);
  return out;
}

}  // namespace natlm::ring
