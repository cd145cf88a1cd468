// The default heading estimator. See horizon_matcher.hpp and docs/heading.md.
#include "natlm/heading/horizon_matcher.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "natlm/core/angles.hpp"
#include "natlm/heading/band_row_sums.hpp"
#include "natlm/heading/correlation_kernel.hpp"
#include "natlm/heading/fast_math.hpp"

namespace natlm::heading {
namespace {
constexpr int kY = 0, kU = 1, kV = 2, kG = 3;
constexpr std::size_t kMaxCols = 1025;  // band columns reserved for (the sampler's max_cols + 1)
constexpr int kMaxBlurTaps = 120;       // the widest blur kernel, output bins either side
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// The largest of x[0..n), n >= 1, in four independent chains (std::max_element is one dependent
// chain with a branch per element: most of score()'s own time).
double maxOf(const double* x, int n) {
  double m[4] = {x[0], x[0], x[0], x[0]};
  int i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) m[k] = std::max(m[k], x[i + k]);
  for (; i < n; ++i) m[0] = std::max(m[0], x[i]);
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

// x[k] = fastExp(x[k]) for k < n, eight or sixteen at a time where the CPU can.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void expInPlace(float* x, int n) {
  for (int k = 0; k < n; ++k) x[k] = fastExp(x[k]);
}

}  // namespace

HorizonMatcher::HorizonMatcher(const Params& p) : p_(p) {
  if (p_.bins < 8 || p_.bins > 3600) throw std::invalid_argument("bins must be in [8, 3600]");
  if (KernelIsa isa{}; p_.kernel_isa != "auto" && !kernelIsaFromName(p_.kernel_isa, isa))
    throw std::invalid_argument("kernel_isa '" + p_.kernel_isa +
                                "' is not one of auto, avx512, avx2, sse2, portable");
  if (p_.work_bins < 36 || p_.work_bins > 3600)
    throw std::invalid_argument("work_bins must be in [36, 3600]");
  if (p_.scales.empty() || p_.ring_rows_px.empty() || p_.offsets_px.empty())
    throw std::invalid_argument("scales, ring_rows_px and offsets_px need at least one value each");
  for (double s : p_.scales)
    if (!(s > 0.1 && s < 10.0)) throw std::invalid_argument("scales must be in (0.1, 10)");
  for (double o : p_.obliques_deg)
    if (!(std::fabs(o) < 80.0)) throw std::invalid_argument("obliques_deg must be in (-80, 80)");
  if (!(p_.temperature > 0.0)) throw std::invalid_argument("temperature must be > 0");
  if (!(p_.gap_quantile >= 0.0 && p_.gap_quantile <= 1.0) ||
      !(p_.gap_reach_deg >= 1.0 && p_.gap_reach_deg <= 90.0))
    throw std::invalid_argument("gap_quantile must be in [0, 1] and gap_reach_deg in [1, 90]");
  if (p_.parts < 1 || p_.parts > 16 || !(p_.part_slack_deg >= 0.0 && p_.part_slack_deg <= 30.0))
    throw std::invalid_argument("parts must be in [1, 16] and part_slack_deg in [0, 30]");
  if (!(p_.parallax_blur_deg >= 0.0 && p_.parallax_blur_deg <= 30.0) ||
      !(p_.peak_blur_deg >= 0.0 && p_.peak_blur_deg <= 30.0))
    throw std::invalid_argument("peak_blur_deg and parallax_blur_deg must be in [0, 30]");
  if (!(p_.mean_weight >= 0.0 && p_.mean_weight <= 100.0) || !(p_.mean_chroma_tol > 0.0) ||
      !(p_.mean_luma_ratio > 1.0) || !(p_.mean_gain_ratio > 1.0) || !(p_.mean_cap > 0.0))
    throw std::invalid_argument(
        "mean_weight must be in [0, 100], mean_chroma_tol and mean_cap > 0, mean_luma_ratio and "
        "mean_gain_ratio > 1");
  if (!(p_.contrast_weight >= 0.0 && p_.contrast_weight <= 100.0) || !(p_.contrast_ratio > 1.0) ||
      !(p_.contrast_cap > 0.0))
    throw std::invalid_argument("contrast_weight must be in [0, 100], contrast_ratio > 1, contrast_cap > 0");
  if (!(p_.horizon_track_rate >= 0.0 && p_.horizon_track_rate <= 1.0) ||
      !(p_.horizon_track_confidence >= 0.0 && p_.horizon_track_confidence <= 1.0) || !(p_.row_focal_px > 0.0))
    throw std::invalid_argument(
        "horizon_track_rate and horizon_track_confidence must be in [0, 1], row_focal_px > 0");
  if (p_.coarse_peaks < 0 || p_.coarse_peaks > 8 || p_.coarse_scales < 1 || p_.coarse_scales > 32 ||
      !(p_.coarse_step_deg >= 360.0 / p_.work_bins && p_.coarse_step_deg <= 10.0) || p_.fine_reach_bins < 0 ||
      p_.fine_reach_bins > p_.work_bins / 4 ||
      !(p_.coarse_separation_deg >= 0.0 && p_.coarse_separation_deg <= 180.0))
    throw std::invalid_argument(
        "coarse_peaks must be in [0, 8], coarse_scales in [1, 32], coarse_step_deg in [360 / work_bins, 10], "
        "fine_reach_bins in [0, work_bins / 4], coarse_separation_deg in [0, 180]");
  if (p_.coarse_peaks > 0 && p_.prescreen_keep > 0)
    throw std::invalid_argument("prescreen_keep needs coarse_peaks: 0 (the full search)");
  for (const auto* c : {&p_.calibration_temperature, &p_.calibration_floor})
    if (!c->empty() &&
        (c->size() != 4 || !std::all_of(c->begin(), c->end(), [](double x) { return std::isfinite(x); })))
      throw std::invalid_argument(
          "calibration_temperature and calibration_floor need 4 finite numbers each (or none)");
}

void HorizonMatcher::prepare(const ring::Ring& ring) {
  requireUsableRing(ring, "default");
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
    // Beyond three turns: zeros the kernel may read (it computes whole blocks of shifts).
    for (int c = 0; c < kChannels; ++c)
      ring_[k * kChannels + sz(c)].r.assign(sz(total + kKernelShiftBlock), 0.0f);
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
    ch.pairs.assign(ch.r.size(), 0);
    packRingPairs(ch.r.data(), static_cast<int>(ch.r.size()), ch.pairs.data());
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
        if (!p_.obliques_deg.empty() && 1.0 / sc >= 1.9 * std::cos((ob)*kRadPerDeg)) continue;
        for (double d : p_.offsets_px) hyps_.push_back({sc, q, ob, d, 0.0, hyps_.size()});
      }
  if (hyps_.empty()) throw std::invalid_argument("no usable (scale, oblique) hypothesis");
  maxLen_ = sz(n_ / 2 + 2);
  geom_.assign(hyps_.size(), Geometry{});
  for (auto& g : geom_) {
    g.k0.assign(maxLen_, 0);
    g.k1.assign(maxLen_, 0);
    g.w.assign(maxLen_, 0.0f);
    g.vs.assign(maxLen_, 1.0f);
    g.r0.assign(maxLen_ * p_.ring_rows_px.size(), 0);
    g.r1.assign(maxLen_ * p_.ring_rows_px.size(), 0);
    g.box.assign(maxLen_ * p_.ring_rows_px.size(), Geometry::Box{0, 0});
    g.cnt.assign(maxLen_ * p_.ring_rows_px.size(), 1.0f);
    g.inv.assign(maxLen_ * p_.ring_rows_px.size(), 1.0f);
  }
  zeros_.assign(sz(n_), 0.0f);
  lumaSum_.assign(sz(n_), 0.0f);
  lumaSum2_.assign(sz(n_), 0.0f);
  {
    const double ll = std::log(p_.mean_luma_ratio), lc = std::log(p_.contrast_ratio);
    penalty_ = PenaltyTerms{};
    penalty_.mean_w = static_cast<float>(p_.mean_weight);
    penalty_.chroma_il2 = static_cast<float>(1.0 / (p_.mean_chroma_tol * p_.mean_chroma_tol));
    penalty_.luma_il2 = static_cast<float>(1.0 / (ll * ll));
    const double lg = std::log(p_.mean_gain_ratio);
    penalty_.gain_il2 = static_cast<float>(1.0 / (lg * lg));
    penalty_.mean_cap = static_cast<float>(p_.mean_cap);
    penalty_.contrast_w = static_cast<float>(p_.contrast_weight);
    penalty_.contrast_il2 = static_cast<float>(1.0 / (lc * lc));
    penalty_.contrast_cap = static_cast<float>(p_.contrast_cap);
  }
  scoreF_.assign(sz(roundUpToShiftBlock(n_)), 0.0f);  // the kernel writes whole blocks
  slackBins_ = std::min(n_ / 4, static_cast<int>(std::lround(p_.part_slack_deg / step_)));
  partPad_ = sz((slackBins_ + 7) / 8 * 8);  // each part's row has room for its circular wrap both sides
  partStride_ = sz(roundUpToShiftBlock(n_)) + 2 * partPad_;
  partScore_.assign(p_.parts > 1 ? partStride_ * sz(p_.parts) : 0, 0.0f);
  kept_.assign(std::min(hyps_.size(), sz(std::max(1, p_.prescreen_keep))), Hypothesis{});
  centreRow_ = 0;
  for (std::size_t k = 0; k < p_.ring_rows_px.size(); ++k)
    if (std::fabs(p_.ring_rows_px[k]) < std::fabs(p_.ring_rows_px[centreRow_])) centreRow_ = k;
  if (shared_ == nullptr) integral_.reserve(4 * 64 * kMaxCols);
  prepareTables();
  prepareWarps();
  boxes_.assign(hyps_.size() / p_.offsets_px.size(), {});
  boxRows_.assign(boxes_.size(), {0, -1});
  for (auto& b : boxes_) b.reserve(4 * maxLen_ * 65);  // a band of up to 64 rows
  colSum_.reserve(4 * (kMaxCols + 4));
  rowSums_.reserve(4 * kMaxCols);
  score_.assign(sz(n_), 0.0);
  acc_.assign(sz(roundUpToShiftBlock(n_)), 0.0f);
  isa_ = p_.fixed_point ? bestFixedKernelIsa() : bestKernelIsa();
  sumsIsa_ = bandRowSumsSupported(KernelIsa::kAvx2) ? KernelIsa::kAvx2 : KernelIsa::kPortable;
  if (p_.kernel_isa != "auto") {  // a version asked for: the kernel's, and nothing wider for the row sums
    KernelIsa want = KernelIsa::kPortable;
    kernelIsaFromName(p_.kernel_isa, want);  // (the constructor checked the name)
    if (!(p_.fixed_point ? fixedKernelIsaSupported(want) : kernelIsaSupported(want)))
      throw std::invalid_argument("kernel_isa '" + p_.kernel_isa + "' does not run on this CPU");
    isa_ = want;
    if (want == KernelIsa::kPortable || want == KernelIsa::kSse2) sumsIsa_ = want;
  }
  lzFixed_.assign(sz(maxLen + 2), 0);
  best_.assign(sz(n_), 0.0);
  hypTop_.assign(hyps_.size(), 0.0);
  hypTerms_.assign(hyps_.size(), 0.0f);
  hypUsable_.assign(hyps_.size(), 0.0f);
  // Gaps in the ring (no calibration frame saw them): the share of unseen ring around each work bin,
  // over the view's half-width at the ring's own scale.
  gapShare_.clear();
  if (p_.gap_quantile > 0.0 && !ring.weight.empty() &&
      std::any_of(ring.weight.begin(), ring.weight.end(), [](float w) { return !(w > 0.0f); })) {
    gapShare_.assign(sz(n_), 0.0f);
    const int reach = std::max(1, static_cast<int>(std::lround(p_.gap_reach_deg / ring.resolution_deg)));
    for (int c = 0; c < n_; ++c) {
      const int centre = static_cast<int>(std::lround(c * step_ / ring.resolution_deg));
      int unseen = 0;
      for (int d = -reach; d <= reach; ++d) unseen += !ring.valid(wrapIndex(centre + d, ring.bins));
      gapShare_[sz(c)] = static_cast<float>(unseen) / static_cast<float>(2 * reach + 1);
    }
    gapScratch_.assign(sz(n_), 0.0);
  }
  blur_.assign(sz(p_.bins + 2 * kMaxBlurTaps + 1), 0.0f);
  horizonPx_ = centrePx_ = 0.0;
  tracked_ = 0;
  spreadPx2_ = 0.0;
  midOffset_ = 0;
  for (std::size_t i = 1; i < p_.offsets_px.size(); ++i)
    if (std::fabs(p_.offsets_px[i]) < std::fabs(p_.offsets_px[midOffset_])) midOffset_ = i;
  prepareCoarse(ring);
}

void HorizonMatcher::setRowFocalPx(double focal_px) {
  Estimator::setRowFocalPx(focal_px);  // (checks it)
  p_.row_focal_px = focal_px;
}

void HorizonMatcher::useBandOf(const HorizonMatcher* other) { shared_ = other; }

double HorizonMatcher::screen(const HorizonScan& scan) {
  if (scan.cols < 2 || scan.rows < 1) return -1e30;  // (no band: see score())
  std::fill(groupOn_.begin(), groupOn_.end(), 1);
  if (coarse_ != nullptr && shared_ == nullptr) integrate(scan);  // (buildColumnBoxes reads it then)
  buildColumnBoxes(scan);  // sums the band's rows too, unless another matcher's band is read
  double best = -1e30;
  for (const auto& h : hyps_) {
    scoreHypothesis(scan, h, centreRow_, centreRow_ + 1);
    best = std::max(best, static_cast<double>(*std::max_element(scoreF_.begin(), scoreF_.begin() + n_)));
  }
  return best;
}

bool HorizonMatcher::score(const HorizonScan& scan) {
  // A band without two columns (the horizon outside the image) has no geometry to build: it says
  // nothing.
  if (scan.cols < 2 || scan.rows < 1) return false;
  // Coarse to fine: the coarse pass first, on the band's rows summed once for both passes; its peaks
  // choose the magnifications the full model is evaluated for (groupOn_).
  if (coarse_ != nullptr) {
    if (shared_ == nullptr) integrate(scan);
    if (coarse_->coarsePass(scan, midOffset_))
      selectFine();
    else {  // (nothing correlated on the coarse pass: the full search decides)
      std::fill(groupOn_.begin(), groupOn_.end(), 1);
      std::fill(inWindow_.begin(), inWindow_.end(), 1);
    }
  }
  // The band's rows are summed on the way, or read from the owner of the band, who has
  // integrated this scan.
  buildColumnBoxes(scan);
  // Pass 1 (pre-screen): every hypothesis on the horizon row alone; keep the best few.
  const std::size_t rows = p_.ring_rows_px.size();
  const bool screen = p_.prescreen_keep > 0 && sz(p_.prescreen_keep) < hyps_.size();
  if (screen) {
    for (auto& h : hyps_) {
      scoreHypothesis(scan, h, centreRow_, centreRow_ + 1);
      h.screen = *std::max_element(scoreF_.begin(), scoreF_.begin() + n_);
    }
    std::partial_sort_copy(hyps_.begin(), hyps_.end(), kept_.begin(), kept_.end(),
                           [](const Hypothesis& a, const Hypothesis& b) { return a.screen > b.screen; });
  }
  const auto& chosen = screen ? kept_ : hyps_;
  // Pass 2: the whole template for the chosen hypotheses, combined per heading.
  std::fill(best_.begin(), best_.end(), 0.0);
  std::fill(hypTop_.begin(), hypTop_.end(), -std::numeric_limits<double>::infinity());  // not evaluated
  bool any = false;
  winner_ = 0;
  auto merge = [&](const Hypothesis& h) {
    scoreHypothesis(scan, h, 0, rows);
    std::copy(scoreF_.begin(), scoreF_.begin() + n_, score_.begin());
    // The hypothesis with the highest score anywhere is the one that wins at best_'s maximum.
    const double top = maxOf(score_.data(), n_);
    hypTop_[h.index] = top;
    hypTerms_[sz(static_cast<int>(h.index))] = static_cast<float>(terms_);
    hypUsable_[sz(static_cast<int>(h.index))] = fullW_ > 0.0 ? static_cast<float>(usableW_ / fullW_) : 0.0f;
    if (!any || top > hypTop_[winner_]) winner_ = h.index;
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
  };
  const std::size_t nOff = p_.offsets_px.size();
  if (p_.adaptive_offsets && !screen && nOff > 3) {
    // The three offsets around 0 for every warp; then, while the best fit sits at the outermost
    // offset evaluated, the next one out for that warp and its two neighbours (a horizon further
    // off than usual costs a few hypotheses, not a wider search on every frame).
    const std::size_t mid = midOffset_;  // (the offset nearest 0, or the tracked horizon)
    std::size_t lo = mid > 0 ? mid - 1 : 0, hi = std::min(mid + 1, nOff - 1);
    for (const auto& h : hyps_)
      if (h.index % nOff >= lo && h.index % nOff <= hi && groupOn_[h.index / nOff]) merge(h);
    const std::size_t groups = hyps_.size() / nOff;
    for (;;) {
      // (Only when the edge is strictly better than its inner neighbour: a view without vertical
      // structure fits every offset alike and goes no further.)
      const std::size_t wo = winner_ % nOff, wg = winner_ / nOff;
      std::size_t next = 0;
      if (wo == lo && lo > 0 && hypTop_[winner_] > hypTop_[winner_ + 1])
        next = --lo;
      else if (wo == hi && hi + 1 < nOff && hypTop_[winner_] > hypTop_[winner_ - 1])
        next = ++hi;
      else
        break;
      for (std::size_t g = wg > 0 ? wg - 1 : 0; g <= std::min(wg + 1, groups - 1); ++g)
        if (groupOn_[g]) merge(hyps_[g * nOff + next]);
    }
  } else {
    for (const auto& h : chosen)
      if (groupOn_[h.index / nOff]) merge(h);
  }
  if (coarse_ != nullptr && any) fillFromCoarse();
  const auto [lo, hi] = std::minmax_element(best_.begin(), best_.end());  // once per frame
  const bool informative = any && *hi > *lo;
  horizonPx_ = 0.0;
  quality_ = Quality{};
  if (informative) {
    refineHorizon();
    measureQuality();
  }
  return informative;
}

void HorizonMatcher::estimate(const HorizonScan& scan, HeadingLikelihood& out) {
  out.p.resize(sz(p_.bins));
  out.stamp_us = scan.stamp_us;
  const bool informative = score(scan);
  if (informative && !gapShare_.empty()) fillGaps();
  double blur = 0.0;
  if (informative)
    blur = std::hypot(p_.peak_blur_deg, p_.parallax_blur_deg * std::fabs(std::log2(hyps_[winner_].scale)));
  const auto [temperature, floor] = informative ? calibrated() : std::pair{p_.temperature, p_.uniform_floor};
  likelihoodFromScores(best_, informative, temperature, floor, out, blur, &blur_);
  out.horizon_offset_deg =
      informative ? static_cast<float>(kDegPerRad * std::atan(horizonPx_ / p_.row_focal_px)) : 0.0f;
  if (informative && p_.horizon_track_rate > 0.0 && out.confidence >= p_.horizon_track_confidence)
    trackHorizon(horizonPx_);
}

void HorizonMatcher::fillGaps() {
  // Where the ring has no data, a low score means nothing: those headings get the q-th quantile of
  // the scores where it has (a fit that good could be there), so a view that fits nowhere well
  // spreads over the gap while a clear peak elsewhere keeps its mass.
  std::size_t m = 0;
  for (int c = 0; c < n_; ++c)
    if (gapShare_[sz(c)] < 0.5f) gapScratch_[m++] = best_[sz(c)];
  if (m == 0) return;
  const auto k = static_cast<std::ptrdiff_t>(
      std::min(m - 1, static_cast<std::size_t>(p_.gap_quantile * static_cast<double>(m))));
  std::nth_element(gapScratch_.begin(), gapScratch_.begin() + k,
                   gapScratch_.begin() + static_cast<std::ptrdiff_t>(m));
  const double q = gapScratch_[sz(static_cast<int>(k))];
  for (int c = 0; c < n_; ++c)
    if (gapShare_[sz(c)] >= 0.5f) best_[sz(c)] = std::max(best_[sz(c)], q);
}

void likelihoodFromScores(const std::vector<double>& best, bool informative, double temperature,
                          double uniform_floor, HeadingLikelihood& out, double blur_sd_deg,
                          std::vector<float>* scratch) {
  const int n = static_cast<int>(best.size()), bins = out.bins();
  const double mx = informative ? maxOf(best.data(), n) : 0.0;
  // Scores live on n work bins; output bin k (centre k * 360 / bins) interpolates them with a
  // Catmull-Rom cubic, so a peak between two work bins stays between them (linear interpolation
  // would put every peak on a work bin: up to half a work bin of error).
  double sum = 0.0;
  const double ratio = static_cast<double>(n) / bins;
  // (a is in [0, n): its neighbours wrap at most once, without the division a modulo costs)
  auto at = [&](int i) { return best[sz(i < 0 ? i + n : i >= n ? i - n : i)]; };
  const double invT = 1.0 / temperature;  // (a product per bin, not a division)
  for (int k = 0; k < bins; ++k) {
    const double pos = k * ratio;
    const int a = static_cast<int>(pos);  // (pos >= 0: the floor)
    const double f = pos - a;
    const double p0 = at(a - 1), p1 = best[sz(a)], p2 = at(a + 1), p3 = at(a + 2);
    const double sc =
        p1 +
        0.5 * f * (p2 - p0 + f * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + f * (3.0 * (p1 - p2) + p3 - p0)));
    out.p[sz(k)] = informative ? static_cast<float>((sc - mx) * invT) : 0.0f;
  }
  expInPlace(out.p.data(), bins);  // (exp(0) = 1 exactly: a flat distribution stays flat)
  {
    double part[4] = {0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < bins; ++k) part[k & 3] += out.p[sz(k)];
    sum = (part[0] + part[1]) + (part[2] + part[3]);
  }
  const double binDeg = 360.0 / bins;
  if (blur_sd_deg > 0.2 * binDeg && scratch != nullptr) {
    // Circular Gaussian smoothing; the kernel's weights sum to one, so `sum` stays the total.
    const double sd = blur_sd_deg / binDeg;
    const int taps = std::min({kMaxBlurTaps, bins / 2 - 1, static_cast<int>(std::ceil(3.0 * sd))});
    if (scratch->size() < sz(bins + 2 * taps))
      throw std::logic_error("likelihoodFromScores: scratch too small");
    std::array<float, 2 * kMaxBlurTaps + 1> kern{};
    double ksum = 0.0;
    for (int d = -taps; d <= taps; ++d) ksum += std::exp(-0.5 * d * d / (sd * sd));
    for (int d = -taps; d <= taps; ++d)
      kern[sz(d + taps)] = static_cast<float>(std::exp(-0.5 * d * d / (sd * sd)) / ksum);
    float* pad = scratch->data();  // out.p with `taps` bins of the other end on either side
    std::copy_n(out.p.end() - taps, taps, pad);
    std::copy(out.p.begin(), out.p.end(), pad + taps);
    std::copy_n(out.p.begin(), taps, pad + taps + bins);
    // Tap by tap over all bins (the compiler vectorises this order); each bin still adds its taps
    // in the order d = 0, 1, ..., as a loop over the taps per bin would.
    float* o = out.p.data();
    std::fill(o, o + bins, 0.0f);
    for (int d = 0; d <= 2 * taps; ++d) {
      const float kd = kern[sz(d)];
      const float* src = pad + d;
      for (int k = 0; k < bins; ++k) o[k] += kd * src[k];
    }
  }
  const double floor = uniform_floor / bins;
  for (auto& x : out.p) x = static_cast<float>((1.0 - uniform_floor) * x / sum + floor);
  summarise(out);
}

}  // namespace natlm::heading
