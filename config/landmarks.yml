%YAML:1.0
---
# Cooperative landmarks (modules/landmarks, docs/landmarks.md). Every key is required.
edges:
  threshold: 30.0          # |dY|+|dU|+|dV| between neighbouring horizon samples for an edge (report 8.1.1: 30); [1, 765]
  min_band_px: 4           # bands narrower than this are noise, samples; [1, 200]
  centre_row_only: 0       # 1: colour profile from the horizon row only; 0: mean over the band's valid rows
  max_bands: 128           # bands kept per scan (buffer capacity); [1, 4096]
  normalise_gain: 1        # 1: scale each scan to a median Y of 128 before edges and colours (exposure differences)
matching:
  colour_threshold: 30.0   # two bands have the "same" colour when |dY|+|dU|+|dV| <= this; [1, 765]
  colour_cost: 0.5         # matchBands: cost of a match at the threshold (0 for equal colours), deletions cost 1; [0, 1]
  max_width_ratio: 0.0     # reject matches whose angular widths differ more than this factor; 0 = off; [0, 100]
  use_gate: 1              # 1: a match must triangulate in front of both robots (matchBands only)
  use_edges: 1             # 1: triangulate / relocalise from band edges as well as band centres
triangulation:
  bearing_sigma_deg: 0.5   # 1-sigma error of one field bearing, degrees; [0.001, 30]
  pose_sigma_m: 0.02       # 1-sigma position error of each observing robot, metres; [0, 5]
  min_intersection_angle_deg: 5.0  # rays meeting at a smaller angle are rejected, degrees; [0, 90]
  max_range_m: 12.0        # landmarks farther than this from either robot are rejected, metres; [0.1, 100]
  max_sigma_m: 0.5         # reject when the larger 1-sigma axis of the covariance exceeds this, metres; [0.001, 100]
  consistent_edges: 1      # 1: an edge counts only when the bands on both its sides match in both views
relocalisation:
  colour_threshold: 60.0   # association of an observation with a landmark, |dY|+|dU|+|dV| on each side of an edge; [1, 765]
  min_angle_deg: 10.0      # rays / inscribed angles smaller than this give no candidate, degrees; [0, 90]
  field_half_length_m: 4.5 # candidates must lie inside the field (x), metres; [0.1, 50]
  field_half_width_m: 3.0  # (y), metres; [0.1, 50]
  field_margin_m: 0.7      # plus this margin, metres; [0, 10]
  cluster_radius_m: 0.3    # candidates within this distance vote together, metres; [0.01, 5]
  cluster_heading_deg: 10.0  # and within this heading difference, degrees; [0.1, 180]
  max_candidates: 6000     # cap on raw candidates per relocalisation; [1, 1000000]
  max_clusters: 64         # pose hypotheses refined and returned; [1, 64]
  min_cluster_votes: 3     # clustering alone (no refinement): a dominant cluster has this many candidates; [1, 1000]
  dominance_ratio: 1.5     # a dominant hypothesis scores this times the runner-up (clustering alone: weight); [1, 100]
  verify_deg: 3.0          # circle method: tolerance on the reproduced inscribed angles, degrees; [0.01, 45]
  refine_gate_deg: 3.0     # refinement: first inlier gate on the bearing error, narrowing to 3 inlier sigmas, degrees; [0.01, 45]
  refine_iterations: 8     # Gauss-Newton steps refining each cluster's x, y, heading; 0 = off; [0, 100]
  heading_sigma_deg: 3.0   # 1-sigma error of a heading hypothesis: prior of the refinement, degrees; 0 = none; [0, 90]
  heading_samples: 3       # with a heading: candidates from rays cast at this many headings, heading_sigma_deg apart; [1, 15]
  inlier_sigma_deg: 0.3    # bearing error of a verified observation (soft score; inlier within 2 sigma), degrees; [0.01, 30]
  centre_weight: 0.0       # weight of band-centre associations against edges (a centre is no physical point); 0 = edges only; [0, 1]
  miss_penalty: 0.15       # score cost of a landmark the pose predicts in the observed span but nothing explains; 0 = off; [0, 10]
  miss_range_m: 6.0        # ... counted for landmarks within this distance of the pose, metres; [0, 100]
  min_support: 2           # relocalise from map landmarks seen by at least this many robot pairs (the ring: map.min_support); [1, 1000]
  min_inliers: 3           # a dominant hypothesis explains at least this many observations; [1, 1000]
ring_distance:
  max_gap_deg: 25.0        # interpolate between landmarks at most this far apart seen from the centre, degrees; [0, 360]
  min_distance_m: 1.0      # landmarks nearer the centre are ignored, metres; [0, 100]
  max_sigma_m: 0.5         # landmarks with a larger 1-sigma are ignored, metres; [0.001, 100]
map:
  fuse_radius_m: 0.2       # sightings of one kind closer than this are one landmark, metres; [0, 5]
  colour_threshold: 30.0   # ... when their colours differ by at most |dY|+|dU|+|dV|; [1, 765]
  min_support: 2           # landmarks for the ring distances: seen by at least this many robot pairs; [1, 1000]
