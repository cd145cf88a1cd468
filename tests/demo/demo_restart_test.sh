#!/bin/sh
# A restarted robot rejoins: natlm demo --restart-robot 2@5 kills robot 2's process (SIGKILL) once
# its poses reach t = 5 s and starts it again. The new process appends to robot_2.log (both
# processes' survey lines are in it), takes the team's map (its map CRC is the team's) and the
# match time (it resumes after the kill, not at t = 0), and its pose comes back within 0.5 m and
# 30 deg of the truth; the parent's poses_r2.jsonl keeps the poses from before the kill.
# Args: NATLM_EXE CONFIG_DIR SCRATCH_BASE.
set -eu
natlm=$1; config=$2
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$3"; dir="$scratch"
"$natlm" demo --robots 3 --seconds 40 --speed 1 --seed 2 --quiet --domain-base 192 --restart-robot 2@5 --config-dir "$config" \
  --out "$dir/run" --summary "$dir/summary.json" > "$dir/out.txt" 2>&1 || { cat "$dir/out.txt"; exit 1; }
fail() { echo "$1"; cat "$dir/out.txt"; exit 1; }
restart=$(grep -o '"restart": {[^}]*}' "$dir/summary.json") || fail "no restart in the summary"
echo "$restart"
value() { echo "$restart" | grep -o "\"$1\": [a-z0-9.]*" | sed 's/.*: //'; }
[ "$(value exit_code)" = 0 ] || fail "the restarted robot exited $(value exit_code)"
[ "$(value recovered_at_s)" != null ] || fail "the restarted robot's pose never came back"
awk -v k="$(value killed_at_s)" -v r="$(value resumed_at_s)" 'BEGIN { exit !(k >= 4.9 && r > k) }' ||
  fail "resumed at $(value resumed_at_s) s, killed at $(value killed_at_s) s: the match time was not taken"
grep -q '"map_agreed": true' "$dir/summary.json" || fail "the restarted robot's map is not the team's"
grep -q '"children_ok": true' "$dir/summary.json" || fail "a robot process failed"
log="$dir/run/heading/robot_2.log"
[ "$(grep -c '^robot 2: survey' "$log")" -eq 2 ] || fail "robot_2.log does not hold both processes' surveys"
grep -q '^robot 2: rejoins at t = ' "$log" || fail "robot_2.log: no rejoin line"
awk -F'"t_s": ' 'NF > 1 { split($2, a, ","); if (a[1] + 0 < 4.0) early++ } END { exit !(early > 0) }' \
  "$dir/run/heading/poses_r2.jsonl" || fail "poses_r2.jsonl lost the poses from before the kill"
