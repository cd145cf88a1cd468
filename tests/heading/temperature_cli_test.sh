#!/bin/sh
# natlm heading temperature on a small simulated dataset: the NLL it prints for the configured
# temperature is natlm evaluate's on natlm locate's output; the lowest NLL is reported; frames
# without a true centre-heading and bad --temperatures are refused with the field named.
set -eu
natlm="$1"; out="$2"
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$out"; out="$scratch"
"$natlm" sim frames --preset lab --seed 3 --frames 40 --out "$out/d" >/dev/null
"$natlm" ring build --dataset "$out/d" --out "$out/ring.yml" >/dev/null
"$natlm" locate --dataset "$out/d" --ring "$out/ring.yml" --out "$out/r.jsonl" >/dev/null
nll_eval=$("$natlm" evaluate --dataset "$out/d" --results "$out/r.jsonl" | awk '/median err/ {getline; print $5; exit}')
"$natlm" heading temperature --dataset "$out/d" --ring "$out/ring.yml" --temperatures 0.5,1.5 >"$out/t.txt"
cat "$out/t.txt"
nll_conf=$(awk '/<- configured/ {print $2}' "$out/t.txt")
[ -n "$nll_eval" ] && [ "$nll_conf" = "$nll_eval" ] || { echo "FAIL: configured NLL $nll_conf, evaluate $nll_eval"; exit 1; }
[ "$(grep -c '^0.5 \|^1.5 ' "$out/t.txt")" -eq 2 ] || { echo "FAIL: asked temperatures missing"; exit 1; }
best=$(sed -n 's/^lowest NLL at temperature \([0-9.]*\) (\([0-9.]*\) per degree.*/\2/p' "$out/t.txt")
for v in $(awk '$1 ~ /^[0-9.]+$/ && NF >= 3 {print $2}' "$out/t.txt"); do
  awk -v a="$best" -v b="$v" 'BEGIN { exit !(a <= b) }' || { echo "FAIL: best $best above $v"; exit 1; }
done
# no truth: the field is named, exit code non-zero
mkdir -p "$out/nt" && cp "$out/d/dataset.yml" "$out/d/ring_frames.csv" "$out/nt/" && ln -s "$out/d/images" "$out/nt/images"
awk -F, 'BEGIN { OFS = "," } NR > 1 { for (i = 6; i <= NF; ++i) $i = "" } { print }' "$out/d/frames.csv" >"$out/nt/frames.csv"
if "$natlm" heading temperature --dataset "$out/nt" --ring "$out/ring.yml" >"$out/err.txt" 2>&1; then
  echo "FAIL: ran without truth"; exit 1
fi
grep -q "centre_heading_deg" "$out/err.txt" || { cat "$out/err.txt"; echo "FAIL: field not named"; exit 1; }
if "$natlm" heading temperature --dataset "$out/d" --ring "$out/ring.yml" --temperatures 0.5,abc >"$out/err2.txt" 2>&1; then
  echo "FAIL: accepted 'abc'"; exit 1
fi
grep -q "temperatures" "$out/err2.txt" || { cat "$out/err2.txt"; echo "FAIL: option not named"; exit 1; }
echo "heading temperature: ok"
