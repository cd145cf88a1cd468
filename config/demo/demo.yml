%YAML:1.0
---
# natlm demo (modules/demo, docs/demo.md): one process per simulated robot. Paths are relative to
# this file. Every key is required.
perception:
  every_n_frames: 1             # the heading module runs on every N-th camera frame (30 Hz / N), [1, 30]
  band_margin_px: 3             # rows rendered beyond the horizon sampler's band, pixels, [0, 100]
  occluders: 1                  # 1 = teammates are drawn into the frame at their true poses, 0 = not
ring:
  distances: 1                  # 1 = the ring knows distances (ring build --distances <dataset>/surroundings.csv):
                                # the heading plugin predicts views from a grid of positions (~5 ms per frame
                                # instead of ~0.3) and the filter's centre-heading model uses them; shipped 1
                                # (docs/demo.md: lower p95 position error, about 10 s more wall per run), {0, 1}
heading:
  method: "default"             # estimator - binning | xcorr | default
  horizon_config: "../horizon.yml"   # horizon sampler parameters
  heading_config: "../heading.yml"   # estimator parameters
filter:
  config: "../mhkf.yml"         # the filter's parameters
  pickup_signal: 1              # 1 = the referee's pick-up reaches the filter (kidnapped()), 0 = it must notice
team:
  config: "../runtime/team_summary.yml"   # team_summary module and budget limiter (player is set per robot)
  every_n_frames: 3             # team_summary ticks on every N-th frame (30 Hz / N), [1, 300]
dds:
  local_profile_file: "../dds/local.xml"  # a robot's own participant (natlm/heading, natlm/pose)
  local_participant: "natlm_local_shm"    # natlm_local_shm | natlm_local_udp (loopback only)
  team_profile_file: "../dds/team.xml"    # the team participant (natlm/team/*), unicast 127.0.0.1
  team_participant: "natlm_team"
  discovery_timeout_s: 5.0      # a child waits this long for its readers before it starts, seconds, [0.1, 60]
  linger_s: 0.6                 # a child keeps receiving team samples this long after its last frame, seconds, [0, 10]
plots:
  heatmap_robot: 1              # robot whose heading likelihood is drawn against time, [1, 7]
  field_px_per_m: 70            # scale of the paths plot, pixels per metre, [10, 400]
