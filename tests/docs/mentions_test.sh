#!/usr/bin/env bash
# Checks that no file under docs/, README.md or modules/ refers to rounds of work, sessions, pull
# requests or tracker issues: the docs and comments say how things are; the history is in the git log.
#   mentions_test.sh ROOT [ALLOWLIST]
# ROOT is the checkout to scan. ALLOWLIST (default ROOT/tests/docs/mentions_allowlist.txt) names files,
# relative to ROOT, whose mentions are known and not yet rewritten; '#' starts a comment. An entry whose
# file no longer has any mention fails the check too, so the list only shrinks.
set -euo pipefail
root=${1:?usage: mentions_test.sh ROOT [ALLOWLIST]}
allow=${2:-$root/tests/docs/mentions_allowlist.txt}

# The patterns (extended regular expressions, matched case-insensitively), one concern each:
patterns=(
  '\b(first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|eleventh|twelfth|thirteenth|fourteenth|fifteenth|this|that|previous|next|last|earlier|later|one|[0-9]+(st|nd|rd|th)) (work )?sessions?\b'  # "the tenth session", "this session"
  '\bsessions? [0-9]+'                             # "session 12"
  '\b(first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth|eleventh|twelfth|thirteenth|fourteenth|fifteenth|last|previous|next) rounds?\b'
  '\brounds? (of work|one|two|three|four|five|six|seven|eight|nine|ten|[0-9]+)\b'   # "round three"
  '\bissues? #?[0-9]+'                              # "issue #7", "issue 7", "issues #6 and #7"
  '\bthe issue'"'"'?s\b'                            # "the issue's worlds": the tracker's issue
  '\bthe issue (asks|asked|expects|expected|allows|allowed|wants|wanted|says|said|names|named|requires|required)\b'
  '\b(PR|pull request) ?#?[0-9]+'                   # "PR #12", "pull request 3"
  '(^|[[:space:](])#[0-9]+\b'                       # a bare "#7" reference
)
# The English word "issue" in other senses ("a known issue", "issues a command") is not matched: only
# a number after it or "the issue" as the tracker's (its possessive, or it asking/allowing/expecting).

regex=$(IFS='|'; echo "${patterns[*]}")
cd "$root"
targets=()
for t in docs README.md modules; do [ -e "$t" ] && targets+=("$t"); done
# (prose and code comments; not style sheets and scripts of the web page, whose "#203040" are colours)
excludes=(--exclude='*.css' --exclude='*.js' --exclude='*.html' --exclude='*.svg')
[ ${#targets[@]} -gt 0 ] || { echo "mentions: nothing to scan under $root" >&2; exit 2; }

declare -A allowed=()
if [ -f "$allow" ]; then
  while IFS= read -r line || [ -n "$line" ]; do
    line=${line%%#*}; line=${line//[[:space:]]/}
    [ -n "$line" ] && allowed[$line]=1
  done <"$allow"
fi

hits=$(grep -rnIiE "${excludes[@]}" -- "$regex" "${targets[@]}" || true)
declare -A seen=()
bad=0
while IFS= read -r h; do
  [ -n "$h" ] || continue
  f=${h%%:*}
  seen[$f]=1
  if [ -z "${allowed[$f]:-}" ]; then
    echo "mention: $h" >&2
    bad=$((bad + 1))
  fi
done <<<"$hits"
stale=0
for f in "${!allowed[@]}"; do
  if [ -z "${seen[$f]:-}" ]; then
    echo "mentions: $f is in $allow but has no mention left: remove it from the list" >&2
    stale=$((stale + 1))
  fi
done
known=0
for f in "${!seen[@]}"; do [ -n "${allowed[$f]:-}" ] && known=$((known + 1)); done
echo "mentions: ${bad} outside the allowlist, ${known} allowlisted file(s) still with mentions, ${stale} stale allowlist entries"
[ "$bad" -eq 0 ] && [ "$stale" -eq 0 ]
