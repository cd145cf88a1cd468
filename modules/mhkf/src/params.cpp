#include "natlm/mhkf/params.hpp"

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>

#include "natlm/core/config.hpp"
#include "natlm/core/error.hpp"

namespace natlm::mhkf {

MhkfParams loadParams(const Config& cfg) {
  MhkfParams p;
  p.max_hypotheses = cfg.integer("max_hypotheses", 1, 12);

  const Config odo = cfg.section("odometry");
  p.odom_trans_sigma_per_m = odo.number("trans_sigma_per_m", 0.0, 1.0);
  p.odom_rot_sigma_per_rad = odo.number("rot_sigma_per_rad", 0.0, 1.0);
  p.odom_rot_sigma_per_m = odo.number("rot_sigma_per_m", 0.0, 2.0);
  p.process_xy_sigma_m_per_sqrt_s = odo.number("process_xy_sigma_m_per_sqrt_s", 0.0, 2.0);
  p.process_theta_sigma_deg_per_sqrt_s = odo.number("process_theta_sigma_deg_per_sqrt_s", 0.0, 90.0);
  p.missing_odom_xy_sigma_m_per_sqrt_s = odo.number("missing_xy_sigma_m_per_sqrt_s", 0.0, 5.0);
  p.missing_odom_theta_sigma_deg_per_sqrt_s = odo.number("missing_theta_sigma_deg_per_sqrt_s", 0.0, 360.0);

  const Config fe = cfg.section("features");
  p.feature_outlier_prob = fe.number("outlier_prob", 0.0, 0.9);
  p.feature_max_range_m = fe.number("max_range_m", 1.0, 30.0);
  p.feature_gate_chi2 = fe.number("gate_chi2", 1.0, 100.0);
  p.spawn_likelihood_ratio = fe.number("spawn_likelihood_ratio", 0.0, 1.0);
  p.min_range_sigma_m = fe.number("min_range_sigma_m", 0.001, 5.0);
  p.range_sigma_per_m = fe.number("range_sigma_per_m", 0.0, 1.0);
  p.min_bearing_sigma_deg = fe.number("min_bearing_sigma_deg", 0.01, 45.0);

  const Config he = cfg.section("heading");
  p.use_heading = he.boolean("use");
  p.heading_uniform_mix = he.number("uniform_mix", 0.01, 1.0);
  p.heading_max_multiplier = he.number("max_multiplier", 1.0, 1000.0);
  p.heading_model_sigma_deg = he.number("model_sigma_deg", 0.1, 90.0);
  p.heading_max_age_s = he.number("max_age_s", 0.0, 10.0);
  p.heading_ekf_min_confidence = he.number("ekf_min_confidence", 0.0, 1.0);
  p.heading_ekf_min_mass = he.number("ekf_min_mass", 0.0, 1.0);
  p.heading_ekf_gate_deg = he.number("ekf_gate_deg", 0.0, 180.0);
  p.heading_min_spread_deg = he.number("min_spread_deg", 0.1, 90.0);
  p.heading_seed_min_mass = he.number("seed_min_mass", 0.0, 1.0);

  const Config hy = cfg.section("hypotheses");
  p.merge_chi2 = hy.number("merge_chi2", 0.0, 50.0);
  p.prune_weight = hy.number("prune_weight", 0.0, 0.5);
  p.min_var_xy_m2 = hy.number("min_var_xy_m2", 1e-12, 1.0);
  p.min_var_theta_rad2 = hy.number("min_var_theta_rad2", 1e-12, 1.0);
  p.max_sigma_xy_m = hy.number("max_sigma_xy_m", 0.1, 20.0);

  const Config re = cfg.section("reseed");
  p.twin_llr_nats = re.number("twin_llr_nats", 0.1, 100.0);
  p.heading_llr_nats = re.number("heading_llr_nats", 0.1, 100.0);
  p.feature_llr_nats = re.number("feature_llr_nats", 0.1, 100.0);
  p.independent_s = re.number("independent_s", 0.0, 10.0);
  p.feature_memory_s = re.number("feature_memory_s", 0.0, 10.0);
  p.outlier_window = re.number("outlier_window", 1.0, 100000.0);
  p.reseed_keep_weight = re.number("keep_weight", 0.0, 0.5);
  p.verify_s = re.number("verify_s", 0.0, 10.0);
  p.verify_min_features = re.integer("verify_min_features", 0, 1000);
  p.verify_weight_ratio = re.number("verify_weight_ratio", 1.0, 1000.0);
  p.verify_ll_margin = re.number("verify_ll_margin", 0.0, 1000.0);
  p.verify_decisive_ll = re.number("verify_decisive_ll", 0.0, 1000.0);
  p.verify_heading_nats = re.number("verify_heading_nats", 0.0, 1000.0);
  p.verify_max_s = re.number("verify_max_s", 0.0, 60.0);
  p.seed_sigma_xy_m = re.number("sigma_xy_m", 0.01, 5.0);
  p.seed_sigma_theta_deg = re.number("sigma_theta_deg", 0.1, 90.0);
  p.seed_blind_sigma_theta_deg = re.number("blind_sigma_theta_deg", 0.1, 90.0);

  const Config po = cfg.section("pose_candidates");
  p.pose_outlier_prob = po.number("outlier_prob", 0.0, 0.9);
  p.pose_gate_chi2 = po.number("gate_chi2", 1.0, 100.0);
  p.pose_spawn_min_weight = po.number("spawn_min_weight", 0.0, 1.0);
  p.pose_min_sigma_xy_m = po.number("min_sigma_xy_m", 0.001, 5.0);
  p.pose_min_sigma_theta_deg = po.number("min_sigma_theta_deg", 0.01, 90.0);

  const Config fi = cfg.section("field");
  p.field_length_m = fi.number("length_m", 1.0, 30.0);
  p.field_width_m = fi.number("width_m", 1.0, 20.0);
  p.field_margin_m = fi.number("margin_m", 0.0, 5.0);
  p.landmarks = FieldLandmarks::fromConfig(fi.section("landmarks"));

  const Config su = cfg.section("surround");
  const std::string mode = su.string("mode");
  p.use_ring_distances = su.boolean("use_ring_distances");
  try {
    // Both keys may be written; the one the mode does not use is still checked.
    if (mode == "constant") {
      p.surround = SurroundDistance::constant(su.number("distance_m", 0.5, 1000.0));
      if (su.has("distances_m")) (void)su.numbers("distances_m");
    } else if (mode == "table") {
      p.surround = SurroundDistance::table(su.numbers("distances_m"));
      if (su.has("distance_m")) (void)su.number("distance_m", 0.5, 1000.0);
    } else {
      throw ConfigError(cfg.origin() + ": surround.mode must be 'constant' or 'table', got '" + mode + "'");
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(cfg.origin() + ": surround: " + e.what());
  }
  cfg.rejectUnknownKeys();
  return p;
}

std::string describeSurround(const SurroundDistance& s) {
  char buf[128];
  if (s.isConstant()) {
    std::snprintf(buf, sizeof buf, "constant %.2f m", s.distanceAt(0.0));
    return buf;
  }
  double lo = 1e300, hi = 0.0;
  const int n = s.bins();
  for (int k = 0; k < n; ++k) {
    const double d = s.distanceAt(360.0 * k / n);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  std::snprintf(buf, sizeof buf, "table of %d bins, %.2f..%.2f m", n, lo, hi);
  return buf;
}

std::string applyRingDistances(MhkfParams& p, std::span<const float> ring_distance_m) {
  const std::string configured = describeSurround(p.surround);
  if (!p.use_ring_distances)
    return "centre-heading model: configured, " + configured + " (surround.use_ring_distances: 0)";
  int known = 0;
  SurroundDistance s = SurroundDistance::fromRing(ring_distance_m, p.surround, &known);
  if (known == 0)
    return "centre-heading model: configured, " + configured + " (the ring knows no distances)";
  p.surround = std::move(s);
  return "centre-heading model: the ring's distances, " + std::to_string(known) + " of " +
         std::to_string(ring_distance_m.size()) + " bins known (" + describeSurround(p.surround) +
         "; unknown bins: configured " + configured + ")";
}

}  // namespace natlm::mhkf
