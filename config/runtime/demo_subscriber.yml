%YAML:1.0
---
# natlm run --config config/runtime/demo_subscriber.yml: the filter side of the two-process demo
# (start demo_publisher.yml too). The echo module stands in for the filter: it takes natlm/heading
# from the other process over UDP loopback and republishes it on natlm/heading_echo.
robot:                          # who this host runs for: handed to every module
  team: 0                       # team number, [0, 255] (also the key of its DDS samples)
  player: 1                     # player number, [1, 7]
status_period_s: 1.0
plugin_dirs: []
bus: dds
dds:
  profile_files: [ "../dds/local.xml" ]
  participant_profile: natlm_local_udp
  domain_id: 42
  writer_profile: natlm_sensor_writer
  reader_profile: natlm_sensor_reader
  stale_after_ms: 66
  known_players: [ 1, 2, 3, 4, 5, 6, 7 ]
  check_stamp_age: false
  allow_builtin_transports: false
modules:
  - { name: filter_stand_in, plugin: echo, config: echo.yml, rate_hz: 30.0,
      remap: [ { from: in, to: natlm/heading }, { from: out, to: natlm/heading_echo } ] }
