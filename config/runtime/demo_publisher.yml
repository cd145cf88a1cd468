%YAML:1.0
---
# natlm run --config config/runtime/demo_publisher.yml: the heading side of a two-process demo
# (run demo_subscriber.yml in a second terminal). UDP loopback.
# Keys of every runtime config (modules/runtime/include/natlm/runtime/host.hpp):
robot:                          # who this host runs for: handed to every module
  team: 0                       # team number, [0, 255] (also the key of its DDS samples)
  player: 1                     # player number, [1, 7]
status_period_s: 1.0            # seconds between status lines, [0.05, 3600]
plugin_dirs: []                 # searched first (relative to this file), then $NATLM_PLUGIN_PATH, <exe>/../lib/natlm/plugins
bus: "dds"                        # dds - in-process + Fast DDS; inprocess - no DDS at all
dds:
  profile_files: [ "../dds/local.xml" ]     # XML QoS profiles, loaded by explicit path
  participant_profile: "natlm_local_udp"      # natlm_local (SHM + UDP 127.0.0.1) | natlm_local_shm | natlm_local_udp
  domain_id: 42                             # DDS domain, [0, 232]
  writer_profile: "natlm_sensor_writer"       # default data writer profile
  reader_profile: "natlm_sensor_reader"       # default data reader profile
  stale_after_ms: 66                        # a topic without a new sample this long counts as stale (status "deadline"), ms; 0: off
  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]    # players whose samples are accepted, each [0, 31]
  check_stamp_age: 0                        # 1 = reject stale / future stamps (same-host clocks only)
  allow_builtin_transports: 0               # 1 would let Fast DDS multicast on every interface
modules:
  - { name: source, plugin: synthetic_heading, config: synthetic_heading.yml, rate_hz: 30.0 }
