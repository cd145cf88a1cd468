%YAML:1.0
---
# landmarks module (modules/landmarks/src/landmarks_module.cpp): colour bands of each frame, and
# relocalisation against a landmark map. Paths are relative to this file.
landmarks_config: "../landmarks.yml"  # bands, matching, relocalisation parameters
horizon_config: "../horizon.yml"      # horizon sampler parameters
map: ""                               # optional: a landmark map (x_m,y_m,kind,... CSV) to relocalise against ("" - bands only)
max_pose_sigma_m: 0.3                 # bands go out while the best hypothesis' position 1-sigma is at most this, metres, [0.01, 10]
max_heading_sigma_deg: 10.0           # ... and its heading 1-sigma, degrees, [0.1, 180]
relocalise_every_s: 1.0               # at most one relocalisation per this many seconds, [0.1, 3600]
candidate_sigma_m: 0.3                # position 1-sigma given to a relocalisation candidate, metres, [0.01, 5]
candidate_sigma_deg: 5.0              # heading 1-sigma given to a candidate, degrees, [0.1, 90]
