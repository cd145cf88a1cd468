#!/usr/bin/env bash
# Installs natlm's build dependencies from Debian 12's packages when any is missing.
# Safe to run again: it does nothing when everything is there.
#   scripts/setup.sh           what the build and the tests need
#   scripts/setup.sh --docs    that and what the docs' figures need (graphviz: docs/figures/*.dot -> .svg,
#                              the CMake target docs-figures); the tests never need it
set -euo pipefail
docs=0
case "${1:-}" in
  "") ;;
  --docs) docs=1 ;;
  *) echo "setup.sh: unknown option '$1' (--docs)" >&2; exit 2 ;;
esac
pkgs=(build-essential cmake pkg-config ccache
      libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
      libopencv-dev libeigen3-dev libboost-dev libboost-program-options-dev libboost-filesystem-dev libyaml-cpp-dev libyaml-dev
      libgtest-dev libgmock-dev libbenchmark-dev libsodium-dev nodejs
      nlohmann-json3-dev chromium
      zlib1g-dev nftables)  # (nft: the loss rule of tests/demo/demo_survey_loss_test.sh netns)
if [ "$docs" = 1 ]; then pkgs+=(graphviz); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm: Debian's package, unless the installed nodejs brings its own (a nodejs that conflicts with it)
command -v npm >/dev/null 2>&1 || missing+=(npm)
if [ ${#missing[@]} -ne 0 ]; then
  echo "natlm setup: installing ${missing[*]}" >&2
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
# The node tools the tests run, npm packages pinned by their lock files: tools/mcap-check (an
# independent MCAP reader) and tools/view-check (drives Debian's chromium; downloads no browser).
for check in "$(cd "$(dirname "$0")/.." && pwd)"/tools/{mcap-check,view-check}; do
  if [ ! -f "$check/node_modules/.package-lock.json" ] || [ "$check/package-lock.json" -nt "$check/node_modules/.package-lock.json" ]; then
    echo "natlm setup: npm ci in $check" >&2
    (cd "$check" && npm ci --no-audit --no-fund --loglevel=error)
  fi
done
