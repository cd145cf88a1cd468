#!/usr/bin/env bash
# Reruns natlm's headline figures and writes them, with the date, the commit, the machine and the
# exact command of each, to docs/figures.md (atomically: a temporary file beside it, then a rename).
#
#   scripts/figures.sh [--only heading|demo|faults|refusals|track|speed|latency|viewer] [--quick] [--out FILE] [--build DIR]
#
#   --only S   one section (repeatable); default: all of them
#   --quick    fewer frames, seeds, simulated seconds and repetitions (a test of the script, not figures)
#   --out F    where to write (default docs/figures.md)
#   --build D  the build folder with bin/natlm and the benchmarks (default build; scripts/build.sh)
#
# Shared data (dev-sim, dev-real-ita, dev-seq) is read from $NATLM_SHARED or ../shared/data when it is
# there; it is never copied: only its figures are written. Without it those rows say they were skipped.
# Every command runs under `timeout`; progress goes to stderr.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD

sections=()
quick=0
out=docs/figures.md
build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --only) sections+=("${2:?--only needs a section}"); shift 2 ;;
    --quick) quick=1; shift ;;
    --out) out=${2:?--out needs a file}; shift 2 ;;
    --build) build=${2:?--build needs a folder}; shift 2 ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "figures.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
  esac
done
only_flags=""
if [ ${#sections[@]} -gt 0 ]; then only_flags=$(printf ' --only %s' "${sections[@]}"); else sections=(heading demo faults refusals track speed latency viewer); fi
for s in "${sections[@]}"; do
  case "$s" in heading|demo|faults|refusals|track|speed|latency|viewer) ;; *) echo "figures.sh: unknown section '$s' (heading, demo, faults, refusals, track, speed, latency, viewer)" >&2; exit 2 ;; esac
done
want() { local s; for s in "${sections[@]}"; do [ "$s" = "$1" ] && return 0; done; return 1; }

natlm=$build/bin/natlm
for b in "$natlm"; do
  [ -x "$b" ] || { echo "figures.sh: $b not found: build first (scripts/build.sh)" >&2; exit 2; }
done
command -v python3 >/dev/null || { echo "figures.sh: python3 is needed to read the JSON figures" >&2; exit 2; }

shared=${NATLM_SHARED:-}
if [ -z "$shared" ] && [ -d ../shared/data ]; then shared=$(cd ../shared/data && pwd); fi

work=$(mktemp -d "${TMPDIR:-/tmp}/natlm-figures.XXXXXX")
trap 'rm -rf "$work"' EXIT
body=$work/body.md
: >"$body"
t_start=$(date +%s)
load_start=$(cut -d" " -f1-3 /proc/loadavg 2>/dev/null || echo unknown)

say() { echo "figures: $*" >&2; }
# run SECONDS CMD...: runs a command, bounded, its output in $work/last.log; the command is logged to
# $work/cmds (paths of the scratch folder shown as $W) for the section's "commands" block.
run() {
  local limit=$1; shift
  { printf '%q ' "$@"; echo; } | sed "s|$work|\$W|g; s|$root/||g; s/ \$//" |
    { if [ -n "$shared" ]; then sed "s|$shared|\$SHARED|g"; else cat; fi; } >>"$work/cmds"
  say "$*"
  if ! timeout "$limit" "$@" >"$work/last.log" 2>&1; then
    say "failed ($?): $*"; tail -5 "$work/last.log" >&2; return 1
  fi
}
commands_block() {  # writes the commands logged since the last call, then forgets them
  if [ -s "$work/cmds" ]; then
    { echo; echo 'Commands (`W` is a scratch folder, `SHARED` the shared data):'; echo; echo '```sh'; cat "$work/cmds"; echo '```'; } >>"$body"
  fi
  echo >>"$body"
  : >"$work/cmds"
}
: >"$work/cmds"

# ---------------------------------------------------------------------------------------------------
# (a) Heading: the report's methods and the default on each dataset.
heading_dataset() {  # NAME DIR
  local name=$1 d=$2 r=$work/$1.ring.yml x=$work/$1.results.jsonl j=$work/$1.scores.json
  if ! run 900 "$natlm" ring build --dataset "$d" --out "$r" ||
     ! run 1800 "$natlm" locate --dataset "$d" --ring "$r" --method all --out "$x" ||
     ! run 600 "$natlm" evaluate --dataset "$d" --results "$x" --json "$j"; then
    echo "| $name | (failed: $(tail -1 "$work/last.log" | tr '|' '/')) | | | | | |" >>"$work/heading_rows"
    return 0
  fi
  python3 - "$name" "$j" >>"$work/heading_rows" <<'PY'
import json, sys
name, path = sys.argv[1], sys.argv[2]
doc = json.load(open(path))
def f(v, d=1):
    return "—" if v is None else f"{v:.{d}f}"
for m in doc["methods"]:
    a = m["all"]
    print(f"| {name} | {m['method']} | {a['frames']} | {f(a['global_max_pct'])} | {f(a['within_10deg_pct'])} | "
          f"{f(a['mean_nll_per_deg'], 2)} | {f(a['correct_half_pct'])} | "
          f"{a['confident_wrong_half']} of {a['confident_frames']} |")
PY
}
if want heading; then
  say "section heading"
  : >"$work/heading_rows"
  notes=()
  if [ "$quick" = 1 ]; then
    frames=20; worlds=("lab:--preset lab --seed 11")
    notes+=("--quick: one world of 20 frames, no shared data")
  else
    frames=150
    worlds=("lab:--preset lab --seed 11" "rw5:--random-world 5 --seed 12" "rw7:--random-world 7 --seed 14"
            "venue:--preset venue --seed 13")
    for ds in dev-sim dev-real-ita; do
      if [ -n "$shared" ] && [ -f "$shared/$ds/dataset.yml" ]; then
        heading_dataset "$ds" "$shared/$ds"
      else
        notes+=("$ds skipped: not found (set NATLM_SHARED to the folder holding it, or place it at ../shared/data)")
      fi
    done
  fi
  for w in "${worlds[@]}"; do
    name=${w%%:*}; read -r -a args <<<"${w#*:}"
    if run 1800 "$natlm" sim frames "${args[@]}" --frames "$frames" --out "$work/$name"; then
      heading_dataset "$name" "$work/$name"
    else
      echo "| $name | (the simulator failed) | | | | | |" >>"$work/heading_rows"
    fi
  done
  {
    echo "## Heading"
    echo
    echo "Per dataset and method, over every frame with a truth (\`natlm evaluate\`, docs/evaluate.md):"
    echo "the global maximum within 5 degrees of the truth, within 10 degrees, the negative log density"
    echo "per degree at the truth (uniform: 5.89), the argmax on the correct half, and the frames whose"
    echo "argmax is on the wrong half among the most confident half of the frames. dev-sim and"
    echo "dev-real-ita are shared data outside the repository; lab, rw5, rw7 and venue are rendered here."
    echo
    echo "| dataset | method | frames | global max % | within 10° % | NLL/deg | correct half % | wrong half in the most confident half |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
    cat "$work/heading_rows"
    for n in "${notes[@]}"; do echo; echo "($n.)"; done
  } >>"$body"
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
# (b) The demo: the simulated match, with and without the pick-up signal.
if want demo; then
  say "section demo"
  if [ "$quick" = 1 ]; then seeds=(1); dargs=(--seconds 10); else seeds=(1 2 3); dargs=(); fi
  : >"$work/demo_rows"
  for seed in "${seeds[@]}"; do
    for variant in pickup no-pickup; do
      extra=(); [ "$variant" = no-pickup ] && extra=(--no-pickup)
      j=$work/demo_${seed}_$variant.json
      if run 900 "$natlm" demo --seed "$seed" "${dargs[@]}" "${extra[@]}" --out "$work/demo_${seed}_$variant" \
           --summary "$j" --quiet; then
        python3 - "$seed" "$variant" "$j" >>"$work/demo_rows" <<'PY'
import json, sys
seed, variant, path = sys.argv[1:4]
s = json.load(open(path))
def f(v, d=1, unit=""):
    return "—" if v is None else f"{v:.{d}f}{unit}"
print(f"| {seed} | {'yes' if variant == 'pickup' else 'no (`--no-pickup`)'} | {f(s.get('correct_half_pct'))} | "
      f"{f(s.get('median_position_error_m'), 3)} | {s.get('recovered')} / {s.get('kidnaps')} | "
      f"{f(s.get('recover_median_s'), 2)} / {f(s.get('recover_max_s'), 2)} | {s.get('max_team_payload_bytes')} | "
      f"{f(s.get('wall_s'), 0)} |")
PY
      else
        echo "| $seed | $variant | (failed: $(tail -1 "$work/last.log" | tr '|' '/')) | | | | | |" >>"$work/demo_rows"
      fi
    done
  done
  {
    echo "## Demo"
    echo
    echo "\`natlm demo\` (docs/demo.md): three robots, one process each, over Fast DDS on loopback, scored"
    echo "against the simulator's truth. Correct half over the settled rows; kidnaps recovered and the"
    echo "time to recover (median / max over the recovered ones); the largest team summary payload."
    [ "$quick" = 1 ] && { echo; echo "(--quick: one seed, 10 simulated seconds.)"; }
    echo
    echo "| seed | pick-up signal | correct half % | median position error m | kidnaps recovered | recovery median / max s | max team payload B | wall s |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
    cat "$work/demo_rows"
  } >>"$body"
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
# (b2) Faults: the demo with 30% of the team messages dropped, and with a robot process killed and
# started again mid-match.
if want faults; then
  say "section faults"
  if [ "$quick" = 1 ]; then fsec=(--seconds 8); else fsec=(--seconds 40); fi
  : >"$work/fault_rows"
  for variant in none drop restart; do
    extra=()
    case $variant in
      drop) extra=(--drop-rate 0.3) ;;
      restart) extra=(--speed 1 --restart-robot 2@5) ;;
    esac
    j=$work/fault_$variant.json
    if run 900 "$natlm" demo --seed 2 "${fsec[@]}" "${extra[@]}" --out "$work/fault_$variant" --summary "$j" --quiet; then
      python3 - "$variant" "$j" >>"$work/fault_rows" <<'PY'
import json, sys
variant, path = sys.argv[1:3]
s = json.load(open(path))
sv = s.get("survey") or {}
r = s.get("restart")
def f(v, d=1):
    return "—" if v is None else f"{v:.{d}f}"
name = {"none": "no fault", "drop": "`--drop-rate 0.3`", "restart": "`--restart-robot 2@5` (`--speed 1`)"}[variant]
rs = "—" if not r else (f"killed {f(r.get('killed_at_s'))} s, resumed {f(r.get('resumed_at_s'))} s, "
                        f"within 0.5 m / 30 deg at {f(r.get('recovered_at_s'))} s, exit {r.get('exit_code')}")
print(f"| {name} | {f(s.get('correct_half_pct'))} | {f(s.get('median_position_error_m'), 3)} | "
      f"{sv.get('received')} / {sv.get('expected')} | {'yes' if sv.get('complete') else 'no'} | "
      f"{'yes' if sv.get('map_agreed') else 'no'} | {sv.get('messages')} | {rs} |")
PY
    else
      echo "| $variant | (failed: $(tail -1 "$work/last.log" | tr '|' '/')) | | | | | | |" >>"$work/fault_rows"
    fi
  done
  {
    echo "## Faults"
    echo
    echo "\`natlm demo\` (seed 2, three robots, ${fsec[1]} s) without a fault, with every robot dropping 30% of"
    echo "the team messages it sends (survey chunks and digests, team summaries), and with robot 2's"
    echo "process killed (SIGKILL) at t = 5 s and started again 11 s later (docs/demo.md). Survey: chunks"
    echo "received by teammates of those sent, every teammate's survey complete, every robot's map the"
    echo "same (crc), messages spent (the budget allows 240)."
    echo
    echo "| run | correct half % | median position error m | survey chunks | every survey complete | maps agree | survey messages | restart |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
    cat "$work/fault_rows"
  } >>"$body"
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
# (b3) Bad inputs: every refusal the suite's tests check, with natlm's message for it
# (tests/support/refusals.hpp: each test that catches an error notes it; the CLI test its refusals).
if want refusals; then
  say "section refusals"
  rf=$work/refusals.txt
  : >"$rf"
  if run 1800 env NATLM_REFUSALS="$rf" ctest --test-dir "$build" -j2 -LE docs; then
    ok=passed
  else
    ok="failed: $(grep -c 'Failed' "$work/last.log") test(s)"
  fi
  {
    echo "## Bad inputs"
    echo
    echo "The suite's tests (all but the docs label; $ok) feed natlm bad input and check its"
    echo "error: every such refusal is noted with the message (tests/support/refusals.hpp, NATLM_REFUSALS)."
    echo "Per test suite: refusals noted, distinct messages, and one of them."
    echo
    python3 - "$rf" "$root" <<'PY'
import collections, re, sys
notes = [l.rstrip("\n").split("\t", 1) for l in open(sys.argv[1], errors="replace") if "\t" in l]
by = collections.defaultdict(list)
for test, msg in notes:
    by[test.split(".")[0]].append(msg)
tests = {t for t, _ in notes}
print(f"{len(notes)} refusals noted by {len(tests)} tests in {len(by)} suites, "
      f"{len({m for _, m in notes})} distinct messages.")
print()
print("| suite | refusals | distinct messages | e.g. |")
print("| --- | --- | --- | --- |")
for suite in sorted(by, key=lambda s: -len(by[s])):
    msgs = by[suite]
    eg = re.sub(r"/tmp/natlm-test/[^/ ]+/", "", min(set(msgs), key=len)).replace(sys.argv[2] + "/", "").replace("|", "/")
    eg = eg if len(eg) <= 110 else eg[:107] + "..."
    print(f"| {suite} | {len(msgs)} | {len(set(msgs))} | {eg} |")
PY
  } >>"$body"
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
# (c) dev-seq: the filter with the real heading chain on a foreign simulator's match.
if want track; then
  say "section track"
  {
    echo "## Tracking (dev-seq)"
    echo
    echo "\`natlm track\` (docs/mhkf.md) with the default estimator on dev-seq, a three-robot match from"
    echo "another simulator (shared data, no pick-up column), scored by \`natlm evaluate --poses\`."
    echo
  } >>"$body"
  d=${shared:+$shared/dev-seq}
  if [ "$quick" = 1 ] || [ -z "$d" ] || [ ! -f "$d/dataset.yml" ]; then
    why="dev-seq not found (set NATLM_SHARED or place it at ../shared/data)"
    [ "$quick" = 1 ] && why="--quick"
    echo "(Skipped: $why.)" >>"$body"
  elif run 900 "$natlm" ring build --dataset "$d" --out "$work/seq.ring.yml" &&
       run 1800 "$natlm" track --dataset "$d" --ring "$work/seq.ring.yml" --out "$work/seq.poses.jsonl" &&
       run 600 "$natlm" evaluate --dataset "$d" --poses "$work/seq.poses.jsonl" --json "$work/seq.json"; then
    python3 - "$work/seq.json" >>"$body" <<'PY'
import json, sys
o = json.load(open(sys.argv[1]))["overall"]
def f(v, d=1):
    return "—" if v is None else f"{v:.{d}f}"
print("| correct half (all rows) % | settled % | kidnaps recovered | recovery median / max s | position median / p95 m |")
print("| --- | --- | --- | --- | --- |")
print(f"| {f(o['correct_half_pct'])} | {f(o['correct_half_settled_pct'])} | {o['recovered']} / {o['kidnaps']} | "
      f"{f(o['recover_median_s'], 2)} / {f(o['recover_max_s'], 2)} | {f(o['position_median_m'], 3)} / {f(o['position_p95_m'], 2)} |")
PY
  else
    echo "(Failed: $(tail -1 "$work/last.log").)" >>"$body"
  fi
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
# (d) Speed: Google Benchmark medians, CPU time per iteration.
bench_rows() {  # JSON LABEL
  python3 - "$1" "$2" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
rows = {}
for b in doc["benchmarks"]:
    if b.get("run_type") == "aggregate" and b.get("aggregate_name") not in ("median",):
        continue
    name = b.get("run_name", b["name"])
    if b.get("run_type") == "aggregate" or name not in rows:
        rows[name] = (b["cpu_time"], b["real_time"], b["time_unit"], b.get("repetitions", 1))
for name, (cpu, real, unit, reps) in rows.items():
    u = "µs" if unit == "us" else unit
    print(f"| {sys.argv[2]} | `{name}` | {cpu:.1f} {u} | {real:.1f} {u} | {reps} |")
PY
}
if want speed; then
  say "section speed"
  if [ "$quick" = 1 ]; then reps=2; mintime=0.02; else reps=5; mintime=0.5; fi
  : >"$work/speed_rows"
  bench_ok=0
  for spec in "bench_heading:^(BM_Default|BM_CrossCorrelation|BM_Binning)\$" "bench_mhkf:^BM_FilterCycle"; do
    b=${spec%%:*}; filter=${spec#*:}
    if [ ! -x "$build/bin/$b" ]; then
      echo "| $b | (not built: NATLM_BUILD_BENCH=OFF or its module left out) | | | |" >>"$work/speed_rows"
      continue
    fi
    if run 900 "$build/bin/$b" "--benchmark_filter=$filter" "--benchmark_repetitions=$reps" \
         "--benchmark_min_time=$mintime" --benchmark_report_aggregates_only=true --benchmark_format=json \
         "--benchmark_out=$work/$b.json" --benchmark_out_format=json; then
      bench_rows "$work/$b.json" "$b" >>"$work/speed_rows"
      bench_ok=1
    else
      echo "| $b | (failed: $(tail -1 "$work/last.log" | tr '|' '/')) | | | |" >>"$work/speed_rows"
    fi
  done
  {
    echo "## Speed"
    echo
    echo "Google Benchmark (tests/bench), one core, medians over the repetitions. bench_heading: one"
    echo "frame's estimate from a 320-column band of 45 rows against a 0.25-degree ring with the shipped"
    echo "config/heading.yml (BM_Default), the report's methods (BM_CrossCorrelation, BM_Binning);"
    echo "bench_mhkf: one filter cycle (predict, heading update, feature updates). The machine is shared:"
    echo "the load average when the script started is in the header; figures move by 30% between runs."
    echo
    echo "| benchmark | name | CPU time | wall time | repetitions |"
    echo "| --- | --- | --- | --- | --- |"
    cat "$work/speed_rows"
  } >>"$body"
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
# (e) DDS latency: the interop test's natlm writer -> the subscriber fastddsgen generates.
if want latency; then
  say "section latency"
  {
    echo "## DDS latency"
    echo
    echo "natlm's HeadingLikelihood writer to the subscriber \`fastddsgen -example\` generates from the"
    echo "installed IDL, UDP loopback, 30 Hz, one host's clock (tests/interop)."
    echo
  } >>"$body"
  if [ "$quick" = 1 ]; then
    echo "(Skipped: --quick.)" >>"$body"
  elif [ ! -f "$build/CTestTestfile.cmake" ]; then
    echo "(Skipped: no configured build at $build.)" >>"$body"
  elif run 300 ctest --test-dir "$build" -R '^interop\.|StockClient' -V; then
    line=$(grep -o 'natlm writer -> generated subscriber.*' "$work/last.log" | head -1 || true)
    if [ -n "$line" ]; then echo "$line" | sed 's/^/    /' >>"$body"; else echo "(No latency line: the interop tests did not run; built without them?)" >>"$body"; fi
  else
    echo "(Failed: the interop tests did not pass; see \`ctest --test-dir build -R interop -V\`.)" >>"$body"
  fi
  commands_block
fi

if want viewer; then
  # natlm view on a recorded 20 s match, two screenshots in Debian's chromium (tools/view-check):
  # docs/figures/viewer_1.png and viewer_2.png (a full run only: --quick writes no picture).
  say "section viewer"
  {
    echo "## Viewer"
    echo
    echo "\`natlm view\` (docs/viewer.md) on a 20 s match recorded by \`natlm demo --record --record-frames 6\`, in headless chromium."
    echo
  } >>"$body"
  if [ "$quick" = 1 ]; then
    echo "(Skipped: --quick.)" >>"$body"
  elif ! command -v node >/dev/null || [ ! -d tools/view-check/node_modules ]; then
    echo "(Skipped: node or tools/view-check/node_modules missing: scripts/setup.sh installs them.)" >>"$body"
  elif run 600 "$natlm" demo --robots 3 --seconds 20 --seed 1 --record "$work/view.mcap" --record-frames 6 --out "$work/view_demo" --quiet; then
    port=$(( 20000 + RANDOM % 20000 ))
    timeout 120 "$natlm" view --file "$work/view.mcap" --ring "$work/view_demo/ring.yml" --port "$port" >"$work/view.log" 2>&1 &
    vpid=$!
    sleep 2
    shots=0
    for k in 1 2; do
      if run 90 node tools/view-check/check.mjs "http://127.0.0.1:$port/" "$work/shot$k" $(( 6 * k )); then
        mkdir -p docs/figures
        cp "$work/shot$k/view.png" "docs/figures/.viewer_$k.png.tmp" && mv -f "docs/figures/.viewer_$k.png.tmp" "docs/figures/viewer_$k.png"
        shots=$((shots + 1))
        grep '^{' "$work/last.log" | tail -1 >"$work/shot$k.json" || true
        python3 - "$work/shot$k.json" "$k" >>"$body" <<'PY' || true
import json, sys
r = json.load(open(sys.argv[1]))
print(f"- screenshot {sys.argv[2]}: {len(r['canvases'])} canvases drawn, {len(r.get('cameras', []))} camera frames "
      f"shown, {r['messages']} messages, {r['rate_hz']:.0f} heading messages/s at the page")
PY
      fi
    done
    kill "$vpid" 2>/dev/null || true
    echo "- $shots screenshot(s) written to docs/figures/viewer_1.png, viewer_2.png" >>"$body"
  else
    echo "(Failed: the recorded match did not run.)" >>"$body"
  fi
  commands_block
fi

# ---------------------------------------------------------------------------------------------------
elapsed=$(( $(date +%s) - t_start ))
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
# (dirty: changes beyond what this script writes itself, the figures file, its pictures and the README's table)
if [ -n "$(git status --porcelain 2>/dev/null | grep -v -e " ${out#./}\$" -e ' docs/figures/' -e ' README.md$' || true)" ]; then
  commit="$commit (dirty)"
fi
cpu=$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //' || echo unknown)
mkdir -p "$(dirname "$out")"
tmp=$(mktemp "$(dirname "$out")/.figures.md.XXXXXX")
{
  echo "# natlm's figures"
  echo
  echo "Written by \`scripts/figures.sh$( [ "$quick" = 1 ] && echo ' --quick')$only_flags\`; rerun it after a change"
  echo "and commit the result with the change. Do not edit by hand."
  echo
  echo "| | |"
  echo "| --- | --- |"
  echo "| date | $(date -u '+%Y-%m-%d %H:%M UTC') |"
  echo "| commit | $commit |"
  echo "| machine | $(nproc) cores, $cpu |"
  echo "| load average at start | $load_start |"
  echo "| run time | ${elapsed} s |"
  echo
  cat "$body"
} >"$tmp"
grep -q '^## ' "$tmp" || { echo "figures.sh: nothing written" >&2; rm -f "$tmp"; exit 1; }
mv -f "$tmp" "$out"
say "wrote $out in ${elapsed} s"

# README.md's headline table (between its "figures:begin" and "figures:end" markers) is taken from
# the same run, on a full run into the default file only: the README never quotes a figure that
# docs/figures.md does not hold.
readme=README.md
if [ "$quick" = 0 ] && [ -z "$only_flags" ] && [ "$out" = docs/figures.md ] && grep -q 'figures:begin' "$readme"; then
  python3 - "$readme" "$work" "$(date -u '+%Y-%m-%d')" "$commit" <<'PY'
import os, sys
readme, work, date, commit = sys.argv[1:5]
def rows(name):
    path = os.path.join(work, name)
    return [l.rstrip("\n") for l in open(path)] if os.path.exists(path) else []
cells = lambda l: [c.strip() for c in l.strip().strip("|").split("|")]
out = [f"<!-- figures:begin (scripts/figures.sh, {date}, {commit}) -->", "",
       "| heading, default method | frames | global max % | within 10° % | NLL/deg | wrong half in the most confident half |",
       "| --- | --- | --- | --- | --- | --- |"]
for l in rows("heading_rows"):
    c = cells(l)
    if len(c) >= 8 and c[1] == "default":
        out.append(f"| {c[0]} | {c[2]} | {c[3]} | {c[4]} | {c[5]} | {c[7]} |")
out += ["", "| demo seed | pick-up signal | correct half % | position median m | kidnaps recovered | recovery median / max s | max team payload B |",
        "| --- | --- | --- | --- | --- | --- | --- |"]
for l in rows("demo_rows"):
    c = cells(l)
    if len(c) >= 7:
        out.append("| " + " | ".join(c[:7]) + " |")
out += ["", "| demo fault (seed 2) | correct half % | position median m | survey chunks | every survey complete | maps agree | restart |",
        "| --- | --- | --- | --- | --- | --- | --- |"]
for l in rows("fault_rows"):
    c = cells(l)
    if len(c) >= 8:
        out.append("| " + " | ".join(c[:6] + c[7:8]) + " |")
out += ["", "| benchmark | CPU time per call |", "| --- | --- |"]
for l in rows("speed_rows"):
    c = cells(l)
    if len(c) >= 3 and c[1].strip("`") in ("BM_Default", "BM_CrossCorrelation", "BM_FilterCycle12"):
        out.append(f"| {c[1]} | {c[2]} |")
out += ["", "<!-- figures:end -->"]
text = open(readme).read()
a, b = text.index("<!-- figures:begin"), text.index("<!-- figures:end -->") + len("<!-- figures:end -->")
tmp = readme + ".tmp"
with open(tmp, "w") as f:
    f.write(text[:a] + "\n".join(out) + text[b:])
os.replace(tmp, readme)
PY
  say "updated the headline table in $readme"
  # The README's picture: seed 1's paths and robot 1's heading likelihood over time.
  for png in paths heading_r1; do
    src=$work/demo_1_pickup/heading/$png.png
    if [ -f "$src" ]; then cp "$src" "docs/figures/.demo_$png.png.tmp" && mv -f "docs/figures/.demo_$png.png.tmp" "docs/figures/demo_$png.png"; fi
  done
fi
