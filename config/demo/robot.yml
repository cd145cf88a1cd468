%YAML:1.0
---
# The firmware each robot of natlm demo runs (a runtime config, like config/runtime/robot.yml):
# natlm demo starts one host per robot from this file. It sets robot.player, the DDS domain ids
# (the team's, and base + player for the robot's own) and, for the run, the match (sim_source:
# world, seed, robots, seconds, the referee's pick-up), the ring (heading, mhkf) and the survey's
# landmark map (landmarks); every other
# value is read from the files below, the same files a team copies. Paths are relative to this file.
robot:
  team: 0                       # team number, [0, 255] (also the key of its DDS samples)
  player: 1                     # player number, [1, 7]: set per robot by natlm demo
  team_key: "../dds/team_auth.yml"  # the team channel's key (optional; without it the published demo key)
status_period_s: 1.0            # seconds between status lines, [0.05, 3600]
plugin_dirs: []                 # searched first (relative to this file), then $NATLM_PLUGIN_PATH, <exe>/../lib/natlm/plugins
bus: "dds"
dds:                            # the robot's own participant: natlm/heading, natlm/pose (the parent listens)
  profile_files: [ "../dds/local.xml" ]
  participant_profile: "natlm_local_shm"   # natlm_local_shm | natlm_local_udp (loopback only)
  domain_id: 1                  # set to the run's base + player by natlm demo, [0, 232]
  writer_profile: "natlm_sensor_writer"
  reader_profile: "natlm_sensor_reader"
  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]
  check_stamp_age: 0
  allow_builtin_transports: 0
  topics:                       # the parent logs every pose and likelihood: reliable
    - { name: "natlm/pose", writer_profile: "natlm_reliable_writer", reader_profile: "natlm_reliable_reader" }
    - { name: "natlm/heading", writer_profile: "natlm_reliable_writer", reader_profile: "natlm_reliable_reader" }
team_dds:                       # the team participant: natlm/team/* (unicast 127.0.0.1)
  profile_files: [ "../dds/team.xml" ]
  participant_profile: "natlm_team"
  domain_id: 0                  # set to the run's base by natlm demo, [0, 232]
  writer_profile: "natlm_team_writer"
  reader_profile: "natlm_team_reader"
  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]
  check_stamp_age: 0
  allow_builtin_transports: 0
  drop_rate: 0.0                # simulated loss: share of team messages (summaries, survey) a robot drops instead of
                                # sending, [0, 1] (natlm demo --drop-rate sets it for a run; 0 = none)
# Ticked in this order every step; sim_source at the match rate (config/sim/sim.yml match.rate_hz).
modules:
  - { name: sim, plugin: sim_source, config: "../runtime/sim_source.yml", rate_hz: 30.0 }
  - { name: heading, plugin: heading, config: "../runtime/heading.yml", rate_hz: 30.0 }
  - { name: mhkf, plugin: mhkf, config: "../runtime/mhkf.yml", rate_hz: 30.0 }
  - { name: team, plugin: team_summary, config: "../runtime/team_summary.yml", rate_hz: 10.0 }
  - { name: landmarks, plugin: landmarks, config: "../runtime/landmarks.yml", rate_hz: 30.0 }
