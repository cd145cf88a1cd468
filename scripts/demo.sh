#!/usr/bin/env bash
# The main job: a run on the bundled sample dataset (calibrate a ring, locate, evaluate).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
exec build/bin/natlm demo "$@"
