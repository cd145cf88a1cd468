#!/usr/bin/env bash
# cmake --install natlm into a temporary prefix, then configure, build and run a consumer project
# that uses find_package(natlm). Args: BUILD_DIR SOURCE_DIR [CONSUMER_CXX_FLAGS]
set -euo pipefail
build=$1; src=$2; flags=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" > "$tmp/install.log"
for f in lib/cmake/natlm/natlmConfig.cmake lib/cmake/natlm/natlmTargets.cmake share/natlm/config/heading.yml \
         include/natlm/heading/estimator.hpp bin/natlm; do
  [ -e "$tmp/prefix/$f" ] || { echo "missing after install: $f"; exit 1; }
done
ls "$tmp/prefix/lib/natlm/plugins/"*.so > /dev/null 2>&1 || { echo "no plugins installed under lib/natlm/plugins"; exit 1; }
cmake -S "$src/tests/integration/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" > "$tmp/configure.log"
cmake --build "$tmp/consumer" -j2 > "$tmp/build.log"
TMPDIR="$tmp" "$tmp/consumer/consumer"  # (its files under the scratch folder)
TMPDIR="$tmp" "$tmp/consumer/consumer_pipeline"
# The installed CLI finds its installed config.
"$tmp/prefix/bin/natlm" --help > /dev/null
