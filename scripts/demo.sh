#!/usr/bin/env bash
# The main job: installs what is missing, builds, then
#  1. the heading pipeline on the bundled sample dataset (calibrate a ring, locate, evaluate);
#  2. the simulated match (natlm demo) on the bundled world.
# Extra arguments go to natlm demo.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
natlm=build/bin/natlm
out=${NATLM_DEMO_OUT:-build/demo}
mkdir -p "$out"
echo "== heading pipeline on data/sample"
$natlm ring build --dataset data/sample --out "$out/ring.yml" --picture "$out/ring.png"
$natlm locate --dataset data/sample --ring "$out/ring.yml" --method all --out "$out/results.jsonl"
$natlm evaluate --dataset data/sample --results "$out/results.jsonl" --plots "$out/plots" --ring "$out/ring.yml"
if $natlm demo --help >/dev/null 2>&1; then
  echo "== simulated match"
  $natlm demo --out "$out/match" "$@"
fi
