// Mhkf: challengers and their verification. An automatic re-seed (mhkf_symmetry.cpp) or a
// relocalisation adds hypotheses that compete in every update but do not become the output until
// they have been verified against several cycles of features and heading likelihoods:
//
//   - the incumbent (the heaviest verified hypothesis) stays the output and keeps at least
//     keep_weight, so a run of wrong heading likelihoods cannot prune it within a few frames;
//   - each challenger sums, per feature, log l(challenger) - log l(incumbent): it must explain what
//     the robot sees about as well as the incumbent (verify_ll_margin), and outweigh it clearly
//     (verify_weight_ratio) for verify_s, or explain the features decisively better (a kidnap);
//   - the heading must support it: its summed log multiplier (evidence against a uniform
//     centre-heading) reaches verify_heading_nats;
//   - a challenger that explains the features clearly worse, that the feature test or the heading
//     contradicts as it contradicted the output, or that is not verified within verify_max_s, is
//     dropped.
//
// Why: features at sparse places fit many poses, and the centre-heading (source report, 3.1) is the
// same along a whole line of poses (parallax), so a seed from one frame can land metres away while
// the heading likelihood keeps approving it; the heading may also be confidently wrong for seconds
// (occlusion). The mirrored twin needs none of this: it explains the features exactly as the output
// does, so the heading's sequential test alone decides it (mhkf_symmetry.cpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

int Mhkf::incumbentIndex() const {
  int b = -1;
  for (int i = 0; i < n_; ++i) {
    const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (!h.tentative && (b < 0 || h.weight > hyps_[static_cast<std::size_t>(b)].weight)) b = i;
  }
  return b;
}

bool Mhkf::haveChallengers() const {
  for (int i = 0; i < n_; ++i)
    if (hyps_[static_cast<std::size_t>(i)].tentative) return true;
  return false;
}

void Mhkf::scoreChallengers(const std::array<double, kCapacity>& ll) {
  const int inc = incumbentIndex();
  if (inc < 0) return;
  const double l_inc = ll[static_cast<std::size_t>(inc)];
  // Outside the gate a feature scores exactly log(p_out u) (mhkf_features.cpp).
  const double l_outlier =
      std::log(params_.feature_outlier_prob / (params_.feature_max_range_m * 2.0 * std::numbers::pi));
  for (int i = 0; i < n_; ++i) {
    Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (!h.tentative) continue;
    h.rel_feature_ll += ll[static_cast<std::size_t>(i)] - l_inc;
    h.frame_llr += l_outlier - std::log(params_.feature_outlier_prob) -
                   ll[static_cast<std::size_t>(i)];  // log u - log l
    ++h.feature_updates;
    if (ll[static_cast<std::size_t>(i)] > l_outlier + 1e-9) ++h.feature_fits;
  }
}

void Mhkf::testChallengers(double max_frame_llr) {
  // Each challenger faces the output's feature test (mhkf_symmetry.cpp) on the frames since its
  // birth: one the features contradict as clearly as they contradicted the output is dropped, so
  // that a seed from a few frames that was wrong does not hold up the next one.
  for (int i = 0; i < n_; ++i) {
    Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (!h.tentative) continue;
    h.contra_llr = std::max(0.0, h.contra_llr + std::min(h.frame_llr, max_frame_llr));
    h.frame_llr = 0.0;
  }
}

void Mhkf::verifyChallengers(Status& st) {
  const int inc = incumbentIndex();
  if (inc < 0) {
    // Nothing verified is left (all were dropped): the challengers are all there is.
    for (int i = 0; i < n_; ++i) hyps_[static_cast<std::size_t>(i)].tentative = false;
    return;
  }
  // Drop the challengers that explain the features clearly worse or waited too long.
  for (int i = 0; i < n_;) {
    const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    const double age_s = static_cast<double>(now_us_ - h.born_us) * 1e-6;
    // (The challenger's own feature test drops it only while it has not shown that it fits: one that
    // did may be right and still converging, its gate tighter than its error.)
    const bool contradicted =
        (h.contra_llr >= params_.feature_llr_nats && h.feature_fits < params_.verify_min_features) ||
        h.heading_ll <= -params_.heading_llr_nats;
    if (h.tentative && (h.rel_feature_ll < -2.0 * params_.verify_ll_margin || age_s > params_.verify_max_s ||
                        contradicted)) {
      hyps_[static_cast<std::size_t>(i)] = hyps_[static_cast<std::size_t>(--n_)];
      ++diag_.rejected_challengers;
      continue;
    }
    ++i;
  }
  // Only the heaviest challenger can pass, and only when it stands out from every other hypothesis
  // (incumbent and fellow challengers): a single sparse feature fits many poses equally well.
  int c = -1;
  for (int i = 0; i < n_; ++i) {
    const Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
    if (h.tentative && (c < 0 || h.weight > hyps_[static_cast<std::size_t>(c)].weight)) c = i;
  }
  if (c < 0) {
    contradiction_ = Origin::kStart;
    return;
  }
  Hypothesis& h = hyps_[static_cast<std::size_t>(c)];
  // Without heading likelihoods nothing can tell a challenger from its mirrored twin: it need only
  // stand out from the others (the output is then one of the two, as in the symmetric baseline).
  const int twin = params_.use_heading ? -1 : twinIndex(c);
  double w_other = 0.0;
  for (int i = 0; i < n_; ++i)
    if (i != c && i != twin) w_other = std::max(w_other, hyps_[static_cast<std::size_t>(i)].weight);
  const double age_s = static_cast<double>(now_us_ - h.born_us) * 1e-6;
  // It must fit features itself, not only be no worse than an incumbent that fits none (a kidnap).
  const bool leads =
      h.weight >= params_.verify_weight_ratio * w_other && h.feature_fits >= params_.verify_min_features;
  // The heading must agree with it, not merely disagree with the incumbent (a likelihood that is
  // wrong for a while, occlusion, rates both low, and the weights alone would then drift), and it
  // must prefer it to the incumbent: where features are sparse or cluttered a pose built from a
  // few of them, on the same centre-heading line (parallax), is confirmed by chance fits.
  const bool heading_ok = !params_.use_heading || h.heading_ll >= params_.verify_heading_nats;
  // Decisive: the features say the incumbent is wrong (a kidnap) and this one is the clear answer
  // (no need to wait verify_s); the heading still has to agree, since after a drift or a kidnap
  // one feature at a time fits a whole family of poses.
  const bool decisive = h.rel_feature_ll >= params_.verify_decisive_ll && heading_ok;
  const bool earned =
      age_s >= params_.verify_s && heading_ok && h.rel_feature_ll >= -params_.verify_ll_margin;
  if (leads && (decisive || earned)) {
    h.tentative = false;
    st.flags |= kConfirmed;
    ++diag_.confirmed_challengers;
  }
  // The contradiction is settled once none of its challengers waits any more.
  bool waiting = false;
  for (int i = 0; i < n_; ++i)
    waiting = waiting || (hyps_[static_cast<std::size_t>(i)].tentative &&
                          hyps_[static_cast<std::size_t>(i)].origin == contradiction_);
  if (!waiting) contradiction_ = Origin::kStart;
  normalise();
}

void Mhkf::protectIncumbent() {
  if (!haveChallengers()) return;
  const int inc = incumbentIndex();
  if (inc < 0) return;
  normalise();
  Hypothesis& b = hyps_[static_cast<std::size_t>(inc)];
  const double floor_w = params_.reseed_keep_weight;
  if (b.weight >= floor_w || b.weight >= 1.0) return;
  const double scale = (1.0 - floor_w) / (1.0 - b.weight);
  for (int i = 0; i < n_; ++i) hyps_[static_cast<std::size_t>(i)].weight *= scale;
  b.weight = floor_w;
}

}  // namespace natlm::mhkf
