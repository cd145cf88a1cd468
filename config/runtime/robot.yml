%YAML:1.0
---
# natlm run --config config/runtime/robot.yml: the reference firmware wiring of one robot, every
# natlm module a match needs, loaded as plugins and wired by topic (docs/embedding.md):
#
#   source --natlm/camera, natlm/odometry, natlm/features, natlm/game_event--> heading, mhkf
#   heading --natlm/heading--> mhkf --natlm/pose--> team_summary --natlm/team/summary--> teammates
#
# The source here is the simulator (sim_source: a simulated robot in the lab world); on a robot the
# firmware's own vision and motion publish those four topics on the host's bus instead. The heading
# module needs a ring of the surroundings: `natlm ring build --dataset data/sample-match --out
# RING` records one of the lab world, then `natlm run --config config/runtime/robot.yml --set
# heading.ring=RING`. Paths are relative to this file.
# Keys of every runtime config (modules/runtime/include/natlm/runtime/host.hpp):
robot:                          # who this host runs for: handed to every module
  team: 0                       # team number, [0, 255] (also the key of its DDS samples)
  player: 1                     # player number, [1, 7]
  team_key: "../dds/team_auth.yml"  # the team channel's key (optional; without it the published demo key)
status_period_s: 1.0            # seconds between status lines, [0.05, 3600]
plugin_dirs: []                 # searched first (relative to this file), then $NATLM_PLUGIN_PATH, <exe>/../lib/natlm/plugins
bus: "dds"                      # dds - in-process + Fast DDS; inprocess - no DDS at all
dds:                            # the robot's own participant: natlm/heading, natlm/pose for the robot's other programs
  profile_files: [ "../dds/local.xml" ]     # XML QoS profiles, loaded by explicit path
  participant_profile: "natlm_local_shm"    # natlm_local_shm | natlm_local_udp (loopback only)
  domain_id: 42                             # DDS domain, [0, 232]
  writer_profile: "natlm_sensor_writer"     # default data writer profile
  reader_profile: "natlm_sensor_reader"     # default data reader profile
  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]    # players whose samples are accepted, each [0, 31]
  check_stamp_age: 0                        # 1 = reject stale / future stamps (same-host clocks only)
  allow_builtin_transports: 0               # 1 would let Fast DDS multicast on every interface
  # Camera frames stay in-process unless listed (docs/topics.md, "Camera frames"); to record or replay them:
  # topics: [ { name: natlm/camera, writer_profile: natlm_frame_writer, reader_profile: natlm_frame_reader } ]
team_dds:                       # the team participant: natlm/team/* (unicast; a team sets its robots' addresses in team.xml)
  profile_files: [ "../dds/team.xml" ]
  participant_profile: "natlm_team"
  domain_id: 43
  writer_profile: "natlm_team_writer"
  reader_profile: "natlm_team_reader"
  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]
  check_stamp_age: 0
  allow_builtin_transports: 0
# modules: each { name, plugin (libnatlm_plugin_<plugin>.so), config (its own file), rate_hz (ticks per
# second), budget_ms (optional: time a tick may take, default 1000 / rate_hz; longer ticks are counted
# in the status line), remap (optional: module topic -> system topic) }. Ticked in this order.
modules:
  - { name: source, plugin: sim_source, config: "sim_source.yml", rate_hz: 30.0 }
  - { name: heading, plugin: heading, config: "heading.yml", rate_hz: 30.0 }
  - { name: mhkf, plugin: mhkf, config: "mhkf.yml", rate_hz: 30.0 }
  - { name: team, plugin: team_summary, config: "team_summary.yml", rate_hz: 10.0 }
