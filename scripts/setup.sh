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
      libopencv-dev libeigen3-dev libboost-dev libboost-program-options-dev libboost-filesystem-dev libyaml-cpp-dev
      libgtest-dev libgmock-dev libbenchmark-dev libsodium-dev)
if [ "$docs" = 1 ]; then pkgs+=(graphviz); fi
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "natlm setup: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
