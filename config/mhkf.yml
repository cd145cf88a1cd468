%YAML:1.0
---
# natlm mhkf module: the multi-hypothesis Kalman filter over (x, y, heading). docs/mhkf.md explains
# the model; every value has its unit and allowed range. A missing key fails at start-up naming it.
max_hypotheses: 12                   # Gaussians kept after each update, [1, 12]
odometry:                            # prediction noise: grows with motion and with time
  trans_sigma_per_m: 0.10            # translation sigma per metre walked, m/m, [0, 1]
  rot_sigma_per_rad: 0.10            # rotation sigma per radian turned, rad/rad, [0, 1]
  rot_sigma_per_m: 0.05              # rotation sigma per metre walked, rad/m, [0, 2]
  process_xy_sigma_m_per_sqrt_s: 0.02       # position random walk, m/sqrt(s), [0, 2]
  process_theta_sigma_deg_per_sqrt_s: 1.0   # heading random walk, deg/sqrt(s), [0, 90]
  missing_xy_sigma_m_per_sqrt_s: 0.30       # position noise when odometry is missing, m/sqrt(s), [0, 5]
  missing_theta_sigma_deg_per_sqrt_s: 30.0  # heading noise when odometry is missing, deg/sqrt(s), [0, 360]
features:                            # symmetric field features (goal posts, circle, spots, corners, T)
  outlier_prob: 0.10                 # share of false features, [0, 0.9]
  max_range_m: 10.0                  # range of the uniform false-feature density, m, [1, 30]
  gate_chi2: 13.8                    # Mahalanobis^2 gate (2 dof; 13.8 = 99.9 %), [1, 100]
  spawn_likelihood_ratio: 0.3        # 2nd association this likely (vs the 1st) spawns a hypothesis, [0, 1]
  min_range_sigma_m: 0.05            # floor of the detector's range sigma, m, [0.001, 5]
  range_sigma_per_m: 0.05            # range sigma added per metre of range, m/m, [0, 1]
  min_bearing_sigma_deg: 1.0         # floor of the detector's bearing sigma, deg, [0.01, 45]
heading:                             # heading likelihoods over the centre-heading
  use: 1                             # 1 = use them, 0 = ignore (the symmetric baseline), {0, 1}
  uniform_mix: 0.2                   # uniform term mixed in (the likelihood may be wrong), [0.01, 1]
  max_multiplier: 5.0                # cap of one frame's weight multiplier, [1, 1000]
  model_sigma_deg: 5.0               # error of the centre-heading model (surroundings), deg, [0.1, 90]
  max_age_s: 0.3                     # older likelihoods are ignored as stale, s, [0, 10]
  ekf_min_confidence: 0.2            # confidence (1 - normalised entropy) for an EKF update and for
                                     # seeding from the likelihood's modes, [0, 1]
  ekf_min_mass: 0.5                  # mass of the top mode needed for an EKF update, [0, 1]
  ekf_gate_deg: 20.0                 # the mode must lie this close to the prediction, deg, [0, 180]
  min_spread_deg: 2.0                # floor of a mode's spread (measurement sigma), deg, [0.1, 90]
  seed_min_mass: 0.15                # modes with this mass seed hypotheses, [0, 1]
hypotheses:
  merge_chi2: 2.0                    # Mahalanobis^2 between means (summed covariances) to merge, [0, 50]
  prune_weight: 1.0e-4               # drop hypotheses lighter than this (normalised), [0, 0.5]
  min_var_xy_m2: 1.0e-6              # covariance repair floor for x, y, m^2, [1e-12, 1]
  min_var_theta_rad2: 1.0e-6         # covariance repair floor for heading, rad^2, [1e-12, 1]
  max_sigma_xy_m: 4.0                # cap of a hypothesis' position sigma, m, [0.1, 20]
reseed:                              # noticing a contradiction (sequential tests) and verifying challengers
  twin_llr_nats: 3.0                 # accumulated heading log-likelihood ratio, mirrored twin against the output,
                                     # at which the twin enters outweighing the output, nats, [0.1, 100]
  heading_llr_nats: 3.0              # accumulated heading evidence "elsewhere" (uniform) against the output
                                     # that re-seeds challengers, nats, [0.1, 100]
  feature_llr_nats: 6.0              # the same from field features (a false one costs at most
                                     # ln(1 / features.outlier_prob) = 2.3 nats), nats, [0.1, 100]
  independent_s: 0.3                 # observations closer in time than this share one observation's evidence
                                     # (weight dt / independent_s), s, [0, 10]
  feature_memory_s: 2.0              # features seen up to this long ago (since the contradiction began),
                                     # carried by odometry, seed the challengers, s, [0, 10]
  outlier_window: 200                # features over which the share the output does not explain (in frames where
                                     # it explains some) is estimated; the feature test assumes the larger of it and
                                     # features.outlier_prob, features, [1, 100000]
  keep_weight: 0.05                  # floor of the incumbent's weight while challengers are verified, [0, 0.5]
  verify_s: 0.5                      # a challenger (re-seed candidate, relocalisation) is verified this late at the earliest, s, [0, 10]
  verify_min_features: 3             # ... after at least this many features fitted it (in the gate), [0, 1000]
  verify_weight_ratio: 3.0           # ... when it outweighs the incumbent this many times, [1, 1000]
  verify_ll_margin: 3.0              # ... and explains the features at most this much worse, nats, [0, 1000]
  verify_decisive_ll: 12.0           # explains the features this much better: verified at once, nats, [0, 1000]
  verify_heading_nats: 2.0           # ... with heading: its summed log heading multiplier (evidence against a
                                     # uniform centre-heading) reaches this, nats, [0, 1000]
  verify_max_s: 2.0                  # a challenger not verified after this long is dropped, s, [0, 60]
  sigma_xy_m: 0.25                   # position sigma of a seeded hypothesis, m, [0.01, 5]
  sigma_theta_deg: 8.0               # heading sigma of a seed with a known heading, deg, [0.1, 90]
  blind_sigma_theta_deg: 25.0        # heading sigma of a seed on the 45-degree grid, deg, [0.1, 90]
pose_candidates:                     # candidate poses from relocalisation on the surroundings (landmarks module)
  outlier_prob: 0.2                  # share of candidate sets that are wrong, [0, 0.9]
  gate_chi2: 16.3                    # Mahalanobis^2 gate of a candidate (3 dof; 16.3 = 99.9 %), [1, 100]
  spawn_min_weight: 0.3              # a candidate no hypothesis explains, this heavy (normalised), becomes a
                                     # challenger (verified like a re-seed's), [0, 1]
  min_sigma_xy_m: 0.05               # floor of a candidate's position sigma, m, [0.001, 5]
  min_sigma_theta_deg: 1.0           # floor of a candidate's heading sigma, deg, [0.01, 90]
field:
  length_m: 9.0                      # field length (x), m, [1, 30]
  width_m: 6.0                       # field width (y), m, [1, 20]
  margin_m: 0.7                      # seeds may lie this far outside the lines, m, [0, 5]
  landmarks:                         # x, y pairs in metres, field frame, [-20, 20]; at most 16 per kind
    goalpost: [ 4.5, 0.8, 4.5, -0.8, -4.5, 0.8, -4.5, -0.8 ]
    centre_circle: [ 0.0, 0.0 ]
    penalty_spot: [ 3.2, 0.0, -3.2, 0.0 ]
    corner: [ 4.5, 3.0, 4.5, -3.0, -4.5, 3.0, -4.5, -3.0, 2.85, 2.0, 2.85, -2.0, -2.85, 2.0, -2.85, -2.0,
              3.9, 1.1, 3.9, -1.1, -3.9, 1.1, -3.9, -1.1 ]
    t_junction: [ 0.0, 3.0, 0.0, -3.0, 4.5, 2.0, 4.5, -2.0, -4.5, 2.0, -4.5, -2.0, 4.5, 1.1, 4.5, -1.1,
                  -4.5, 1.1, -4.5, -1.1 ]
surround:                            # distance of the static surroundings from the field centre
  mode: "constant"                   # "constant" (distance_m) or "table" (distances_m per bearing bin)
  distance_m: 8.0                    # constant mode: radius of the room, m, [0.5, 1000]
  distances_m: [ ]                   # table mode: N distances (m) at bearings k * 360 / N from +x
  use_ring_distances: 1              # 1 = a ring that knows distances (ring build --distances, landmarks)
                                     # replaces the model above; its unknown bins keep the model above, {0, 1}
