// The default heading estimator. See horizon_matcher.hpp and docs/heading.md.
#include "natlm/heading/horizon_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natlm/core/angles.hpp"

namespace natlm::heading {
namespace {
constexpr int kY = 0, kU = 1, kV = 2, kG = 3;
constexpr std::size_t kMaxCols = 1025;  // band columns reserved for (the sampler's max_cols + 1)
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// acc[c] = sum_j line[j] * ring[c + j] for c in [0, n): the hot loop. Shifts run innermost so it
// vectorises without reassociating a reduction; built for AVX2 and a baseline, chosen at run time.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2,fma", "default")))
#endif
void correlateKernel(const float* line, int span, const float* ring, int n, float* acc) {
  constexpr int kBlock = 32;  // shifts kept in registers while the line is swept
  // The last block runs past n: `acc` has kBlock spare entries and the ring is padded by a full turn.
  for (int c0 = 0; c0 < n; c0 += kBlock) {
    float a[kBlock] = {};
    for (int j = 0; j < span; ++j) {
      const float l = line[j];
      const float* r = ring + c0 + j;
      for (int t = 0; t < kBlock; ++t) a[t] += l * r[t];
    }
    for (int t = 0; t < kBlock; ++t) acc[c0 + t] = a[t];
  }
}

// score[c] += max(floor, k * acc[c] * inv[c]): the normalised correlation, clipped, summed up.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2,fma", "default")))
#endif
void accumulateScores(const float* acc, const float* inv, int n, float k, float floor, float* score) {
  for (int c = 0; c < n; ++c) score[c] += std::max(floor, k * acc[c] * inv[c]);
}
}  // namespace

HorizonMatcher::HorizonMatcher(const Params& p) : p_(p) {
  if (p_.bins < 8 || p_.bins > 3600) throw std::invalid_argument("bins must be in [8, 3600]");
  if (p_.work_bins < 36 || p_.work_bins > 3600)
    throw std::invalid_argument("work_bins must be in [36, 3600]");
  if (p_.scales.empty() || p_.ring_rows_px.empty() || p_.offsets_px.empty())
    throw std::invalid_argument("scales, ring_rows_px and offsets_px need at least one value each");
  for (double s : p_.scales)
    if (!(s > 0.1 && s < 10.0)) throw std::invalid_argument("scales must be in (0.1, 10)");
  for (double o : p_.obliques_deg)
    if (!(std::fabs(o) < 80.0)) throw std::invalid_argument("obliques_deg must be in (-80, 80)");
  if (!(p_.temperature > 0.0)) throw std::invalid_argument("temperature must be > 0");
}

void HorizonMatcher::prepare(const ring::Ring& ring) {
  n_ = p_.work_bins;
  step_ = 360.0 / n_;
  pad_ = n_;  // three turns of the ring: windows never need a modulo
  const int total = n_ + 2 * pad_;
  ring_.assign(p_.ring_rows_px.size() * kChannels, Channel{});
  for (std::size_t k = 0; k < p_.ring_rows_px.size(); ++k) {
    // Template row k: ring rows within band_half_px of its offset, box-averaged into output bins.
    std::vector<double> acc[3], w(sz(n_), 0.0);
    for (auto& a : acc) a.assign(sz(n_), 0.0);
    for (int r = 0; r < ring.rows; ++r) {
      if (std::fabs(ring.row_offset_px[sz(r)] - p_.ring_rows_px[k]) > p_.band_half_px + 1e-6) continue;
      for (int b = 0; b < ring.bins; ++b) {
        const int o = wrapIndex(static_cast<int>(std::lround(b * ring.resolution_deg / step_)), n_);
        const std::size_t j = ring.at(r, b);
        acc[0][sz(o)] += ring.y[j];
        acc[1][sz(o)] += ring.u[j];
        acc[2][sz(o)] += ring.v[j];
        w[sz(o)] += 1.0;
      }
    }
    for (int c = 0; c < kChannels; ++c) ring_[k * kChannels + sz(c)].r.assign(sz(total), 0.0f);
    for (int i = 0; i < total; ++i) {
      const auto b = sz(wrapIndex(i - pad_, n_));
      for (int c = 0; c < 3; ++c)
        ring_[k * kChannels + sz(c)].r[sz(i)] = w[b] > 0 ? static_cast<float>(acc[c][b] / w[b]) : 0.0f;
    }
    auto& g = ring_[k * kChannels + kG].r;
    const auto& y = ring_[k * kChannels + kY].r;
    for (int i = 1; i + 1 < total; ++i) g[sz(i)] = 0.5f * (y[sz(i + 1)] - y[sz(i - 1)]);
  }
  for (auto& ch : ring_) {
    ch.sum.assign(sz(total + 1), 0.0);
    ch.sum2.assign(sz(total + 1), 0.0);
    for (int i = 0; i < total; ++i) {
      const double x = ch.r[sz(i)];
      ch.sum[sz(i + 1)] = ch.sum[sz(i)] + x;
      ch.sum2[sz(i + 1)] = ch.sum2[sz(i)] + x * x;
    }
  }

  const int maxLen = n_ / 2 + 1;
  for (auto& l : line_) l.reserve(sz(maxLen));
  lineW_.reserve(sz(maxLen));
  lz_.resize(sz(maxLen));
  hyps_.clear();
  const std::vector<double> none{0.0};
  const auto& obliques = p_.obliques_deg.empty() ? none : p_.obliques_deg;
  for (double sc : p_.scales)
    for (double q : p_.skews)
      for (double ob : obliques) {
        // Circle warp: the robot must stand inside the circle, |A - L v| < 1, i.e. L < 2 cos(oblique).
        if (!p_.obliques_deg.empty() && 1.0 / sc >= 1.9 * std::cos((ob) * kRadPerDeg)) continue;
        for (double d : p_.offsets_px) hyps_.push_back({sc, q, ob, d, 0.0, hyps_.size()});
      }
  if (hyps_.empty()) throw std::invalid_argument("no usable (scale, oblique) hypothesis");
  maxLen_ = sz(n_ / 2 + 2);
  geom_.assign(hyps_.size(), Geometry{});
  for (auto& g : geom_) {
    g.k0.assign(maxLen_, 0);
    g.k1.assign(maxLen_, 0);
    g.w.assign(maxLen_, 0.0f);
    g.r0.assign(maxLen_ * p_.ring_rows_px.size(), 0);
    g.r1.assign(maxLen_ * p_.ring_rows_px.size(), 0);
  }
  invStd_.assign(hyps_.size() * p_.ring_rows_px.size() * kChannels * sz(p_.segments), InvStd{});
  for (auto& e : invStd_) e.inv.assign(sz(n_), 0.0f);
  scoreF_.assign(sz(n_), 0.0f);
  kept_.assign(std::min(hyps_.size(), sz(std::max(1, p_.prescreen_keep))), Hypothesis{});
  centreRow_ = 0;
  for (std::size_t k = 0; k < p_.ring_rows_px.size(); ++k)
    if (std::fabs(p_.ring_rows_px[k]) < std::fabs(p_.ring_rows_px[centreRow_])) centreRow_ = k;
  if (shared_ == nullptr) integral_.reserve(4 * 64 * kMaxCols);
  score_.assign(sz(n_), 0.0);
  acc_.assign(sz(n_ + 64), 0.0f);
  best_.assign(sz(n_), 0.0);
}

void HorizonMatcher::integrate(const HorizonScan& scan) {
  // One integral image of (Y, U, V centred on 128 for float precision, invalid count), interleaved
  // so that a box of the band is four 4-float lookups. Built column sums first (vectorises across
  // columns), then prefix sums along each row (independent chains the core overlaps).
  const auto w = sz(scan.cols + 1), h = sz(scan.rows + 1);
  integral_.resize(4 * w * h);
  float* I = integral_.data();
  std::fill(I, I + 4 * w, 0.0f);
  for (int r = 0; r < scan.rows; ++r) {
    float* row = I + 4 * sz(r + 1) * w;
    const float* up = row - 4 * w;
    row[0] = row[1] = row[2] = row[3] = 0.0f;
    const std::size_t base = scan.at(r, 0);
    const float* y = scan.y.data() + base;
    const float* u = scan.u.data() + base;
    const float* v = scan.v.data() + base;
    const std::uint8_t* ok = scan.valid.data() + base;
    for (int c = 0; c < scan.cols; ++c) {  // column sums: up + this row's value
      float* q = row + 4 * sz(c + 1);
      const float* p = up + 4 * sz(c + 1);
      q[0] = p[0] + (y[c] - 128.0f);
      q[1] = p[1] + (u[c] - 128.0f);
      q[2] = p[2] + (v[c] - 128.0f);
      q[3] = p[3] + (ok[c] ? 0.0f : 1.0f);
    }
  }
  for (std::size_t r = 1; r < h; ++r) {  // then along each row
    float* row = I + 4 * r * w;
    for (std::size_t c = 1; c < w; ++c)
      for (std::size_t q = 0; q < 4; ++q) row[4 * c + q] += row[4 * (c - 1) + q];
  }
  stride_ = w;
}

namespace {
// The scan rows within half_px of offset_px (at least the nearest row); rows are evenly spaced.
// A window wholly outside the band gives r0 = r1 = -1: the sample is not seen.
void rowWindow(float row0, float row1, int rows, double offset_px, double half_px, int& r0, int& r1) {
  const double sp = rows > 1 ? (static_cast<double>(row1) - row0) / (rows - 1) : 1.0;
  const double lo = (offset_px - half_px - row0) / sp, hi = (offset_px + half_px - row0) / sp;
  if (lo > rows - 0.5 || hi < -0.5) {
    r0 = r1 = -1;
    return;
  }
  r0 = std::max(0, static_cast<int>(std::ceil(lo - 1e-9)));
  r1 = std::min(rows - 1, static_cast<int>(std::floor(hi + 1e-9)));
  if (r1 < r0) r0 = r1 = std::clamp(static_cast<int>(std::lround((offset_px - row0) / sp)), 0, rows - 1);
}
}  // namespace

void HorizonMatcher::buildGeometry(const HorizonScan& scan, const Hypothesis& h, Geometry& g) const {
  // Line sample j is ring offset d = j * step_ from the centre-heading, seen at view bearing beta(d),
  // its template rows magnified vertically by vscale(d).
  // Scale warp: beta(d) = scale * d * (1 + skew * scale * d / 30 deg), vscale = scale: magnification
  // for parallax, and a skew for oblique views (one side compressed, the other stretched).
  // Circle warp: the surroundings lie on a circle of radius 1 about the centre; the robot stands at
  // P = A - L v, L = 1 / scale, where A is the point at the centre-heading and v the optical axis,
  // oblique_deg off the radial direction at A. Then beta(d) is the bearing of the circle point at d
  // seen from P, and vscale(d) = 1 / |Q(d) - P| (nearer things look taller). Both are exact for a
  // round world and capture the two effects a scale alone cannot: an oblique view compresses the
  // view horizontally (cos of the obliquity) but not vertically, and the magnification changes
  // across the view.
  // Each sample covers the columns whose bearing falls in its footprint [beta(d - step/2),
  // beta(d + step/2)] (anti-aliasing).
  const std::vector<float>& bearing = scan.bearing_deg;
  const int cols = static_cast<int>(bearing.size());
  const bool circle = !p_.obliques_deg.empty();
  const double L = 1.0 / h.scale, gam = (h.oblique_deg) * kRadPerDeg;
  const double vx = std::cos(gam), vy = std::sin(gam), px = 1.0 - L * vx, py = -L * vy;
  auto beta = [&](double d) {
    if (circle) {
      const double t = (d) * kRadPerDeg, qx = std::cos(t) - px, qy = std::sin(t) - py;
      return kDegPerRad * std::atan2(vx * qy - vy * qx, vx * qx + vy * qy);
    }
    const double b = h.scale * d;
    return b * (1.0 + h.skew * std::clamp(b / 30.0, -1.5, 1.5));
  };
  auto vscale = [&](double d) {
    if (!circle) return h.scale;
    const double t = (d) * kRadPerDeg;
    return 1.0 / std::hypot(std::cos(t) - px, std::sin(t) - py);
  };
  g.front = bearing.front();
  g.back = bearing.back();
  g.cols = cols;
  g.rows = scan.rows;
  g.row0 = scan.row_offset_px.front();
  g.row1 = scan.row_offset_px.back();
  const double left = std::min(p_.view_half_deg, static_cast<double>(g.front));
  const double right = std::max(-p_.view_half_deg, static_cast<double>(g.back));
  // Circle warp: beyond +-90 deg of the centre-heading the mapping is no longer needed (or monotonic
  // for a robot near the circle); the view never spans that much of the ring.
  const int reach = circle ? std::min(n_ / 4, static_cast<int>(90.0 / step_)) : n_ / 4;
  g.jmax = 0;
  while (g.jmax < reach && beta((g.jmax + 1.5) * step_) <= left) ++g.jmax;
  g.jmin = 0;
  while (g.jmin > -reach && beta((g.jmin - 1.5) * step_) >= right) --g.jmin;
  const double s2 = 2.0 * p_.centre_sigma_deg * p_.centre_sigma_deg;
  int col = cols - 1;  // bearings decrease with the column index: walk from the right
  for (int j = g.jmin; j <= g.jmax; ++j) {
    const auto sj = sz(j - g.jmin);
    const double lo = beta((j - 0.5) * step_), hi = beta((j + 0.5) * step_);
    while (col > 0 && bearing[sz(col)] < lo) --col;
    int k0 = col;
    while (k0 > 0 && bearing[sz(k0 - 1)] <= hi) --k0;
    g.k0[sj] = k0;
    g.k1[sj] = std::max(k0, col);
    const double b = 0.5 * (lo + hi);
    g.w[sj] = static_cast<float>(std::exp(-b * b / s2));
    const double vs = vscale(j * step_);
    for (std::size_t k = 0; k < p_.ring_rows_px.size(); ++k)
      rowWindow(g.row0, g.row1, g.rows, vs * p_.ring_rows_px[k] + h.offset_px,
                std::max(vs * p_.band_half_px, 1.0), g.r0[k * maxLen_ + sj], g.r1[k * maxLen_ + sj]);
  }
}

bool HorizonMatcher::sampleLine(const HorizonScan& scan, const Hypothesis& h, std::size_t row) {
  Geometry& g = geom_[h.index];
  const std::vector<float>& bearing = scan.bearing_deg;
  if (g.cols != static_cast<int>(bearing.size()) || g.front != bearing.front() || g.back != bearing.back() ||
      g.rows != scan.rows || g.row0 != scan.row_offset_px.front() || g.row1 != scan.row_offset_px.back())
    buildGeometry(scan, h, g);  // the camera's bearings changed (first frame, other horizon slope)
  jmin_ = g.jmin;
  jmax_ = g.jmax;
  const int len = jmax_ - jmin_ + 1;
  if (len < 5) return false;
  for (auto& l : line_) l.resize(sz(len));
  lineW_.resize(sz(len));
  const int* r0 = g.r0.data() + row * maxLen_;
  const int* r1 = g.r1.data() + row * maxLen_;
  const HorizonMatcher& owner = shared_ ? *shared_ : *this;
  const float* band = owner.integral_.data();
  const std::size_t stride = owner.stride_;
  for (int j = 0; j < len; ++j) {
    const auto sj = sz(j);
    const auto k0 = sz(g.k0[sj]), k1 = sz(g.k1[sj] + 1);
    if (r0[sj] < 0) {  // this template row falls outside the band at this sample's magnification
      for (int c = 0; c < 3; ++c) line_[sz(c)][sj] = 128.0f;
      lineW_[sj] = 0.0f;
      continue;
    }
    const std::size_t top = sz(r0[sj]) * stride, bottom = sz(r1[sj] + 1) * stride;
    const int cnt = static_cast<int>(k1 - k0) * (r1[sj] - r0[sj] + 1);
    const float* a = band + 4 * (bottom + k1);
    const float* b = band + 4 * (top + k1);
    const float* c0 = band + 4 * (bottom + k0);
    const float* d = band + 4 * (top + k0);
    float box[4];
    for (int q = 0; q < 4; ++q) box[q] = a[q] - b[q] - c0[q] + d[q];
    const float inv = 1.0f / static_cast<float>(cnt);
    for (int c = 0; c < 3; ++c) line_[sz(c)][sj] = 128.0f + box[c] * inv;
    lineW_[sj] = 2.0f * box[3] <= static_cast<float>(cnt) + 0.5f ? g.w[sj] : 0.0f;
  }
  for (int j = 0; j < len; ++j) {
    const int jl = std::max(0, j - 1), jr = std::min(len - 1, j + 1);
    line_[kG][sz(j)] = (lineW_[sz(jl)] > 0 && lineW_[sz(jr)] > 0 && jr > jl)
                           ? (line_[kY][sz(jr)] - line_[kY][sz(jl)]) / static_cast<float>(jr - jl)
                           : 0.0f;
  }
  a0_ = 0;
  a1_ = len - 1;
  while (a0_ <= a1_ && lineW_[sz(a0_)] <= 0.0f) ++a0_;
  while (a1_ >= a0_ && lineW_[sz(a1_)] <= 0.0f) --a1_;
  wsum_ = 0.0;
  for (float w : lineW_) wsum_ += w;
  return a1_ - a0_ >= 4 && wsum_ >= 3.0;
}

void HorizonMatcher::correlate(const Channel& ring, const std::vector<float>& l, double weight,
                               double minStd) {
  // The visible span is split into `segments` parts, each correlated on its own, so an occluder or a
  // local parallax error spoils one part only; each part's score is clipped below at segment_floor.
  const int span = a1_ - a0_ + 1;
  const int parts = std::max(1, std::min(p_.segments, span / 5));
  for (int s = 0; s < parts; ++s) {
    const int b0 = a0_ + s * span / parts, b1 = a0_ + (s + 1) * span / parts - 1;
    correlatePart(ring, l, b0, b1, weight / parts, minStd);
  }
}

void HorizonMatcher::correlatePart(const Channel& ring, const std::vector<float>& l, int b0, int b1,
                                   double weight, double minStd) {
  // Zero-mean normalised correlation of the weighted line part with every ring window:
  // zncc[c] = sum_j a_j (l_j - mean_l) r_{c+j} / (|l - mean_l|_a * sqrt(sum a * var_r(c))).
  // One pass for the weighted moments (centred on 128: float keeps them exact enough).
  float sw = 0.0f, m1 = 0.0f, m2 = 0.0f;
  for (int j = b0; j <= b1; ++j) {
    const float a = lineW_[sz(j)], x = l[sz(j)] - 128.0f;
    sw += a;
    m1 += a * x;
    m2 += a * x * x;
  }
  const double w = sw;
  if (w < 1.0) return;
  const double mu = 128.0 + m1 / w;
  const double var = std::max(0.0, static_cast<double>(m2) - static_cast<double>(m1) * m1 / w);
  if (std::sqrt(var / w) < minStd) return;  // a flat channel says nothing
  const float muF = static_cast<float>(mu);
  for (int j = b0; j <= b1; ++j) lz_[sz(j)] = lineW_[sz(j)] * (l[sz(j)] - muF);
  const double k = 1.0 / std::sqrt(var * w);
  const int span = b1 - b0 + 1;
  const int first = pad_ + jmin_ + b0;  // ring index of line sample b0 at shift 0
  correlateKernel(lz_.data() + b0, span, ring.r.data() + first, n_, acc_.data());
  // 1 / std of every ring window: the same for every frame while the visible span does not change,
  // so it is cached per (hypothesis, template row, channel, part) and recomputed only when it does.
  InvStd& cache = invStd_[cacheIndex_++];
  if (cache.first != first || cache.span != span || cache.ring != &ring) {
    const double minVar = minStd * minStd;
    const double* s1 = ring.sum.data() + first;
    const double* s2 = ring.sum2.data() + first;
    for (int c = 0; c < n_; ++c) {
      const double m = (s1[c + span] - s1[c]) / span;
      const double rv = std::max((s2[c + span] - s2[c]) / span - m * m, minVar);
      cache.inv[sz(c)] = static_cast<float>(1.0 / std::sqrt(rv));
    }
    cache.first = first;
    cache.span = span;
    cache.ring = &ring;
  }
  const float kw = static_cast<float>(weight * k), fl = static_cast<float>(weight * p_.segment_floor);
  accumulateScores(acc_.data(), cache.inv.data(), n_, kw, fl, scoreF_.data());
}

void HorizonMatcher::scoreHypothesis(const HorizonScan& scan, const Hypothesis& h, std::size_t rowBegin,
                                     std::size_t rowEnd) {
  std::fill(scoreF_.begin(), scoreF_.end(), 0.0f);
  for (std::size_t k = rowBegin; k < rowEnd; ++k) {
    cacheIndex_ = ((h.index * p_.ring_rows_px.size() + k) * kChannels) * sz(p_.segments);
    if (!sampleLine(scan, h, k)) continue;
    for (int ch = 0; ch < kChannels; ++ch)
      if (p_.channel_weight[sz(ch)] > 0.0)  // a channel switched off costs nothing
        correlate(ring_[k * kChannels + sz(ch)], line_[sz(ch)], p_.channel_weight[sz(ch)],
                  ch == kG ? 0.25 * p_.min_contrast : p_.min_contrast);
  }
}

void HorizonMatcher::useBandOf(const HorizonMatcher* other) { shared_ = other; }

double HorizonMatcher::screen(const HorizonScan& scan) {
  if (shared_ == nullptr) integrate(scan);
  double best = -1e30;
  for (const auto& h : hyps_) {
    scoreHypothesis(scan, h, centreRow_, centreRow_ + 1);
    best = std::max(best, static_cast<double>(*std::max_element(scoreF_.begin(), scoreF_.end())));
  }
  return best;
}

bool HorizonMatcher::score(const HorizonScan& scan) {
  if (shared_ == nullptr) integrate(scan);  // else the owner of the band has integrated this scan
  // Pass 1 (pre-screen): every hypothesis on the horizon row alone; keep the best few.
  const std::size_t rows = p_.ring_rows_px.size();
  const bool screen = p_.prescreen_keep > 0 && sz(p_.prescreen_keep) < hyps_.size();
  if (screen) {
    for (auto& h : hyps_) {
      scoreHypothesis(scan, h, centreRow_, centreRow_ + 1);
      h.screen = *std::max_element(scoreF_.begin(), scoreF_.end());
    }
    std::partial_sort_copy(hyps_.begin(), hyps_.end(), kept_.begin(), kept_.end(),
                           [](const Hypothesis& a, const Hypothesis& b) { return a.screen > b.screen; });
  }
  const auto& chosen = screen ? kept_ : hyps_;
  // Pass 2: the whole template for the chosen hypotheses, combined per heading.
  std::fill(best_.begin(), best_.end(), 0.0);
  bool any = false;
  for (const auto& h : chosen) {
    scoreHypothesis(scan, h, 0, rows);
    std::copy(scoreF_.begin(), scoreF_.end(), score_.begin());
    if (!any) {
      std::copy(score_.begin(), score_.end(), best_.begin());
      any = true;
    } else if (p_.marginalise) {  // best = T log(exp(best / T) + exp(score / T)): a sum over hypotheses
      const double t = p_.temperature;
      for (int c = 0; c < n_; ++c) {
        const double a = best_[sz(c)], b = score_[sz(c)], m = std::max(a, b);
        best_[sz(c)] = m + t * std::log1p(std::exp(-std::fabs(a - b) / t));
      }
    } else {
      for (int c = 0; c < n_; ++c) best_[sz(c)] = std::max(best_[sz(c)], score_[sz(c)]);
    }
  }
  return any && *std::max_element(best_.begin(), best_.end()) > *std::min_element(best_.begin(), best_.end());
}

void HorizonMatcher::estimate(const HorizonScan& scan, HeadingLikelihood& out) {
  out.p.resize(sz(p_.bins));
  out.stamp_us = scan.stamp_us;
  const bool informative = score(scan);
  likelihoodFromScores(best_, informative, p_.temperature, p_.uniform_floor, out);
}

void likelihoodFromScores(const std::vector<double>& best, bool informative, double temperature,
                          double uniform_floor, HeadingLikelihood& out) {
  const int n = static_cast<int>(best.size()), bins = out.bins();
  const double mx = informative ? *std::max_element(best.begin(), best.end()) : 0.0;
  // Scores live on n work bins; output bin k (centre k * 360 / bins) interpolates them linearly.
  double sum = 0.0;
  const double ratio = static_cast<double>(n) / bins;
  for (int k = 0; k < bins; ++k) {
    const double pos = k * ratio;
    const int a = static_cast<int>(std::floor(pos));
    const double f = pos - a;
    const double sc = (1.0 - f) * best[sz(wrapIndex(a, n))] + f * best[sz(wrapIndex(a + 1, n))];
    const double e = informative ? std::exp((sc - mx) / temperature) : 1.0;
    out.p[sz(k)] = static_cast<float>(e);
    sum += e;
  }
  const double floor = uniform_floor / bins;
  for (auto& x : out.p) x = static_cast<float>((1.0 - uniform_floor) * x / sum + floor);
  summarise(out);
}

}  // namespace natlm::heading
