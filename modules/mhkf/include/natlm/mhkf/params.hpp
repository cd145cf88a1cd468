#pragma once
// Parameters of the multi-hypothesis Kalman filter (config/mhkf.yml; docs/mhkf.md explains each).
#include <span>
#include <string>

#include "natlm/mhkf/field_model.hpp"
#include "natlm/mhkf/surround_distance.hpp"

namespace natlm {
class Config;
}

namespace natlm::mhkf {

struct MhkfParams {
  int max_hypotheses = 12;  ///< kept after every update, [1, 12]

  // Prediction: noise that grows with motion (sigma per metre / radian moved) and with time.
  double odom_trans_sigma_per_m = 0.10;        ///< translation sigma per metre walked, m/m
  double odom_rot_sigma_per_rad = 0.10;        ///< rotation sigma per radian turned, rad/rad
  double odom_rot_sigma_per_m = 0.05;          ///< rotation sigma per metre walked, rad/m
  double process_xy_sigma_m_per_sqrt_s = 0.02; ///< random walk of position, m/sqrt(s)
  double process_theta_sigma_deg_per_sqrt_s = 1.0;   ///< random walk of heading, deg/sqrt(s)
  double missing_odom_xy_sigma_m_per_sqrt_s = 0.30;  ///< when odometry is missing/rejected, m/sqrt(s)
  double missing_odom_theta_sigma_deg_per_sqrt_s = 30.0;  ///< idem for heading, deg/sqrt(s)

  // Field features.
  double feature_outlier_prob = 0.10;   ///< share of false or mis-measured features, [0, 0.9]
  double feature_max_range_m = 10.0;    ///< range of the uniform outlier density, metres
  double feature_gate_chi2 = 13.8;      ///< Mahalanobis^2 beyond which a feature does not update (2 dof)
  double spawn_likelihood_ratio = 0.3;  ///< second association at least this likely -> spawn, [0, 1]
  double min_range_sigma_m = 0.05;      ///< floor of the stated range sigma, metres
  double range_sigma_per_m = 0.05;      ///< added range sigma per metre of range, m/m
  double min_bearing_sigma_deg = 1.0;   ///< floor of the stated bearing sigma, degrees

  // Heading likelihood (centre-heading).
  bool use_heading = true;              ///< false: ignore heading likelihoods (the symmetric baseline)
  double heading_uniform_mix = 0.2;     ///< weight of a uniform term mixed into the likelihood, [0.01, 1]
  double heading_max_multiplier = 5.0;  ///< cap of one frame's weight multiplier, >= 1
  double heading_model_sigma_deg = 5.0; ///< error of the centre-heading model (surroundings), degrees
  double heading_max_age_s = 0.3;       ///< a likelihood older than this is ignored (stale), seconds
  double heading_ekf_min_confidence = 0.2;  ///< confidence needed for an EKF update of the state
  double heading_ekf_min_mass = 0.5;    ///< mass of the top mode needed for an EKF update
  double heading_ekf_gate_deg = 20.0;   ///< mode within this of the prediction to update, degrees
  double heading_min_spread_deg = 2.0;  ///< floor of a mode's spread used as measurement sigma
  double heading_seed_min_mass = 0.15;  ///< modes with at least this mass seed hypotheses

  // Pose candidates (relocalisation from the surroundings, updatePoseCandidates).
  double pose_outlier_prob = 0.2;       ///< share of wrong candidate sets, [0, 0.9]
  double pose_gate_chi2 = 16.3;         ///< Mahalanobis^2 beyond which a candidate does not update (3 dof)
  double pose_spawn_min_weight = 0.3;   ///< an unexplained candidate this heavy becomes a challenger, [0, 1]
  double pose_min_sigma_xy_m = 0.05;    ///< floor of a candidate's position sigma, metres
  double pose_min_sigma_theta_deg = 1.0;  ///< floor of its heading sigma, degrees

  // Hypothesis management.
  double merge_chi2 = 2.0;          ///< Mahalanobis^2 between means (summed covariances) to merge
  double prune_weight = 1e-4;       ///< hypotheses lighter than this (after normalising) are dropped
  double min_var_xy_m2 = 1e-6;      ///< eigenvalue floor when repairing a covariance, m^2
  double min_var_theta_rad2 = 1e-6; ///< eigenvalue floor for heading, rad^2
  double max_sigma_xy_m = 4.0;      ///< covariance cap (a lost hypothesis stays linearisable), metres

  // Sequential tests (docs/mhkf.md, "Noticing a contradiction"): accumulated log-likelihood ratios
  // against the output, each restarted at zero when the evidence favours the output (CUSUM).
  double twin_llr_nats = 3.0;     ///< heading: the mirrored twin outweighs the output at this, nats
  double heading_llr_nats = 3.0;  ///< heading: "the pose is elsewhere" at this re-seeds, nats
  double feature_llr_nats = 6.0;  ///< features: idem, nats
  double independent_s = 0.3;     ///< observations closer than this share their evidence, seconds
  double feature_memory_s = 2.0;  ///< recent features this old at most seed the challengers, seconds
  double outlier_window = 200.0;  ///< features over which the share the output does not explain is estimated
  // Challengers (re-seed candidates, relocalisation candidates) and their verification.
  double reseed_keep_weight = 0.05;  ///< floor of the incumbent's weight while challengers are verified
  double verify_s = 0.5;            ///< a challenger is verified after this long at the earliest, seconds
  int verify_min_features = 3;      ///< ... and after at least this many features fitted it (in the gate)
  double verify_weight_ratio = 3.0; ///< ... when it outweighs the incumbent this many times
  double verify_ll_margin = 3.0;    ///< ... and explains the features at most this much worse (nats)
  double verify_decisive_ll = 12.0; ///< explains the features this much better (nats): verified at once
  double verify_heading_nats = 2.0;  ///< heading evidence for it against uniform needed (with heading), nats
  double verify_max_s = 2.0;         ///< not verified after this long: dropped, seconds
  double seed_sigma_xy_m = 0.25;    ///< sigma of a hypothesis seeded from a feature, metres
  double seed_sigma_theta_deg = 8.0;  ///< ... with a heading from a confident mode, degrees
  double seed_blind_sigma_theta_deg = 25.0;  ///< ... with a heading guessed on a 45-degree grid
  double field_length_m = 9.0, field_width_m = 6.0;  ///< the field, metres
  double field_margin_m = 0.7;      ///< how far outside the lines a seed may lie, metres

  FieldLandmarks landmarks = FieldLandmarks::splDefault();
  SurroundDistance surround = SurroundDistance::constant(8.0);
  /// surround.use_ring_distances: a ring that knows distances replaces `surround` (applyRingDistances)
  bool use_ring_distances = true;
};

/// Reads every key (a missing or out-of-range one throws ConfigError naming it).
MhkfParams loadParams(const Config& cfg);

/// The centre-heading model for a filter that runs with a ring (from config or from the
/// ring's per-bin distances): when `use_ring_distances` is on and the ring knows distances
/// (ring::Ring::distance_m, empty = unknown), `surround` becomes SurroundDistance::fromRing of them,
/// the configured model filling the unknown bins. Returns the line to log, naming the model in use.
std::string applyRingDistances(MhkfParams& p, std::span<const float> ring_distance_m);

/// One line naming the centre-heading model of `s` ("constant 8.0 m", "table of 72 bins, 4.1..9.3 m").
std::string describeSurround(const SurroundDistance& s);

}  // namespace natlm::mhkf
