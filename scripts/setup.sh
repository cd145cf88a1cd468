#!/usr/bin/env bash
# Installs natlm's build dependencies from Debian 12's packages when any is missing.
# Safe to run again: it does nothing when everything is there.
set -euo pipefail
pkgs=(build-essential cmake pkg-config ccache
      libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
      libopencv-dev libeigen3-dev libboost-dev libboost-program-options-dev libboost-filesystem-dev libyaml-cpp-dev
      libgtest-dev libgmock-dev libbenchmark-dev libsodium-dev
      nftables)  # (nft: the loss rule of tests/demo/demo_survey_loss_test.sh netns)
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
