// Mhkf: updates from symmetric field features with ambiguous identity.
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "natlm/core/angles.hpp"
#include "natlm/mhkf/feature_model.hpp"
#include "natlm/mhkf/mhkf.hpp"

namespace natlm::mhkf {

namespace {
bool valid(const FieldFeature& f, double max_range_m) {
  return std::isfinite(f.range_m) && std::isfinite(f.bearing_deg) && std::isfinite(f.range_sigma_m) &&
         std::isfinite(f.bearing_sigma_deg) && f.range_m > 0.0 && f.range_m <= max_range_m &&
         f.range_sigma_m >= 0.0 && f.bearing_sigma_deg >= 0.0;
}
}  // namespace

Status Mhkf::updateFeatures(std::span<const FieldFeature> features) {
  Status st;
  // Valid features only (a NaN or implausible one is rejected with a status, the rest still count).
  std::array<FieldFeature, kMaxFeaturesPerUpdate> buf{};
  std::size_t n_valid = 0;
  for (const FieldFeature& f : features) {
    if (!valid(f, params_.feature_max_range_m)) {
      st.flags |= kRejectedInput;
      ++diag_.rejected_inputs;
      continue;
    }
    if (n_valid < buf.size()) buf[n_valid++] = f;
  }
  const std::span<const FieldFeature> obs(buf.data(), n_valid);
  if (obs.empty()) return st;
  // Seeding needs two features, or one plus a fresh heading likelihood: a single false positive
  // alone would otherwise place every candidate (and the kept previous best still competes). The batch that seeded is not
  // applied again (the candidates were built from it; counting it twice would wipe out the kept
  // previous best before the next frames can vote).
  const bool fresh_modes = params_.use_heading && n_seed_modes_ > 0 &&
                           std::fabs(static_cast<double>(now_us_ - seed_modes_stamp_us_)) <= 2.0 * params_.heading_max_age_s * 1e6;
  if (needs_seed_ && (obs.size() >= 2 || fresh_modes)) {
    if (seedFrom(obs, keep_on_seed_)) {
      st.flags |= kReseeded;
      needs_seed_ = false;
      keep_on_seed_ = false;
      ++diag_.reseeds;
      st.flags |= condition().flags;
      return st;
    }
  }
  // Sequential updates, one observation at a time; each hypothesis picks its own association.
  double best_fit = 0.0;
  std::array<double, kCapacity> ll{};  // log-likelihood of this feature per hypothesis (challengers' score)
  for (const FieldFeature& f : obs) {
    double fit = 0.0;  // prior weight of the hypotheses this feature fits (inside the gate)
    const int n0 = n_;
    for (int i = 0; i < n0; ++i) {
      const double w = hyps_[static_cast<std::size_t>(i)].weight;
      if (updateOne(i, f, st, ll)) fit += w;
    }
    best_fit = std::max(best_fit, fit);
    scoreChallengers(ll);
    normalise();
  }
  if (best_fit < 0.5) st.flags |= kAllOutliers;
  // Fits when some feature fits the bulk of the weight; a burst of false features next to real
  // ones still fits, a kidnap (nothing fits, frame after frame) does not.
  noteFeatureFit(best_fit >= 0.5, obs.size() == 1, st);
  st.flags |= condition().flags;
  return st;
}

int Mhkf::updateOne(int i, const FieldFeature& f, Status& st, std::array<double, kCapacity>& ll) {
  Hypothesis& h = hyps_[static_cast<std::size_t>(i)];
  const FeatureModel model(params_, f);
  const double p_out = params_.feature_outlier_prob;
  const double outlier_density = model.outlierDensity();
  Association a1, a2;
  model.associate(h.mean, h.cov, a1, a2);
  if (!a1.valid || a1.d2 > params_.feature_gate_chi2) {
    h.weight *= p_out * outlier_density;
    ll[static_cast<std::size_t>(i)] = std::log(p_out * outlier_density);
    return 0;
  }
  // Spawn the alternative association when it is nearly as likely (the twin the first would lose).
  if (a2.valid && a2.d2 <= params_.feature_gate_chi2 && a2.likelihood >= params_.spawn_likelihood_ratio * a1.likelihood &&
      n_ < kCapacity) {
    Hypothesis& child = hyps_[static_cast<std::size_t>(n_++)];
    child = h;
    child.id = next_id_++;
    model.apply(child.mean, child.cov, a2);
    const double lc = (1.0 - p_out) * a2.likelihood + p_out * outlier_density;
    child.weight *= lc;
    ll[static_cast<std::size_t>(n_ - 1)] = std::log(lc);
    st.flags |= kSpawned;
    ++diag_.spawns;
  }
  model.apply(h.mean, h.cov, a1);
  const double l = (1.0 - p_out) * a1.likelihood + p_out * outlier_density;
  h.weight *= l;
  ll[static_cast<std::size_t>(i)] = std::log(l);
  return 1;
}

}  // namespace natlm::mhkf
