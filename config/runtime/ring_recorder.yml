%YAML:1.0
---
# ring_recorder module (modules/ring/src/ring_recorder_module.cpp): calibration runs only, not
# the match. Paths are relative to this file unless absolute; set `out` (and `record_dir`) for your robot.
out: "/tmp/natlm_ring.yml"         # ring file written once the kept frames cover the circle
record_dir: ""                     # also write the kept frames as a dataset into this new folder; "": no
horizon_config: "../horizon.yml"   # the sampler the match will use
ring_config: "../ring.yml"         # ring resolution and registration (align:)
min_step_deg: 10.0                 # keep a frame when its optical axis is this far from every kept one's, degrees, [0.5, 90]
max_pose_age_s: 0.1                # a frame takes a pose at most this far from it in time, seconds, [0.001, 10]
max_centre_distance_m: 0.3         # frames taken farther from the centre spot are not used, metres, [0, 5]
