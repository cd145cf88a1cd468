#!/usr/bin/env bash
# Configures and builds natlm into build/ (the CLI lands at build/bin/natlm).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# ccache: let clones in other folders share the cache (paths are rewritten relative to the checkout).
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake --preset default >/dev/null
cmake --build --preset default
