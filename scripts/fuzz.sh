#!/usr/bin/env bash
# Builds the fuzz preset (clang-14: every natlm source instrumented for libFuzzer, with ASan and
# UBSan including float-cast-overflow; build-fuzz/) and runs each fuzz target for SECONDS (default
# 20) from its committed seeds (tests/fuzz/corpus/<target>/, read only; new inputs go to a scratch
# folder). Prints executions and coverage per target; exits 1 on the first crash, leak, timeout or
# sanitizer finding (the reproducer is kept under build-fuzz/findings/<target>/).
# NATLM_FUZZ_SEED (default 1) fixes libFuzzer's random seed, so that the same code is fed the same
# inputs on every run; 0 draws a new seed each run.
#   scripts/fuzz.sh [SECONDS] [TARGET ...]      e.g. scripts/fuzz.sh 60 team_summary
#   NATLM_FUZZ_SEED=0 scripts/fuzz.sh 600       ten minutes per target, a new draw
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
shift || true
scripts/setup-fuzz.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
targets=("$@")
seed=${NATLM_FUZZ_SEED:-1}
case "$seed" in '' | *[!0-9]*) echo "fuzz: NATLM_FUZZ_SEED must be a whole number (0: a new seed each run)" >&2; exit 2 ;; esac
if [ ${#targets[@]} -eq 0 ]; then
  targets=(team_summary survey_chunk survey_digest verify_sample dataset_csv dataset_yml config ring_file results_line mcap_file)
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS="detect_leaks=1:new_delete_type_mismatch=0" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
printf '%-14s %12s %10s %8s %6s\n' target executions exec/s cov ft
status=0
for t in "${targets[@]}"; do
  seeds=tests/fuzz/corpus/$t
  [ -d "$seeds" ] || { echo "fuzz: no seed corpus $seeds" >&2; exit 1; }
  mkdir -p "$work/$t" "build-fuzz/findings/$t"
  log=$work/$t.log
  if ! build-fuzz/bin/fuzz_$t "$work/$t" "$seeds" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
       -max_len=4096 -seed="$seed" -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$t/" >"$log" 2>&1; then
    echo "fuzz: $t FAILED (reproducer under build-fuzz/findings/$t/):" >&2
    tail -40 "$log" >&2
    status=1
    continue
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %12s %10s %8s %6s\n' "$t" "$runs" "$rate" "$cov" "$ft"
done
exit $status
