// The default heading estimator. See horizon_matcher.hpp and docs/heading.md.
#include "natlm/heading/horizon_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "natlm/core/angles.hpp"

namespace natlm::heading {
namespace {
constexpr int kY = 0, kU = 1, kV = 2, kG = 3;
}

HorizonMatcher::HorizonMatcher(const Params& p) : p_(p) {
  if (p_.bins < 8 || p_.bins > 3600) throw std::invalid_argument("bins must be in [8, 3600]");
  if (p_.scales.empty()) throw std::invalid_argument("at least one scale");
  for (double sc : p_.scales)
    if (!(sc > 0.1 && sc < 10.0)) throw std::invalid_argument("scales must be in (0.1, 10)");
  if (!(p_.temperature > 0.0)) throw std::invalid_argument("temperature must be > 0");
}

void HorizonMatcher::prepare(const ring::Ring& ring) {
  n_ = p_.bins;
  step_ = 360.0 / n_;
  pad_ = n_;  // three turns of the ring: windows never need a modulo
  const int cr = ring.centreRow();
  const int r0 = std::max(0, cr - p_.band_half_rows), r1 = std::min(ring.rows - 1, cr + p_.band_half_rows);
  std::vector<double> base[3];
  for (auto& b : base) b.assign(static_cast<std::size_t>(n_), 0.0);
  std::vector<double> w(static_cast<std::size_t>(n_), 0.0);
  // Box-average the ring into output bins (bin k covers k*step +- step/2).
  for (int k = 0; k < ring.bins; ++k) {
    const double deg = (k + 0.5) * ring.resolution_deg - 0.5 * ring.resolution_deg;
    const int o = wrapIndex(static_cast<int>(std::lround(deg / step_)), n_);
    for (int r = r0; r <= r1; ++r) {
      const std::size_t j = ring.at(r, k);
      base[0][static_cast<std::size_t>(o)] += ring.y[j];
      base[1][static_cast<std::size_t>(o)] += ring.u[j];
      base[2][static_cast<std::size_t>(o)] += ring.v[j];
      w[static_cast<std::size_t>(o)] += 1.0;
    }
  }
  const int total = n_ + 2 * pad_;
  for (int c = 0; c < kChannels; ++c) ring_[static_cast<std::size_t>(c)].assign(static_cast<std::size_t>(total), 0.0f);
  for (int i = 0; i < total; ++i) {
    const auto k = static_cast<std::size_t>(wrapIndex(i - pad_, n_));
    for (int c = 0; c < 3; ++c)
      ring_[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)] = w[k] > 0 ? static_cast<float>(base[c][k] / w[k]) : 0.0f;
  }
  for (int i = 1; i + 1 < total; ++i)
    ring_[kG][static_cast<std::size_t>(i)] = 0.5f * (ring_[kY][static_cast<std::size_t>(i + 1)] - ring_[kY][static_cast<std::size_t>(i - 1)]);
  for (int c = 0; c < kChannels; ++c) {
    auto& pf = prefix_[static_cast<std::size_t>(c)];
    auto& pf2 = prefix2_[static_cast<std::size_t>(c)];
    pf.assign(static_cast<std::size_t>(total + 1), 0.0);
    pf2.assign(static_cast<std::size_t>(total + 1), 0.0);
    for (int i = 0; i < total; ++i) {
      const double x = ring_[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)];
      pf[static_cast<std::size_t>(i + 1)] = pf[static_cast<std::size_t>(i)] + x;
      pf2[static_cast<std::size_t>(i + 1)] = pf2[static_cast<std::size_t>(i)] + x * x;
    }
  }
  const std::size_t maxLine = 4096;
  colBearing_.reserve(maxLine);
  colValid_.reserve(maxLine);
  for (int c = 0; c < kChannels; ++c) {
    col_[static_cast<std::size_t>(c)].reserve(maxLine);
    line_[static_cast<std::size_t>(c)].reserve(static_cast<std::size_t>(n_));
  }
  lineW_.reserve(static_cast<std::size_t>(n_));
  buildWarps();
  score_.assign(static_cast<std::size_t>(n_), 0.0);
  best_.assign(static_cast<std::size_t>(n_), 0.0);
}

void HorizonMatcher::lineFeatures(const HorizonScan& scan) {
  const int cr = scan.rows / 2;
  const int r0 = std::max(0, cr - p_.band_half_rows), r1 = std::min(scan.rows - 1, cr + p_.band_half_rows);
  const auto cols = static_cast<std::size_t>(scan.cols);
  colBearing_.resize(cols);
  colValid_.resize(cols);
  for (int c = 0; c < 3; ++c) col_[static_cast<std::size_t>(c)].resize(cols);
  for (int c = 0; c < scan.cols; ++c) {
    float sy = 0, su = 0, sv = 0;
    int cnt = 0;
    for (int r = r0; r <= r1; ++r) {
      const std::size_t i = scan.at(r, c);
      if (!scan.valid[i]) continue;
      sy += scan.y[i];
      su += scan.u[i];
      sv += scan.v[i];
      ++cnt;
    }
    const auto sc = static_cast<std::size_t>(c);
    colBearing_[sc] = scan.bearing_deg[sc];
    colValid_[sc] = cnt == r1 - r0 + 1 ? 1 : 0;
    const float inv = cnt ? 1.0f / static_cast<float>(cnt) : 0.0f;
    col_[kY][sc] = sy * inv;
    col_[kU][sc] = su * inv;
    col_[kV][sc] = sv * inv;
  }
}

void HorizonMatcher::buildWarps() {
  // A magnification s: ring offset j (bins from the centre-heading) is seen at view bearing
  // s * j * step_. A robot nearer the surroundings than the centre is sees them magnified (s > 1).
  // Linear in the view angle: a flat wall seen from nearer is close to that over a 56-degree view.
  warps_.clear();
  for (double scale : p_.scales) {
    Warp w;
    const double sampleDeg = scale * step_;
    w.jmin = -static_cast<int>(std::floor(p_.view_half_deg / sampleDeg));
    w.jmax = -w.jmin;
    if (w.jmax - w.jmin < 4 || w.jmax - w.jmin > n_ / 2) continue;
    for (int j = w.jmin; j <= w.jmax; ++j) {
      w.beta_deg.push_back(static_cast<float>(j * sampleDeg));
      w.footprint_deg.push_back(static_cast<float>(sampleDeg));
    }
    warps_.push_back(std::move(w));
  }
}

void HorizonMatcher::scoreWarp(const Warp& warp) {
  const int cols = static_cast<int>(colBearing_.size());
  const double bLeft = colBearing_.front(), bRight = colBearing_.back();
  const int jmin = warp.jmin, jmax = warp.jmax;
  const int len = jmax - jmin + 1;
  for (int c = 0; c < kChannels; ++c) line_[static_cast<std::size_t>(c)].resize(static_cast<std::size_t>(len));
  lineW_.resize(static_cast<std::size_t>(len));
  // Box-average the columns whose bearing falls in each sample's footprint (anti-aliasing).
  int col = cols - 1;  // bearings decrease with the column index; walk from the right
  for (int j = jmin; j <= jmax; ++j) {
    const auto sj = static_cast<std::size_t>(j - jmin);
    const double b = warp.beta_deg[sj], half = 0.5 * warp.footprint_deg[sj];
    const double lo = b - half, hi = b + half;
    float s[3] = {0, 0, 0};
    int cnt = 0, bad = 0;
    if (lo >= bRight && hi <= bLeft) {
      while (col > 0 && colBearing_[static_cast<std::size_t>(col)] < lo) --col;
      for (int k = col; k >= 0 && colBearing_[static_cast<std::size_t>(k)] <= hi; --k) {
        const auto sk = static_cast<std::size_t>(k);
        if (!colValid_[sk]) {
          ++bad;
          continue;
        }
        s[0] += col_[kY][sk];
        s[1] += col_[kU][sk];
        s[2] += col_[kV][sk];
        ++cnt;
      }
    }
    const float inv = cnt ? 1.0f / static_cast<float>(cnt) : 0.0f;
    for (int c = 0; c < 3; ++c) line_[static_cast<std::size_t>(c)][sj] = s[c] * inv;
    lineW_[sj] = (cnt > 0 && cnt >= bad) ? static_cast<float>(std::exp(-0.5 * b * b / (p_.centre_sigma_deg * p_.centre_sigma_deg))) : 0.0f;
  }
  auto& g = line_[kG];
  for (int j = 0; j < len; ++j) {
    const auto sj = static_cast<std::size_t>(j);
    const auto jl = static_cast<std::size_t>(std::max(0, j - 1)), jr = static_cast<std::size_t>(std::min(len - 1, j + 1));
    // ring bins grow with bearing; line samples too (j grows leftwards)
    g[sj] = (lineW_[jl] > 0 && lineW_[jr] > 0) ? 0.5f * (line_[kY][jr] - line_[kY][jl]) * static_cast<float>(2.0 / static_cast<double>(jr - jl)) : 0.0f;
  }
  // Trim samples outside the view so the ring's window statistics cover what the line covers.
  int a0 = 0, a1 = len - 1;
  while (a0 <= a1 && lineW_[static_cast<std::size_t>(a0)] <= 0.0f) ++a0;
  while (a1 >= a0 && lineW_[static_cast<std::size_t>(a1)] <= 0.0f) --a1;
  if (a1 - a0 < 4) return;
  double wsum = 0.0;
  for (float w : lineW_) wsum += w;
  if (wsum < 3.0) return;
  std::fill(score_.begin(), score_.end(), 0.0);
  for (int ch = 0; ch < kChannels; ++ch) {
    const auto& l = line_[static_cast<std::size_t>(ch)];
    double mu = 0.0;
    for (int j = 0; j < len; ++j) mu += lineW_[static_cast<std::size_t>(j)] * l[static_cast<std::size_t>(j)];
    mu /= wsum;
    double var = 0.0;
    for (int j = 0; j < len; ++j) {
      const double d = l[static_cast<std::size_t>(j)] - mu;
      var += lineW_[static_cast<std::size_t>(j)] * d * d;
    }
    const double minStd = ch == kG ? 0.25 * p_.min_contrast : p_.min_contrast;
    if (std::sqrt(var / wsum) < minStd) continue;  // a flat channel says nothing
    const double normL = std::sqrt(var);
    // zero-mean, weighted line: correlation with it needs no ring mean
    float lz[4096];
    for (int j = 0; j < len; ++j)
      lz[j] = static_cast<float>(lineW_[static_cast<std::size_t>(j)] * (l[static_cast<std::size_t>(j)] - mu));
    const auto& r = ring_[static_cast<std::size_t>(ch)];
    const auto& pf = prefix_[static_cast<std::size_t>(ch)];
    const auto& pf2 = prefix2_[static_cast<std::size_t>(ch)];
    const double wch = p_.channel_weight[static_cast<std::size_t>(ch)];
    const double minVar = minStd * minStd;
    const int span = a1 - a0 + 1;
    for (int c = 0; c < n_; ++c) {
      const float* rr = r.data() + pad_ + c + jmin;
      float x = 0.0f;
      for (int j = a0; j <= a1; ++j) x += lz[j] * rr[j];
      const auto a = static_cast<std::size_t>(pad_ + c + jmin + a0), b = static_cast<std::size_t>(pad_ + c + jmin + a1 + 1);
      const double m = (pf[b] - pf[a]) / span;
      const double rv = std::max((pf2[b] - pf2[a]) / span - m * m, minVar);
      score_[static_cast<std::size_t>(c)] += wch * x / (normL * std::sqrt(rv * wsum));
    }
  }
  for (int c = 0; c < n_; ++c) best_[static_cast<std::size_t>(c)] = std::max(best_[static_cast<std::size_t>(c)], score_[static_cast<std::size_t>(c)]);
}

void HorizonMatcher::estimate(const HorizonScan& scan, HeadingLikelihood& out) {
  out.p.resize(static_cast<std::size_t>(n_));
  out.stamp_us = scan.stamp_us;
  std::fill(best_.begin(), best_.end(), -1e9);
  lineFeatures(scan);
  bool any = false;
  for (const Warp& w : warps_) {
    std::fill(score_.begin(), score_.end(), -1e9);
    scoreWarp(w);
    any = any || score_[0] > -1e8;
  }
  double mx = -1e9;
  for (double b : best_) mx = std::max(mx, b);
  double sum = 0.0;
  for (int c = 0; c < n_; ++c) {
    const double b = best_[static_cast<std::size_t>(c)];
    const double e = (any && b > -1e8) ? std::exp((b - mx) / p_.temperature) : 1.0;
    out.p[static_cast<std::size_t>(c)] = static_cast<float>(e);
    sum += e;
  }
  const double floor = p_.uniform_floor / n_;
  for (auto& x : out.p) x = static_cast<float>((1.0 - p_.uniform_floor) * x / sum + floor);
  summarise(out);
}

}  // namespace natlm::heading
