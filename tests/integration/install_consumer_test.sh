#!/usr/bin/env bash
# cmake --install natlm into a temporary prefix, then configure, build and run a consumer project
# and the firmware example (examples/firmware) that use find_package(natlm) and find the installed
# config and plugins by themselves; the installed natlm finds its installed plugins (natlm run) and,
# with the prefix moved and the source tree out of PATH and the working directory, its installed
# config (sim frames, ring build, locate, track).
# Args: BUILD_DIR SOURCE_DIR [CONSUMER_CXX_FLAGS]
set -euo pipefail
build=$1; src=$2; flags=${3:-}
unset NATLM_CONFIG_DIR NATLM_PLUGIN_PATH  # the defaults are what is tested
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log"
for f in lib/cmake/natlm/natlmConfig.cmake lib/cmake/natlm/natlmTargets.cmake share/natlm/config/heading.yml \
         share/natlm/config/dds/local.xml include/natlm/heading/estimator.hpp bin/natlm \
         share/natlm/idl/HeadingLikelihood.idl share/natlm/idl/PoseHypotheses.idl share/natlm/idl/TeamSummary.idl \
         share/natlm/idl/ColourBands.idl share/natlm/idl/TeamPayload.idl; do
  [ -e "$prefix/$f" ] || { echo "missing after install: $f"; exit 1; }
done
ls "$prefix/lib/natlm/plugins/"*.so > /dev/null 2>&1 || { echo "no plugins installed under lib/natlm/plugins"; exit 1; }
cmake -S "$src/tests/integration/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$tmp/configure.log"
cmake --build "$tmp/consumer" -j2 > "$tmp/build.log"
# The consumer runs from its own build folder, outside the prefix: it finds the prefix by itself.
(cd "$tmp" && TMPDIR="$tmp" "$tmp/consumer/consumer")  # (its files under the scratch folder)
(cd "$tmp" && TMPDIR="$tmp" "$tmp/consumer/consumer_pipeline")
"$prefix/bin/natlm" --help > /dev/null
# The firmware example (examples/firmware) as a team copies it: its own project against the prefix,
# run from outside it. It calibrates a ring, runs the per-frame calls on six frames and the host with
# the installed heading, mhkf and team_summary plugins.
cmake -S "$src/examples/firmware" -B "$tmp/firmware" -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$tmp/firmware-configure.log"
cmake --build "$tmp/firmware" -j2 > "$tmp/firmware-build.log" || { cat "$tmp/firmware-build.log"; exit 1; }
(cd "$tmp" && TMPDIR="$tmp" "$tmp/firmware/firmware_example" "$tmp/firmware-run") > "$tmp/firmware.log" 2>&1 || {
  echo "the firmware example failed:"; cat "$tmp/firmware.log"; exit 1; }
cat "$tmp/firmware.log"
fw_fail() { echo "firmware example: $1"; cat "$tmp/firmware.log"; exit 1; }
grep -qxF "firmware: config $prefix/share/natlm/config" "$tmp/firmware.log" || fw_fail "not the installed config"
[ -s "$tmp/firmware-run/ring.yml" ] || fw_fail "no ring.yml written"
# Per-frame calls: most of the six frames within 10 degrees of the true centre-heading.
within=$(sed -n 's/^firmware: per-frame calls: \([0-9]*\) of 6 frames within 10 deg$/\1/p' "$tmp/firmware.log")
[ -n "$within" ] && [ "$within" -ge 4 ] || fw_fail "per-frame calls: ${within:-no} frames of 6 within 10 deg (at least 4 expected)"
# The host: three modules, a pose per cycle, team summaries, the filter's best pose near the truth.
host=$(grep '^firmware: host: 3 modules' "$tmp/firmware.log") || fw_fail "the host did not run 3 modules"
poses=$(echo "$host" | sed -n 's/.* \([0-9]*\) pose messages, \([0-9]*\) team summaries.*/\1/p')
summaries=$(echo "$host" | sed -n 's/.* \([0-9]*\) pose messages, \([0-9]*\) team summaries.*/\2/p')
pos_err=$(echo "$host" | sed -n 's/.*position error \([0-9.]*\) m.*/\1/p')
head_err=$(echo "$host" | sed -n 's/.*heading error \([0-9.]*\) deg$/\1/p')
[ "${poses:-0}" -ge 80 ] && [ "${summaries:-0}" -ge 1 ] || fw_fail "poses ${poses:-?}, team summaries ${summaries:-?}"
awk -v p="$pos_err" -v h="$head_err" 'BEGIN { exit !(p != "" && h != "" && p < 0.5 && h < 10) }' ||
  fw_fail "the filter's best pose is ${pos_err:-?} m and ${head_err:-?} deg from the truth (0.5 m, 10 deg)"
# natlm run with a runtime config outside the prefix: the plugins come from the installed folder.
cat > "$tmp/run.yml" <<EOF2
robot: { team: 0, player: 1 }
status_period_s: 1.0
plugin_dirs: []
bus: inprocess
modules:
  - { name: source, plugin: synthetic_heading, config: "$prefix/share/natlm/config/runtime/synthetic_heading.yml", rate_hz: 30.0 }
  - { name: echo, plugin: echo, config: "$prefix/share/natlm/config/runtime/echo.yml", rate_hz: 30.0,
      remap: [ { from: in, to: natlm/heading }, { from: out, to: natlm/heading_echo } ] }
EOF2
(cd "$tmp" && "$prefix/bin/natlm" run --config "$tmp/run.yml" --seconds 0.3 --quiet) > "$tmp/run.log" 2>&1 || {
  echo "the installed natlm run failed:"; cat "$tmp/run.log"; exit 1; }
grep -q "2 module(s)" "$tmp/run.log" || { cat "$tmp/run.log"; exit 1; }
# The installed natlm's subcommands read the installed config, also with the prefix moved, run from
# outside the source tree with a PATH without natlm's build: each refuses an unknown key added to the
# installed file it reads, naming that file (and passes without it).
moved=$tmp/moved
mv "$prefix" "$moved"
cfg=$moved/share/natlm/config
natlm() { (cd "$tmp" && env -i HOME="$tmp" PATH=/usr/bin:/bin TMPDIR="$tmp" "$moved/bin/natlm" "$@"); }
natlm sim frames --preset lab --frames 2 --seed 3 --out "$tmp/ds" > "$tmp/sim.log" 2>&1 || { cat "$tmp/sim.log"; exit 1; }
natlm ring build --dataset "$tmp/ds" --out "$tmp/ring.yml" > "$tmp/ring.log" 2>&1 || { cat "$tmp/ring.log"; exit 1; }
refuses() {  # FILE (under the installed config) then the natlm command line that reads it
  local file=$1; shift
  cp "$cfg/$file" "$tmp/saved.yml"
  printf 'not_a_key_anywhere: 1\n' >> "$cfg/$file"
  if natlm "$@" > "$tmp/refused.log" 2>&1; then
    echo "natlm $1 accepted an unknown key in the installed $file"; exit 1
  fi
  grep -qF "$cfg/$file" "$tmp/refused.log" && grep -q "unknown key 'not_a_key_anywhere'" "$tmp/refused.log" || {
    echo "natlm $1 did not read the installed $file:"; cat "$tmp/refused.log"; exit 1; }
  cp "$tmp/saved.yml" "$cfg/$file"
}
refuses sim/sim.yml sim frames --preset lab --frames 1 --out "$tmp/ds-refused"
refuses ring.yml ring build --dataset "$tmp/ds" --out "$tmp/ring-refused.yml"
refuses horizon.yml locate --dataset "$tmp/ds" --ring "$tmp/ring.yml" --out "$tmp/refused.jsonl"
refuses heading.yml locate --dataset "$tmp/ds" --ring "$tmp/ring.yml" --out "$tmp/refused.jsonl"
refuses mhkf.yml track --dataset "$tmp/none" --out "$tmp/poses.jsonl"
natlm locate --dataset "$tmp/ds" --ring "$tmp/ring.yml" --out "$tmp/results.jsonl" > "$tmp/locate.log" 2>&1 || {
  cat "$tmp/locate.log"; exit 1; }
echo "install and find_package: ok"
