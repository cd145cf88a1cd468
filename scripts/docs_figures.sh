#!/usr/bin/env bash
# Renders every Graphviz source docs/figures/*.dot to the .svg beside it (atomically: a temporary file,
# then a rename). Needs graphviz (scripts/setup.sh --docs). Also the CMake target docs-figures.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v dot >/dev/null || { echo "docs_figures.sh: graphviz's dot not found: scripts/setup.sh --docs" >&2; exit 2; }
shopt -s nullglob
for src in docs/figures/*.dot; do
  svg=${src%.dot}.svg
  tmp=$(mktemp "${svg}.XXXXXX")
  if ! dot -Tsvg "$src" -o "$tmp" || ! grep -q '<svg' "$tmp"; then
    rm -f "$tmp"; echo "docs_figures.sh: $src did not render" >&2; exit 1
  fi
  chmod 644 "$tmp"
  mv -f "$tmp" "$svg"
  echo "docs_figures.sh: $src -> $svg" >&2
done
