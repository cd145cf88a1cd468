// The default estimator's correlation of one hypothesis: each template row's line against every
// ring window, rigid or in sliding parts. See horizon_matcher.hpp and docs/heading.md ("Speed",
// "Sliding parts").
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "natlm/heading/correlation_kernel.hpp"
#include "natlm/heading/fast_math.hpp"
#include "natlm/heading/horizon_matcher.hpp"

namespace natlm::heading {
namespace {
constexpr int kY = 0, kU = 1, kV = 2, kG = 3;
constexpr float kChromaFloorY = 16.0f;  // the brightness below which chroma is not scaled up further
inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

// q[0] + ... + q[n - 1], eight at a time with SSE2.
std::int32_t sumOf(const std::int16_t* q, int n) {
  int i = 0;
  std::int32_t sum = 0;
#if defined(__SSE2__)
  __m128i acc = _mm_setzero_si128();
  const __m128i ones = _mm_set1_epi16(1);
  for (; i + 8 <= n; i += 8)
    acc = _mm_add_epi32(acc, _mm_madd_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q + i)), ones));
  alignas(16) std::int32_t lanes[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes), acc);
  sum = lanes[0] + lanes[1] + lanes[2] + lanes[3];
#endif
  for (; i < n; ++i) sum += q[i];
  return sum;
}

// score[c] -= the chroma and contrast penalties of one template row at shift c, for c < n
// (Params::mean_weight, Params::contrast_weight), and s1[c], s2[c] += the row's brightness log-ratio
// and its square for addBrightnessPenalty: one pass for all terms. A channel whose contrast is not
// compared has t.active 0 (its lnInv may be any readable array). __restrict: with three outputs the
// compiler would need more run-time alias checks than it makes, and would not vectorise.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void addRowPenalty(const PenaltyTerms& t, const float* __restrict lnYm, const float* __restrict um,
                   const float* __restrict vm, const float* __restrict lnInvY, const float* __restrict lnInvU,
                   const float* __restrict lnInvV, int n, float* __restrict score, float* __restrict s1,
                   float* __restrict s2) {
  const PenaltyTerms e = t;  // (a local: the stores below cannot alias it)
  for (int c = 0; c < n; ++c) {
    // An exposure gain g multiplies Y, U - 128, V - 128 and every std by g: the chroma is compared
    // relative to the brightness, each contrast against the row's brightness ratio dl.
    const float du = e.u - um[c], dv = e.v - vm[c], dl = e.lnY - lnYm[c];
    const float dy = (e.lnStd[0] + lnInvY[c] - dl) * e.active[0],
                dcu = (e.lnStd[1] + lnInvU[c] - dl) * e.active[1],
                dcv = (e.lnStd[2] + lnInvV[c] - dl) * e.active[2];
    score[c] -= e.mean_w * std::min((du * du + dv * dv) * e.chroma_il2, e.mean_cap) +
                e.contrast_w * (std::min(dy * dy * e.contrast_il2, e.contrast_cap) +
                                std::min(dcu * dcu * e.contrast_il2, e.contrast_cap) +
                                std::min(dcv * dcv * e.contrast_il2, e.contrast_cap));
    s1[c] += dl;
    s2[c] += dl * dl;
  }
}

// score[c] -= w * min(sum_k (dl_k - m)^2 * il2 + rows * m^2 * gil2, rows * cap), m = s1[c] / rows, from
// the rows' brightness log-ratios dl_k (s1 their sum, s2 the sum of their squares): the vertical
// profile of brightness must agree, a common exposure gain costs only by the looser gain tolerance.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
void addBrightnessPenalty(const float* s1, const float* s2, int n, float rows, float w, float il2, float gil2,
                          float cap, float* score) {
  const float inv = 1.0f / rows, top = rows * cap;
  for (int c = 0; c < n; ++c) {
    const float m = s1[c] * inv, resid = std::max(s2[c] - s1[c] * m, 0.0f);
    score[c] -= w * std::min(resid * il2 + rows * m * m * gil2, top);
  }
}

}  // namespace

void HorizonMatcher::correlatePart(const Channel& ring, const std::vector<float>& l, int b0, int b1,
                                   double weight, double minStd) {
  // One pass for the weighted moments (centred on 128: float keeps them exact enough).
  float sw = 0.0f, m1 = 0.0f, m2 = 0.0f;
  for (int j = b0; j <= b1; ++j) {
    const float a = lineW_[sz(j)], x = l[sz(j)] - 128.0f;
    sw += a;
    m1 += a * x;
    m2 += a * x * x;
  }
  correlateMoments(ring, l, b0, b1, weight, minStd, momentsOf(sw, m1, m2, minStd));
}

HorizonMatcher::Moments HorizonMatcher::momentsOf(float sw, float m1, float m2, double minStd) {
  Moments mo;
  const double w = sw;
  if (w < 1.0) return mo;
  mo.mu = 128.0 + m1 / w;
  mo.var = std::max(0.0, static_cast<double>(m2) - static_cast<double>(m1) * m1 / w);
  mo.informative = std::sqrt(mo.var / w) >= minStd;  // a flat channel says nothing
  mo.k = 1.0 / std::sqrt(mo.var * w);
  return mo;
}

void HorizonMatcher::correlateColours(std::size_t k) {
  // correlatePart for Y, U and V over the whole visible span, their moments summed by sampleLine:
  // the same sums in the same order as three passes of correlatePart, in one.
  constexpr int kColours = 3;
  const float sw = lineSw_;
  const auto& m1 = lineM1_;
  const auto& m2 = lineM2_;
  // The three channels' statistics first: their chains of divisions and square roots overlap
  // instead of each waiting behind the previous channel's correlation.
  Moments mo[kColours];
  for (int c = 0; c < kColours; ++c) mo[c] = momentsOf(sw, m1[sz(c)], m2[sz(c)], p_.min_contrast);
  RowStats st;
  bool any = false;
  for (int c = 0; c < kColours; ++c) {
    WindowStats used;
    if (p_.channel_weight[sz(c)] > 0.0)
      used = correlateMoments(ring_[k * kChannels + sz(c)], line_[sz(c)], a0_, a1_, p_.channel_weight[sz(c)],
                              p_.min_contrast, mo[c]);
    any |= used.inv != nullptr;
    terms_ += used.inv != nullptr ? 1 : 0;
    st.mean[c] = 128.0f + m1[sz(c)] / sw;
    // A channel that did not correlate (flat) has no contrast to compare: zeros, no penalty.
    if (used.inv != nullptr) st.lnInv[c] = used.lnInv;
  }
  // The four logarithms the row's terms need (each channel's variance, the brightness), side by side
  // so that the compiler takes them in one vector.
  float in[4], out[4];
  for (int c = 0; c < kColours; ++c) in[c] = std::max(m2[sz(c)] - m1[sz(c)] * m1[sz(c)] / sw, 1e-6f) / sw;
  in[3] = std::max(st.mean[0], 1.0f);
  for (int i = 0; i < 4; ++i) out[i] = fastLn(in[i]);
  for (int c = 0; c < kColours; ++c) st.lnStd[c] = st.lnInv[c] != nullptr ? 0.5f * out[c] : 0.0f;
  st.lnY = out[3];
  // (a line without contrast says nothing, its mean colour neither)
  if (any && (penalty_.mean_w > 0.0f || penalty_.contrast_w > 0.0f)) rowPenalty(k, st);
}

void HorizonMatcher::rowPenalty(std::size_t k, const RowStats& st) {
  // The ring windows' means (brightness as its logarithm), tabulated per span like their 1 / std.
  const WindowMeans m = windowMeansOf(k, pad_ + jmin_ + a0_, a1_ - a0_ + 1);
  PenaltyTerms t = penalty_;
  const float rel = 128.0f / std::max(st.mean[0], kChromaFloorY);
  t.lnY = st.lnY;
  t.u = (st.mean[1] - 128.0f) * rel;
  t.v = (st.mean[2] - 128.0f) * rel;
  for (int c = 0; c < 3; ++c) {
    t.lnStd[c] = st.lnStd[c];
    t.active[c] = st.lnInv[sz(c)] != nullptr ? 1.0f : 0.0f;  // (an inactive channel reads zeros)
  }
  addRowPenalty(t, m.lnY, m.u, m.v, st.lnInv[0] ? st.lnInv[0] : zeros_.data(),
                st.lnInv[1] ? st.lnInv[1] : zeros_.data(), st.lnInv[2] ? st.lnInv[2] : zeros_.data(), n_,
                scoreF_.data(), lumaSum_.data(), lumaSum2_.data());
  ++lumaRows_;
}

HorizonMatcher::WindowStats HorizonMatcher::correlateMoments(const Channel& ring, const std::vector<float>& l,
                                                             int b0, int b1, double weight, double minStd,
                                                             const Moments& mo) {
  // Zero-mean normalised correlation of the weighted line part with every ring window:
  // zncc[c] = sum_j a_j (l_j - mean_l) r_{c+j} / (|l - mean_l|_a * sqrt(sum a * var_r(c))).
  if (!mo.informative) return {};  // (no weight, or a flat channel: it says nothing)
  const double var = mo.var, k = mo.k;
  const float muF = static_cast<float>(mo.mu);
  if (!p_.fixed_point)  // (the fixed-point path weights and centres the line as it packs it)
    for (int j = b0; j <= b1; ++j) lz_[sz(j)] = lineW_[sz(j)] * (l[sz(j)] - muF);
  const int span = b1 - b0 + 1;
  const int first = pad_ + jmin_ + b0;  // ring index of line sample b0 at shift 0
  // 1 / std of every ring window, tabulated per span (the same for every frame).
  const WindowStats cache = windowStats(sz(static_cast<int>(&ring - ring_.data())), first, span, minStd);
  const float kw = static_cast<float>(weight * k), fl = static_cast<float>(-weight);  // (zncc >= -1)
  float kq = 0.0f;
  if (p_.fixed_point) {  // the sums come out in units of s * kRingOne
    // |lz|^2 = sum a^2 (l - mu)^2 <= sum a (l - mu)^2 = var, as the weights a are at most 1.
    const float s = packWeightedLine(lineW_.data() + b0, l.data() + b0, muF, span,
                                     static_cast<float>(1.001 * std::sqrt(var)) + 1e-6f, lzFixed_.data());
    kq = s > 0.0f ? static_cast<float>(weight * k / (static_cast<double>(s) * kRingOne)) : 0.0f;
  }
  if (partScore_.empty() || span < 5 * p_.parts) {  // one rigid template
    if (p_.fixed_point)
      correlateFixedAndAccumulate(isa_, lzFixed_.data(), span, ring.pairs.data() + first, n_, cache.inv, kq,
                                  fl, scoreF_.data());
    else
      correlateAndAccumulate(isa_, lz_.data() + b0, span, ring.r.data() + first, n_, cache.inv, kw, fl,
                             scoreF_.data());
    return cache;
  }
  // Parts: part q's share of the correlation, lz over its samples against the ring window centred on
  // the whole window's mean (the whole line's lz sums to 0, so the parts' shares add up to the rigid
  // score; a part's own lz does not, hence the mean term taken off). Part edges fall on even samples:
  // the fixed-point kernel reads samples in pairs. The middle part, which never slides, goes straight
  // into scoreF_; combineParts() adds the others at their best slides.
  const int anchor = p_.parts / 2;
  std::int32_t others = 0;  // the fixed-point line sums to exactly 0: the middle part's sum is -others
  for (int pass = 0; pass < p_.parts; ++pass) {
    const int q = pass + 1 == p_.parts ? anchor : pass < anchor ? pass : pass + 1;  // the middle one last
    const int o0 = (q * span / p_.parts) & ~1,
              o1 = q + 1 == p_.parts ? span : ((q + 1) * span / p_.parts) & ~1;
    float* out = q == anchor ? scoreF_.data() : partScore_.data() + sz(q) * partStride_ + partPad_;
    if (p_.fixed_point) {
      std::int32_t sum = -others;
      if (q != anchor) {
        sum = sumOf(lzFixed_.data() + o0, o1 - o0);
        others += sum;
      }
      correlateFixedAndAccumulateLess(isa_, lzFixed_.data() + o0, o1 - o0, ring.pairs.data() + first + o0, n_,
                                      cache.inv, kq, cache.mi,
                                      kq * static_cast<float>(sum) * static_cast<float>(kRingOne), out);
    } else {
      float sum = 0.0f;
      for (int j = b0 + o0; j < b0 + o1; ++j) sum += lz_[sz(j)];
      correlateAndAccumulateLess(isa_, lz_.data() + b0 + o0, o1 - o0, ring.r.data() + first + o0, n_,
                                 cache.inv, kw, cache.mi, kw * sum, out);
    }
  }
  return cache;
}

void HorizonMatcher::combineParts() {
  // The middle part stays where the hypothesis puts it (correlateMoments added it to scoreF_); each
  // other part takes its best score within +-slackBins_ work bins (circularly).
  const int d = slackBins_, anchor = p_.parts / 2;
  constexpr int kStep = 8;  // fixed-length inner loops: the compiler vectorises them
  const int blocks = (n_ + kStep - 1) / kStep;
  float* score = scoreF_.data();
  for (int q = 0; q < p_.parts; ++q) {
    if (q == anchor) continue;  // (already in scoreF_)
    float* ps = partScore_.data() + sz(q) * partStride_ + partPad_;
    for (int i = 1; i <= d; ++i) {  // the circular wrap
      ps[-i] = ps[n_ - i];
      ps[n_ - 1 + i] = ps[i - 1];
    }
    if (d == 1) {  // (the shipped slack: one pass)
      for (int c = 0; c < blocks * kStep; ++c) score[c] += std::max(std::max(ps[c - 1], ps[c]), ps[c + 1]);
      continue;
    }
    for (int b = 0; b < blocks; ++b) {
      float m[kStep];
      for (int t = 0; t < kStep; ++t) m[t] = ps[b * kStep + t - d];
      for (int e = 1 - d; e <= d; ++e)
        for (int t = 0; t < kStep; ++t) m[t] = std::max(m[t], ps[b * kStep + t + e]);
      for (int t = 0; t < kStep; ++t) score[b * kStep + t] += m[t];
    }
  }
}

void HorizonMatcher::scoreHypothesis(const HorizonScan& scan, const Hypothesis& h, std::size_t rowBegin,
                                     std::size_t rowEnd) {
  std::fill(scoreF_.begin(), scoreF_.begin() + n_, 0.0f);
  std::fill(partScore_.begin(), partScore_.end(), 0.0f);  // (empty with one rigid template)
  std::fill(lumaSum_.begin(), lumaSum_.end(), 0.0f);
  std::fill(lumaSum2_.begin(), lumaSum2_.end(), 0.0f);
  lumaRows_ = 0;
  terms_ = 0;
  usableW_ = fullW_ = 0.0;
  for (std::size_t k = rowBegin; k < rowEnd; ++k) {
    const bool seen = sampleLine(scan, h, k);
    fullW_ += geom_[h.index].wfull;  // (sampleLine made the geometry current)
    if (!seen) continue;
    usableW_ += wsum_;
    correlateColours(k);              // Y, U and V in one pass
    if (p_.channel_weight[kG] > 0.0)  // a channel switched off costs nothing
      correlatePart(ring_[k * kChannels + kG], line_[kG], a0_, a1_, p_.channel_weight[kG],
                    0.25 * p_.min_contrast);
  }
  if (lumaRows_ > 0 && penalty_.mean_w > 0.0f)
    addBrightnessPenalty(lumaSum_.data(), lumaSum2_.data(), n_, static_cast<float>(lumaRows_),
                         penalty_.mean_w, penalty_.luma_il2, penalty_.gain_il2, penalty_.mean_cap,
                         scoreF_.data());
  if (!partScore_.empty()) combineParts();
}

}  // namespace natlm::heading
