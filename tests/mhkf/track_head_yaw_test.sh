#!/bin/sh
# natlm track on a simulated match whose robots scan their heads (+-45 degrees, the shipped sim.yml):
# with the sequence's head_yaw_deg column the filter predicts the camera's centre-heading at the
# body's heading plus the yaw; the same sequence without the column (the yaw unknown, taken as 0)
# keeps the correct half clearly less often.
set -eu
natlm="$1"; config="$2"; out="$3"
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$out"; out="$scratch"
"$natlm" sim match --preset lab --robots 3 --seconds 60 --seed 3 --params "$config/sim/sim.yml" --out "$out/seq" >/dev/null
head -1 "$out/seq/sequence.csv" | grep -q ",head_yaw_deg" || { echo "FAIL: no head_yaw_deg column"; exit 1; }
# A ring that knows the surroundings' distances: the filter's centre-heading model (docs/mhkf.md).
"$natlm" ring build --dataset "$out/seq" --distances "$out/seq/surroundings.csv" --out "$out/ring.yml" >/dev/null 2>&1
half() {  # the correct-half share natlm track reports against the truth, percent (integer part)
  "$natlm" track --dataset "$1" --ring "$out/ring.yml" --simulated-heading 3 --config "$config/mhkf.yml" --out "$out/poses.jsonl" 2>&1 |
    sed -n 's/.*correct half \([0-9]*\)\.[0-9]* %.*/\1/p'
}
with=$(half "$out/seq")
cp -r "$out/seq" "$out/noyaw"
awk -F, 'BEGIN { OFS = "," } NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "head_yaw_deg") c = i }
         { if (c) { for (i = c; i < NF; ++i) $i = $(i + 1); NF = NF - 1 } print }' \
  "$out/seq/sequence.csv" >"$out/noyaw/sequence.csv"
if head -1 "$out/noyaw/sequence.csv" | grep -q head_yaw_deg; then echo "FAIL: column not removed"; exit 1; fi
without=$(half "$out/noyaw")
echo "correct half: ${with}% with the head's yaw, ${without}% without"
[ -n "$with" ] && [ -n "$without" ] || { echo "FAIL: no figure"; exit 1; }
[ "$with" -ge 90 ] || { echo "FAIL: ${with}% with the yaw"; exit 1; }
[ "$without" -le $((with - 5)) ] || { echo "FAIL: the yaw made no difference"; exit 1; }
echo "track with head yaw: ok"
