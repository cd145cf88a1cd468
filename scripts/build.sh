#!/usr/bin/env bash
# Configures and builds natlm into build/ (the CLI lands at build/bin/natlm).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake --preset default >/dev/null
cmake --build --preset default
