#!/usr/bin/env bash
# Installs what the fuzz build needs beyond scripts/setup.sh: clang 14 and its runtime libraries
# (libFuzzer, ASan, UBSan), from Debian 12's packages. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
pkgs=(clang-14 libclang-rt-14-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "natlm setup-fuzz: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
