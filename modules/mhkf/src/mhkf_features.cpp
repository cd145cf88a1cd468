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
  rememberFeatures(obs);
  if (needs_seed_ && seedFromRecent(st)) return st;
  // Sequential updates, one observation at a time; each hypothesis picks its own association.
  const int inc = incumbentIndex();
  if (inc >= 0 && hyps_[static_cast<std::size_t>(inc)].id != tested_id_) {
    clearTests();
    tested_id_ = hyps_[static_cast<std::size_t>(inc)].id;
  }
  // The feature test's log-likelihood ratio of this frame: per feature log u - log l(output), u the
  // density of a feature nothing explains, l the output's (1 - p) N + p u with p the larger of
  // features.outlier_prob and the share of features the output did not explain in frames where it
  // explained some (those frames confirm it, so their unexplained features are clutter; a frame
  // where nothing fits may be a kidnap and teaches nothing).
  const double u = FeatureModel(params_, obs[0]).outlierDensity();
  const double p_cfg = params_.feature_outlier_prob;
  const double p_eff = std::max(p_cfg, outlier_share_);
  const bool settled = inc >= 0 && !haveChallengers();
  double batch_llr = 0.0;
  int inc_fits = 0;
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
    if (inc >= 0) {
      // Back from the weight's likelihood (outlier_prob) to the Gaussian term, then with p_eff.
      const double l_inc = ll[static_cast<std::size_t>(inc)];
      const bool fits = l_inc > std::log(p_cfg * u) + 1e-9;
      const double gauss =
          fits ? std::max(0.0, (std::exp(l_inc) - p_cfg * u) / std::max(1.0 - p_cfg, 1e-9)) : 0.0;
      batch_llr += std::log(u) - std::log((1.0 - p_eff) * gauss + p_eff * u);
      inc_fits += fits ? 1 : 0;
    }
    normalise();
  }
  if (best_fit < 0.5) st.flags |= kAllOutliers;
  if (settled && inc_fits > 0)
    for (std::size_t f = 0; f < obs.size(); ++f)
      outlier_share_ +=
          ((static_cast<int>(f) < inc_fits ? 0.0 : 1.0) - outlier_share_) / params_.outlier_window;
  if (inc >= 0) testFeatures(batch_llr);
  testChallengers(-std::log(p_eff));
  // Features that keep contradicting the output (a kidnap: nothing fits, frame after frame) re-seed;
  // a burst of false features next to real ones does not, the real ones restart the test.
  if (feature_off_llr_ >= params_.feature_llr_nats && !haveChallengers())
    requestReseed(Origin::kReseedFeatures, feature_off_llr_, st);
  st.flags |= condition().flags;
  return st;
}

bool Mhkf::seedFromRecent(Status& st) {
  // Seeding needs two features, or one plus a fresh heading likelihood: a single false positive
  // alone would otherwise place every candidate (and the kept previous best still competes). The
  // features are those seen since seeding was asked for (odometry carries the older ones into the
  // robot's frame), so two sightings a few frames apart give a two-landmark fix. The batch that
  // seeded is not applied again (the candidates were built from it; counting it twice would wipe
  // out the kept previous best before the next frames can vote).
  std::array<FieldFeature, kRecentFeatures> buf{};
  const int n = recentFeatures(seed_since_us_, buf);
  const bool fresh_modes =
      params_.use_heading && n_seed_modes_ > 0 &&
      std::fabs(static_cast<double>(now_us_ - seed_modes_stamp_us_)) <= 2.0 * params_.heading_max_age_s * 1e6;
  if (!(n >= 2 || (n >= 1 && fresh_modes))) return false;
  if (!seedFrom(std::span<const FieldFeature>(buf.data(), static_cast<std::size_t>(n)), keep_on_seed_))
    return false;
  st.flags |= kReseeded;
  needs_seed_ = false;
  keep_on_seed_ = false;
  ++diag_.reseeds;
  st.flags |= condition().flags;
  return true;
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
    if (!h.tentative) child.origin = Origin::kFeatureSpawn;  // (a challenger's child stays what it was)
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
