#!/usr/bin/env bash
# The natlm CLI's conventions (docs/cli.md): --version, help CMD, a group's --help, "did you mean",
# stray arguments refused, exit codes 0 / 1 (failure) / 2 (usage), the internal demo robot hidden.
# Args: NATLM_EXE VERSION
set -u
natlm=$1; version=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
# expect RC PATTERN_IN_OUTPUT [!PATTERN_NOT_IN_OUTPUT] -- ARGS...
expect() {
  local rc=$1 want=$2 not=$3; shift 4
  "$natlm" "$@" >"$tmp/out" 2>&1
  local got=$?
  if [ "$got" != "$rc" ]; then echo "FAIL: natlm $* exited $got, not $rc"; cat "$tmp/out"; fails=$((fails + 1)); return; fi
  if [ -n "$want" ] && ! grep -qF -- "$want" "$tmp/out"; then
    echo "FAIL: natlm $*: no '$want' in:"; cat "$tmp/out"; fails=$((fails + 1)); return; fi
  if [ -n "$not" ] && grep -qF -- "$not" "$tmp/out"; then
    echo "FAIL: natlm $*: '$not' should not be in:"; cat "$tmp/out"; fails=$((fails + 1)); return; fi
  echo "ok: natlm $* -> $rc"
  # a refusal, noted with its message for the suite's tally (tests/support/refusals.hpp)
  if [ "$rc" != 0 ] && [ -n "${NATLM_REFUSALS:-}" ]; then
    printf 'CliConventions.%s\t%s\n' "${1:-none}" "$(grep -m1 -F -- "$want" "$tmp/out")" >>"$NATLM_REFUSALS"
  fi
}
expect 0 "natlm $version" "" -- --version
expect 2 "unexpected argument" "" -- --version extra
expect 0 "ring build" "demo robot" -- --help
expect 0 "exit codes: 0 success, 1 failure" "" -- help
expect 2 "usage: natlm <command>" "" --
expect 0 "--dataset" "" -- help ring build
expect 0 "usage: natlm ring build" "" -- ring build --help
expect 0 "ring distances" "locate" -- ring --help
expect 0 "ring show" "" -- help ring
expect 2 "ring build" "" -- ring
expect 2 "did you mean 'natlm locate'?" "" -- lcoate
expect 2 "did you mean 'natlm ring build'?" "" -- ring biuld
expect 2 "unknown command 'xyzzy'" "did you mean" -- xyzzy
expect 2 "unexpected argument 'stray'" "" -- run --config x.yml stray
expect 2 "did you mean '--config'?" "" -- run --confg x.yml
expect 2 "the option '--config' is required" "" -- run
expect 1 "config file not found" "" -- run --config "$tmp/none.yml"
expect 0 "natlm demo robot" "" -- demo robot --help
expect 2 "unknown option '--bogus'" "" -- --bogus
[ "$fails" -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
