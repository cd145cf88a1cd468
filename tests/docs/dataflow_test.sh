#!/usr/bin/env bash
# The data-flow figure names the topics as the code does: every topic in docs/figures/dataflow.dot is a
# port of some module declaration (modules/*/include/natlm/*/*_module.hpp) or a row of docs/topics.md,
# and every topic a module declares or docs/topics.md lists is in the figure; the rendered .svg exists
# and carries every one of them too (run scripts/docs_figures.sh after editing the .dot).
#   dataflow_test.sh ROOT
set -euo pipefail
root=${1:?usage: dataflow_test.sh ROOT}
cd "$root"
dot_file=docs/figures/dataflow.dot svg=docs/figures/dataflow.svg
[ -f "$dot_file" ] || { echo "dataflow: $dot_file missing" >&2; exit 1; }
[ -f "$svg" ] || { echo "dataflow: $svg missing: scripts/docs_figures.sh" >&2; exit 1; }
in_dot=$(grep -v '^ *//' "$dot_file" | grep -o 'label="natlm/[a-z_/]*' | sed 's/label="//' | sort -u)
declared=$(cat modules/*/include/natlm/*/*_module.hpp | grep -o '"natlm/[a-z_/]*"' | tr -d '"' | sort -u)
listed=$(grep '^| `natlm/' docs/topics.md | sed 's/^| `\([^`]*\)`.*/\1/' | sort -u)
known=$(printf '%s\n%s\n' "$declared" "$listed" | sort -u)
bad=0
for t in $in_dot; do
  grep -qx "$t" <<<"$known" || { echo "dataflow: $t is in the figure but no module declares it and docs/topics.md does not list it" >&2; bad=1; }
done
for t in $known; do
  grep -qx "$t" <<<"$in_dot" || { echo "dataflow: $t (declared or listed) is missing from the figure" >&2; bad=1; }
  grep -q ">$t" "$svg" || { echo "dataflow: $t is missing from $svg: re-render (scripts/docs_figures.sh)" >&2; bad=1; }
done
n=$(wc -w <<<"$in_dot")
[ "$n" -ge 8 ] || { echo "dataflow: only $n topics found in the figure" >&2; bad=1; }
[ $bad -eq 0 ] && echo "dataflow: $n topics, all declared or listed, all drawn"
