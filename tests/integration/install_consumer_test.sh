#!/usr/bin/env bash
# cmake --install natlm into a temporary prefix, then configure, build and run a consumer project
# that uses find_package(natlm) and finds the installed config and plugins by itself; and the
# installed natlm finds its installed config (natlm track's default) and plugins (natlm run).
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
# natlm track's default config is the installed one: a key the installed mhkf.yml gains is refused,
# naming that file.
printf 'not_a_filter_key: 1\n' >> "$prefix/share/natlm/config/mhkf.yml"
if "$prefix/bin/natlm" track --dataset "$tmp/none" --out "$tmp/poses.jsonl" > "$tmp/track.log" 2>&1; then
  echo "natlm track accepted an unknown key in the installed mhkf.yml"; exit 1
fi
grep -qF "$prefix/share/natlm/config/mhkf.yml" "$tmp/track.log" && grep -q "unknown key 'not_a_filter_key'" "$tmp/track.log" || {
  echo "natlm track did not read the installed mhkf.yml:"; cat "$tmp/track.log"; exit 1; }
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
echo "install and find_package: ok"
