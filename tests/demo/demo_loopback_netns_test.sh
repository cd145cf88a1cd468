#!/bin/sh
# natlm demo inside a network namespace that has only loopback (unshare --net): the robots, the
# parent and the survey find each other on 127.0.0.1 and shared memory alone, every child exits 0.
# Args: NATLM_EXE CONFIG_DIR SCRATCH_BASE. Exit 77 (skipped) where no namespace can be made.
set -eu
natlm=$1; config=$2
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$3"; dir="$scratch"
if ! unshare --net true 2>/dev/null; then echo "no network namespace here (needs root or user namespaces)"; exit 77; fi
unshare --net sh -c "ip link set lo up && ip -brief link | grep -v '^lo ' | grep . && exit 3;
  '$natlm' demo --robots 3 --seconds 6 --seed 2 --quiet --domain-base 168 --config-dir '$config' --out '$dir/run' \
    --summary '$dir/summary.json'" > "$dir/out.txt" 2>&1 || { cat "$dir/out.txt"; exit 1; }
grep -q '"children_ok": true' "$dir/summary.json" || { cat "$dir/out.txt" "$dir/summary.json"; exit 1; }
