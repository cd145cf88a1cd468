#!/bin/sh
# natlm demo's writes fail loudly: a pose log on a full device (poses_r1.jsonl a link to /dev/full)
# and a summary to /dev/full each end the run with exit 1 and an error naming the file, never a
# "summary:" line. Args: NATLM_EXE CONFIG_DIR SCRATCH_BASE. Exit 77 where there is no /dev/full.
set -eu
natlm=$1; config=$2
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$3"; dir="$scratch"
[ -c /dev/full ] || { echo "no /dev/full"; exit 77; }
demo() { "$natlm" demo --robots 1 --seconds 2 --seed 2 --quiet --domain-base 200 --config-dir "$config" "$@"; }
mkdir -p "$dir/a/heading"
ln -s /dev/full "$dir/a/heading/poses_r1.jsonl"
if demo --out "$dir/a" > "$dir/a.txt" 2>&1; then echo "a pose log on /dev/full passed"; cat "$dir/a.txt"; exit 1; fi
grep -q "poses_r1.jsonl: write failed" "$dir/a.txt" || { cat "$dir/a.txt"; exit 1; }
if demo --out "$dir/b" --summary /dev/full > "$dir/b.txt" 2>&1; then echo "a summary to /dev/full passed"; exit 1; fi
grep -q "/dev/full" "$dir/b.txt" || { cat "$dir/b.txt"; exit 1; }
if grep -q "^summary:" "$dir/b.txt"; then cat "$dir/b.txt"; exit 1; fi
