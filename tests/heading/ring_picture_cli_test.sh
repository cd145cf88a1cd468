#!/bin/sh
# natlm ring build --picture and natlm ring show: both write a PNG of the ring's width (360 * px-per-deg
# columns); the ring itself is saved even when the picture cannot be written; bad options and a
# corrupt ring are refused with the option or file named.
set -eu
natlm="$1"; out="$2"
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$out"; out="$scratch"
"$natlm" sim frames --preset lab --seed 5 --frames 2 --out "$out/d" >/dev/null
"$natlm" ring build --dataset "$out/d" --out "$out/ring.yml" --picture "$out/ring.png" >/dev/null
[ -s "$out/ring.png" ] || { echo "FAIL: ring build wrote no picture"; exit 1; }
"$natlm" ring show --ring "$out/ring.yml" --out "$out/show.png" --px-per-deg 2 >/dev/null
w=$(od -An -tu1 -j16 -N4 "$out/show.png" | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}')
[ "$w" -eq 720 ] || { echo "FAIL: picture $w columns wide, expected 720"; exit 1; }
if "$natlm" ring build --dataset "$out/d" --out "$out/ring2.yml" --picture "$out/no/such/dir/r.png" >"$out/e1.txt" 2>&1; then
  echo "FAIL: accepted an unwritable picture path"; exit 1
fi
grep -q "no/such/dir/r.png" "$out/e1.txt" || { cat "$out/e1.txt"; echo "FAIL: path not named"; exit 1; }
[ -s "$out/ring2.yml" ] || { echo "FAIL: the ring was lost with the picture"; exit 1; }
if "$natlm" ring show --ring "$out/ring.yml" --out "$out/x.png" --px-per-deg 0 >"$out/e2.txt" 2>&1; then
  echo "FAIL: accepted --px-per-deg 0"; exit 1
fi
grep -q "px-per-deg" "$out/e2.txt" || { cat "$out/e2.txt"; echo "FAIL: option not named"; exit 1; }
head -c 100 "$out/ring.yml" >"$out/bad.yml"
if "$natlm" ring show --ring "$out/bad.yml" --out "$out/x.png" >"$out/e3.txt" 2>&1; then
  echo "FAIL: drew a truncated ring"; exit 1
fi
grep -q "bad.yml" "$out/e3.txt" || { cat "$out/e3.txt"; echo "FAIL: file not named"; exit 1; }
echo "ring picture: ok"
