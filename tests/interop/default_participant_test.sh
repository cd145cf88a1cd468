#!/usr/bin/env bash
# A stock program's default participant (Fast DDS's builtin transports, multicast discovery, the
# generated subscriber with only its domain and topic changed) finds natlm's natlm_local participant
# on the same host with nothing else configured: natlm's unicast announcements to 127.0.0.1 reach
# its discovery port. The builtin transports would multicast on every interface, so both run in a
# network namespace of this test's own (only lo, up): nothing can leave the machine.
# Skipped (exit 77) where network namespaces cannot be made. Args: NATLM_EXE STOCK_BIN SOURCE_DIR
set -euo pipefail
natlm=$1; stock=$2; src=$3
if unshare --net true 2>/dev/null; then ns=(unshare --net)
elif unshare --map-root-user --net true 2>/dev/null; then ns=(unshare --map-root-user --net)
else echo "no network namespace here (unshare --net refused): skipped"; exit 77; fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat >"$tmp/run.yml" <<EOF2
status_period_s: 1.0
plugin_dirs: []
bus: dds
robot: { team: 9, player: 1 }
dds:
  profile_files: [ "$src/config/dds/local.xml" ]
  participant_profile: natlm_local
  domain_id: 77
  writer_profile: natlm_sensor_writer
  reader_profile: natlm_sensor_reader
  known_players: [ 1 ]
  check_stamp_age: false
  allow_builtin_transports: false
modules:
  - { name: source, plugin: synthetic_heading, config: "$src/config/runtime/synthetic_heading.yml", rate_hz: 30.0 }
EOF2
"${ns[@]}" bash -c '
  set -eu
  ip link set lo up 2>/dev/null || ifconfig lo up 2>/dev/null || { echo "cannot bring lo up"; exit 1; }
  (sleep 8; echo) | NATLM_INTEROP_DOMAIN=77 "$1/HeadingLikelihood/HeadingLikelihoodDefault" subscriber >"$3/sub.log" 2>&1 &
  "$2" run --config "$3/run.yml" --seconds 6 --quiet >"$3/natlm.log" 2>&1
  wait' _ "$stock" "$natlm" "$tmp"
n=$(grep -c '^natlm-sample team 9 player 1 ' "$tmp/sub.log" || true)
echo "the default participant received $n samples in 6 s at 30 Hz"
# (at least 1 s of samples: discovery may take seconds on a loaded machine)
[ "$n" -ge 30 ] || { cat "$tmp/sub.log" "$tmp/natlm.log"; echo "FAIL: a default participant did not find natlm_local"; exit 1; }
