#!/usr/bin/env bash
# The mentions check must catch what it is meant to catch and pass what it must pass: it runs on a small
# tree made here, once clean (expect success), once with each kind of mention planted (expect failure),
# once with the planted file allowlisted (success) and once with a stale allowlist line (failure).
#   mentions_selftest.sh CHECK SCRATCH_BASE
set -euo pipefail
check=${1:?usage: mentions_selftest.sh CHECK SCRATCH_BASE}
. "$(dirname "$0")/../support/scratch.sh"
scratch_dir "${2:?usage: mentions_selftest.sh CHECK SCRATCH_BASE}"
t=$scratch/tree
mkdir -p "$t/docs" "$t/modules/x"
printf 'The filter resolves the issue of symmetry. It issues a pose.\nround(x) rounds to nearest.\n' >"$t/docs/a.md"
printf '// a comment about a known issue\nint n = v[1]; // #include is fine\n' >"$t/modules/x/a.hpp"
printf '# nothing\n' >"$t/empty.txt"
"$check" "$t" "$t/empty.txt" >/dev/null 2>&1 || { echo "FAIL: a clean tree was refused" >&2; "$check" "$t" "$t/empty.txt" || true; exit 1; }
for m in 'measured in the tenth session' 'see issue #7' 'issue 12 asks' 'as round three showed' \
         "on the issue's worlds" 'what the issue asked for' 'PR #3' 'fixed in #42' 'this session'; do
  printf 'Some text, %s, more text.\n' "$m" >"$t/docs/b.md"
  if "$check" "$t" "$t/empty.txt" >/dev/null 2>&1; then echo "FAIL: not caught: '$m'" >&2; exit 1; fi
done
printf 'docs/b.md  # known\n' >"$t/allow.txt"
"$check" "$t" "$t/allow.txt" >/dev/null 2>&1 || { echo "FAIL: an allowlisted file was refused" >&2; exit 1; }
rm "$t/docs/b.md"
if "$check" "$t" "$t/allow.txt" >/dev/null 2>&1; then echo "FAIL: a stale allowlist line passed" >&2; exit 1; fi
echo "mentions self-test: ok"
