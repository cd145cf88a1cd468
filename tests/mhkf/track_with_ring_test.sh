#!/bin/sh
# natlm track on a simulated sequence with images: the heading chain reads horizon.yml and heading.yml
# beside mhkf.yml (the band the ring was built with), and a missing one is named.
set -eu
natlm="$1"; config="$2"; out="$3"
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$out"; out="$scratch"
"$natlm" sim match --preset lab --robots 1 --seconds 4 --images --seed 5 --out "$out/seq" >/dev/null
"$natlm" ring build --dataset "$out/seq" --out "$out/ring.yml" >/dev/null
"$natlm" track --dataset "$out/seq" --ring "$out/ring.yml" --config "$config/mhkf.yml" --out "$out/poses.jsonl" \
  >"$out/track.txt" 2>&1
cat "$out/track.txt"
# every row with an image got a heading update
rows=$(sed -n 's/.*: \([0-9]*\) rows,.*/\1/p' "$out/track.txt")
updates=$(sed -n 's/.* \([0-9]*\) heading updates.*/\1/p' "$out/track.txt")
[ -n "$rows" ] && [ "$rows" -gt 0 ] && [ "$updates" = "$rows" ] || { echo "FAIL: $updates heading updates for $rows rows"; exit 1; }
[ "$(wc -l <"$out/poses.jsonl")" -eq "$rows" ] || { echo "FAIL: pose lines"; exit 1; }
"$natlm" evaluate --dataset "$out/seq" --poses "$out/poses.jsonl" 2>&1 | grep "$rows lines used, 0 skipped"
# a config folder without heading.yml: a clear error naming the file, exit code non-zero
mkdir -p "$out/cfg" && cp "$config/mhkf.yml" "$config/horizon.yml" "$out/cfg/"
if "$natlm" track --dataset "$out/seq" --ring "$out/ring.yml" --config "$out/cfg/mhkf.yml" \
  --out "$out/p2.jsonl" >"$out/err.txt" 2>&1; then
  echo "FAIL: ran without heading.yml"; exit 1
fi
grep -q "heading.yml" "$out/err.txt" || { cat "$out/err.txt"; echo "FAIL: heading.yml not named"; exit 1; }
echo "track with ring: ok"
