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

namespace natlm::ring {
namespace {

inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// One view resampled onto an even grid of bearings (its own frame, degrees from the optical axis):
// sample m of row r at bearing b0 + m * step, channels Y, U, V; valid where both neighbouring
// columns were.
struct Profile {
  double b0 = 0.0;
  int count = 0, rows = 0;
  std::vector<float> ch[3];
  std::vector<std::uint8_t> valid;
  [[nodiscard]] std::size_t at(int r, int m) const { return sz(r) * sz(count) + sz(m); }
};

Profile resample(const HorizonScan& s, double step) {
  Profile p;
  if (s.cols < 2) return p;
  const double lo = std::min(s.bearing_deg.front(), s.bearing_deg.back());
  const double hi = std::max(s.bearing_deg.front(), s.bearing_deg.back());
  p.b0 = lo;
  p.count = static_cast<int>(std::floor((hi - lo) / step)) + 1;
  p.rows = s.rows;
  for (auto& c : p.ch) c.assign(sz(p.rows) * sz(p.count), 0.0f);
  p.valid.assign(sz(p.rows) * sz(p.count), 0);
  // Profile rows keep one elevation: a row at offset o from the horizon at the optical axis lies at
  // o / cos(bearing) towards the image's sides (unless the sampler already kept the elevation), and
  // the two frames of a pair see their overlap at different bearings from their axes.
  const double row0 = s.row_offset_px.front();
  const double sp = s.rows > 1 ? (s.row_offset_px.back() - row0) / (s.rows - 1) : 1.0;
  // Bearings decrease with the column: walk the columns from the right (lowest bearing).
  int c = s.cols - 1;
  for (int m = 0; m < p.count; ++m) {
    const double b = lo + m * step;
    while (c > 1 && s.bearing_deg[sz(c - 1)] <= b) --c;
    const double b1 = s.bearing_deg[sz(c)], b0 = s.bearing_deg[sz(c - 1)];  // b1 <= b <= b0
    const double f = b0 > b1 ? std::clamp((b - b1) / (b0 - b1), 0.0, 1.0) : 0.0;
    const double k = s.constant_elevation ? 1.0 : 1.0 / std::cos(b * kRadPerDeg);
    for (int r = 0; r < s.rows; ++r) {
      const double q = s.rows > 1 ? (k * s.row_offset_px[sz(r)] - row0) / sp : 0.0;
      if (q < -1e-9 || q > s.rows - 1 + 1e-9) continue;  // this elevation leaves the band here
      const int ra = std::min(static_cast<int>(std::floor(q + 1e-9)), s.rows - 1),
                rb = std::min(ra + 1, s.rows - 1);
      const double g = std::clamp(q - ra, 0.0, 1.0);
      const std::size_t a1 = s.at(ra, c), a0 = s.at(ra, c - 1), c1 = s.at(rb, c), c0 = s.at(rb, c - 1);
      if (!s.valid[a1] || !s.valid[a0] || !s.valid[c1] || !s.valid[c0]) continue;
      const std::size_t j = p.at(r, m);
      auto at = [&](const std::vector<float>& ch) {
        const double top = (1 - f) * ch[a1] + f * ch[a0], bottom = (1 - f) * ch[c1] + f * ch[c0];
        return static_cast<float>((1 - g) * top + g * bottom);
      };
      p.ch[0][j] = at(s.y);
      p.ch[1][j] = at(s.u);
      p.ch[2][j] = at(s.v);
      p.valid[j] = 1;
    }
  }
  return p;
}

// Where view b's samples fall under view a's at b-bearing = a-bearing - shift: a's sample m of a row
// sits between b's samples base + m and base + m + 1, at fraction f.
struct OverlapGrid {
  int base;
  double f;
  OverlapGrid(const Profile& a, const Profile& b, double shift, double step) {
    const double off = (a.b0 - shift - b.b0) / step;  // b index of a's sample 0
    base = static_cast<int>(std::floor(off));
    f = off - base;
  }
  // fn(ia, ib0, ib1) for every sample of row r valid in both views, in order along the row.
  template <class Fn>
  void row(const Profile& a, const Profile& b, int r, Fn&& fn) const {
    for (int m = std::max(0, -base); m < a.count; ++m) {
      const int k = base + m;
      if (k + 1 >= b.count) break;
      const std::size_t ia = a.at(r, m), ib0 = b.at(r, k), ib1 = b.at(r, k + 1);
      if (a.valid[ia] && b.valid[ib0] && b.valid[ib1]) fn(ia, ib0, ib1);
    }
  }
};

// Normalised correlation, pooled over the channels with contrast, of view a's samples against view b's
// at b-bearing = a-bearing - shift (linear interpolation in b). Every row is centred on its own mean
// over the overlap, so only what changes along the horizon counts: a blank wall above a floor has
// strong vertical structure but says nothing about the turn. -2 when nothing overlaps or nothing has
// contrast.
double overlapScore(const Profile& a, const Profile& b, double shift, double step, double minStd,
                    int minCount) {
  const OverlapGrid g(a, b, shift, step);
  // Pooled over the channels with contrast: a channel counts by its variance along the horizon, so
  // a nearly flat chroma channel's noise cannot outvote the luma's edges.
  double tab = 0.0, taa = 0.0, tbb = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    const std::vector<float>& ca = a.ch[ch];
    const std::vector<float>& cb = b.ch[ch];
    double n = 0, cab = 0, caa = 0, cbb = 0;
    for (int r = 0; r < a.rows; ++r) {
      double nr = 0, sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
      g.row(a, b, r, [&](std::size_t ia, std::size_t ib0, std::size_t ib1) {
        const double x = ca[ia], y = (1 - g.f) * cb[ib0] + g.f * cb[ib1];
        nr += 1;
        sa += x;
        sb += y;
        saa += x * x;
        sbb += y * y;
        sab += x * y;
      });
      if (nr < 2) continue;
      n += nr;
      cab += sab - sa * sb / nr;
      caa += saa - sa * sa / nr;
      cbb += sbb - sb * sb / nr;
    }
    if (n < minCount * a.rows) return -2.0;
    if (caa < n * minStd * minStd || cbb < n * minStd * minStd) continue;
    tab += cab;
    taa += caa;
    tbb += cbb;
  }
  return taa > 0.0 && tbb > 0.0 ? tab / std::sqrt(taa * tbb) : -2.0;
}

// Mean Y, U, V of the overlap of views a and b at b-bearing = a-bearing - shift, every row; n = 0
// when they do not overlap.
struct OverlapMeans {
  double n = 0, a[3] = {0, 0, 0}, b[3] = {0, 0, 0};
};
OverlapMeans overlapMeans(const Profile& a, const Profile& b, double shift, double step) {
  OverlapMeans o;
  const OverlapGrid g(a, b, shift, step);
  for (int r = 0; r < a.rows; ++r)
    g.row(a, b, r, [&](std::size_t ia, std::size_t ib0, std::size_t ib1) {
      o.n += 1;
      for (int ch = 0; ch < 3; ++ch) {
        o.a[ch] += a.ch[ch][ia];
        o.b[ch] += (1 - g.f) * b.ch[ch][ib0] + g.f * b.ch[ch][ib1];
      }
    });
  if (o.n > 0)
    for (int ch = 0; ch < 3; ++ch) {
      o.a[ch] /= o.n;
      o.b[ch] /= o.n;
    }
  return o;
}

// Weighted least squares x_a - x_b = d over the pairs (weight w = 1 / sd^2 each), with a prior
// pulling every x towards 0.
std::vector<double> solvePairs(int n, const std::vector<int>& pa, const std::vector<int>& pb,
                               const std::vector<double>& d, const std::vector<double>& w,
                               double priorSigma) {
  cv::Mat A = cv::Mat::eye(n, n, CV_64F) / (priorSigma * priorSigma);
  cv::Mat rhs(n, 1, CV_64F, cv::Scalar(0)), x;
  for (std::size_t k = 0; k < d.size(); ++k) {
    A.at<double>(pa[k], pa[k]) += w[k];
    A.at<double>(pb[k], pb[k]) += w[k];
    A.at<double>(pa[k], pb[k]) -= w[k];
    A.at<double>(pb[k], pa[k]) -= w[k];
    rhs.at<double>(pa[k]) += w[k] * d[k];
    rhs.at<double>(pb[k]) -= w[k] * d[k];
  }
  cv::solve(A, rhs, x, cv::DECOMP_CHOLESKY);
  std::vector<double> out(sz(n));
  for (int i = 0; i < n; ++i) out[sz(i)] = x.at<double>(i);
  return out;
}

}  // namespace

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
  a.rejectUnknownKeys();
  return p;
}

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
  if (!p.enabled || n < 2) return rep;
  std::vector<Profile> prof;
  prof.reserve(sz(n));
  for (const auto& v : views) prof.push_back(resample(*v.scan, p.step_deg));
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
        if (v < -2.5) v = overlapScore(pa, pb, delta + i * p.step_deg, p.step_deg, p.min_contrast, minCount);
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
    c = solvePairs(n, tb, ta, turn, w, p.prior_sigma_deg);
  }
  double ss = 0;
  for (std::size_t k = 0; k < turn.size(); ++k) {
    const double r = c[sz(tb[k])] - c[sz(ta[k])] - turn[k];
    ss += r * r;
  }
  rep.rms_residual_deg = turn.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(turn.size()));
  rep.correction_deg = c;
  if (p.photometric) {
    // Mean colours of every overlap at the corrected turn: log Y ratios give the exposure, U and V
    // differences the white balance, each view relative to the others.
    std::vector<int> ia, ib;
    std::vector<double> dy, du, dv;
    for (const auto& m : rep.pairs) {
      const double delta = wrap180(views[sz(m.b)].heading_deg - views[sz(m.a)].heading_deg);
      const OverlapMeans o =
          overlapMeans(prof[sz(m.a)], prof[sz(m.b)],
                       delta + rep.correction_deg[sz(m.b)] - rep.correction_deg[sz(m.a)], p.step_deg);
      if (o.n < minCount * prof[sz(m.a)].rows || o.a[0] < 8.0 || o.b[0] < 8.0) continue;
      ia.push_back(m.a);
      ib.push_back(m.b);
      dy.push_back(std::log(o.a[0] / o.b[0]));
      du.push_back(o.a[1] - o.b[1]);
      dv.push_back(o.a[2] - o.b[2]);
    }
    if (!dy.empty()) {
      // sd 0.02 of a log ratio, 1 grey level of an offset per overlap
      const auto ly =
          solvePairs(n, ia, ib, dy, std::vector<double>(dy.size(), 1.0 / (0.02 * 0.02)), p.gain_prior);
      const auto ou = solvePairs(n, ia, ib, du, std::vector<double>(du.size(), 1.0), p.offset_prior);
      const auto ov = solvePairs(n, ia, ib, dv, std::vector<double>(dv.size(), 1.0), p.offset_prior);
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
    std::snprintf(buf, sizeof buf, "  view %zu: heading %+.2f deg, Y gain %.3f, U %+.1f, V %+.1f\n", i,
                  r.correction_deg[i], r.y_gain[i], r.u_offset[i], r.v_offset[i]);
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
