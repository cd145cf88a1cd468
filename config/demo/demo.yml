%YAML:1.0
---
# natlm demo (modules/demo, docs/demo.md): one process per simulated robot. Paths are relative to
# this file. Every key is required.
robot_config: "robot.yml"       # the firmware every robot runs: its modules, rates, topics and DDS participants
referee:
  pickup_signal: 1              # 1 = the referee's pick-up reaches the robot when it is kidnapped, 0 = withheld
                                # (the filter must notice by itself; natlm demo --no-pickup)
ring:
  distances: "truth"            # where the ring's distances come from - none | truth | map | floor:
                                #  none: the ring has none; the filter uses config/mhkf.yml's constant room
                                #  truth: ring build --distances <dataset>/surroundings.csv (the simulator's truth):
                                #    the heading plugin predicts views from positions (~5 ms per frame instead of
                                #    ~0.3) and the filter's centre-heading model uses them
                                #  map: the team's survey map (survey below) gives the filter its distances; the
                                #    heading plugin runs on the plain ring
                                #  floor: natlm ring distances on the calibration frames (ground contact), then
                                #    as truth (heading plugin and filter)
                                # shipped truth (docs/demo.md, "The survey": map measured against it)
survey:
  enabled: 1                    # 1 = before kick-off every robot surveys from its start pose and the team builds a
                                # landmark map (needed by distances: map; reported in any case), 0 = no survey
  sideline: 1                   # 1 = a robot surveys twice: where it entered the field (on the touch line y = -W/2,
                                # at its start x, facing the field) and at its kick-off pose; 0 = kick-off pose only
  views: 12                     # views per pose; view k aims at the point target_range_m from the centre at
                                # bearing 360 k / views (every robot aims at the same points), [1, 32]
  target_range_m: 6.0           # metres from the field centre of those points, [0.5, 50]
  max_view_offset: 1            # pair two robots' views whose numbers differ by at most this, [0, 8]
  min_baseline_m: 0.5           # ... when the robots stand at least this far apart (shorter: ill-conditioned), metres, [0, 20]
  max_baseline_m: 4.0           # ... and at most this far (wider: different things in a different order), metres, [0.1, 50]
  pose_sigma_m: 0.03            # error of the start (placement) pose a robot believes, metres, 1 sigma, [0, 1]
  pose_sigma_deg: 0.5           # error of its heading, degrees, 1 sigma (docs/demo.md: the map is sensitive to it), [0, 30]
  timeout_s: 20.0               # wall seconds of the whole exchange (views, resends, digests) before a robot maps what
                                # came (it stops sooner once it and every teammate hold every view; it waits at most
                                # 3/4 of it for every teammate to hear it before its views), [0.1, 60]
  resend_interval_s: 0.1        # wall seconds between two rounds of repair: digests (which views each robot holds
                                # complete) out, the views a teammate's digest lacks resent, [0.01, 10]
  repair: 1                     # 1 = resend the views a teammate's digest lacks; 0 = every chunk once (digests still
                                # go out: the team maps from the views all hold), for comparison
  max_messages: 80              # survey messages per robot per game (chunks, resends, digests), at most 128 bytes each; the
                                # team_summary plugin's budget gives up max_messages x its budget.robots of the team's 1200, [1, 240]
  landmarks_config: "../landmarks.yml"   # bands, matching, triangulation, fusion, ring distances
  profile_file: "survey_dds.xml"         # QoS profiles of the survey topic natlm/team/survey
  writer_profile: "natlm_survey_writer"
  reader_profile: "natlm_survey_reader"
dds:
  discovery_timeout_s: 20.0     # a child waits this long for its readers before it starts, seconds, [0.1, 60]
  linger_s: 0.6                 # a child keeps receiving team samples this long after its last frame, seconds, [0, 10]
plots:
  heatmap_robot: 1              # robot whose heading likelihood is drawn against time, [1, 7]
  field_px_per_m: 70            # scale of the paths plot, pixels per metre, [10, 400]
