#!/usr/bin/env bash
# scripts/figures.sh runs and writes what it promises: its cheapest subset (--quick --only speed) into
# this test's scratch folder, then the file is checked for the header (date, commit, machine, run time),
# the speed section, a number for each benchmark it names and the command that produced them.
# No figure is asserted (speed is the benchmarks' business, not a test's).
#   figures_test.sh ROOT BUILD SCRATCH_BASE
set -euo pipefail
root=${1:?usage: figures_test.sh ROOT BUILD SCRATCH_BASE} build=${2:?} base=${3:?}
. "$(dirname "$0")/../support/scratch.sh"
scratch_dir "$base"
out=$scratch/figures.md
"$root/scripts/figures.sh" --quick --only speed --build "$build" --out "$out" 2>"$scratch/stderr.log" ||
  { echo "FAIL: figures.sh exited $?" >&2; cat "$scratch/stderr.log" >&2; exit 1; }
fail() { echo "FAIL: $*" >&2; cat "$out" >&2; exit 1; }
[ -f "$out" ] || fail "no $out"
ls "$scratch"/.figures.md.* >/dev/null 2>&1 && fail "a temporary file was left beside $out"
grep -q '^# natlm' "$out" || fail "no title"
grep -Eq '^\| date \| [0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2} UTC \|' "$out" || fail "no date"
grep -Eq '^\| commit \| ([0-9a-f]{7,}( \(dirty\))?|unknown) \|' "$out" || fail "no commit"
grep -Eq '^\| machine \| [0-9]+ cores, ' "$out" || fail "no machine"
grep -Eq '^\| run time \| [0-9]+ s \|' "$out" || fail "no run time"
grep -q '^## Speed' "$out" || fail "no speed section"
grep -q '^## Heading' "$out" && fail "--only speed wrote the heading section"
for b in BM_Default BM_CrossCorrelation BM_Binning BM_FilterCycle12; do
  grep -Eq "^\| bench_[a-z]+ \| \`$b\` \| [0-9]+\.[0-9] µs \| [0-9]+\.[0-9] µs \| 2 \|" "$out" || fail "no figure for $b"
done
grep -q -- '--benchmark_format=json' "$out" || fail "the command is not in the file"
# A bad option is refused with a message and no file written.
if "$root/scripts/figures.sh" --only nonsense --out "$scratch/bad.md" 2>"$scratch/bad.log"; then fail "--only nonsense passed"; fi
grep -q "unknown section 'nonsense'" "$scratch/bad.log" || fail "no message for a bad section"
[ ! -e "$scratch/bad.md" ] || fail "a file was written for a bad option"
echo "figures.sh: ok"
