#!/bin/sh
# The survey under loss: natlm demo with --drop-rate 0.3 (every robot drops 30% of the team
# messages it sends: survey chunks, digests, summaries), once with survey.repair 0 (every chunk sent
# once) and once as shipped (resends). Without the repair chunks are lost; with it every teammate's
# survey arrives complete, the maps agree and the survey stays within survey.max_messages.
# Args: NATLM_EXE CONFIG_DIR SCRATCH_BASE [netns]. With "netns" the loss is an nftables rule in a
# network namespace with only loopback dropping 30% of all UDP (discovery included) instead, and
# the figures are printed, not checked (exit 77 where no namespace or no nft).
set -eu
natlm=$1; config=$2; mode=${4:-}
. "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$3"; dir="$scratch"
if [ "$mode" = netns ]; then
  if ! unshare --net true 2>/dev/null; then echo "no network namespace here (needs root or user namespaces)"; exit 77; fi
  if ! command -v nft >/dev/null 2>&1; then echo "no nft (Debian package nftables)"; exit 77; fi
  if ! unshare --net sh -c 'nft add table inet t' 2>/dev/null; then echo "nft cannot add a table here"; exit 77; fi
fi
cp -r "$config" "$dir/norepair"  # the config with survey.repair 0, beside the shipped one
sed -i 's/^  repair: 1 /  repair: 0 /' "$dir/norepair/demo/demo.yml"
grep -q '^  repair: 0 ' "$dir/norepair/demo/demo.yml" || { echo "demo.yml has no 'repair: 1' line"; exit 1; }
# DDS domains of this test's own (the demo's default comes from its process id): base .. base + 3.
base=176; [ "$mode" = netns ] && base=184
field() {  # the survey's total of a key (its first occurrence in the summary)
  grep -o "\"$1\": [a-z0-9.]*" "$2" | head -1 | sed 's/.*: //'
}
run() {  # NAME CONFIG_DIR
  demo="'$natlm' demo --robots 3 --seconds 4 --seed 2 --quiet --domain-base $base --config-dir '$2' --out '$dir/$1' --summary '$dir/$1.json'"
  if [ "$mode" = netns ]; then
    unshare --net sh -c "ip link set lo up && ip -brief link | grep -v '^lo ' | grep . && exit 3;
      nft add table inet loss && nft add chain inet loss out '{ type filter hook output priority 0; }' &&
      nft add rule inet loss out meta l4proto udp numgen random mod 100 lt 30 drop || exit 4; $demo" \
      > "$dir/$1.txt" 2>&1 || { cat "$dir/$1.txt"; exit 1; }
  else
    sh -c "$demo --drop-rate 0.3" > "$dir/$1.txt" 2>&1 || { cat "$dir/$1.txt"; exit 1; }
  fi
  echo "$1: $(field received "$dir/$1.json") of $(field expected "$dir/$1.json") chunks received," \
       "$(field messages "$dir/$1.json") survey messages for 3 robots ($(field own_chunks "$dir/$1.json") chunks," \
       "$(field resent "$dir/$1.json") resent, $(field digests_sent "$dir/$1.json") digests)," \
       "every survey complete: $(field complete "$dir/$1.json"), maps agree: $(field map_agreed "$dir/$1.json")"
  grep -q '"children_ok": true' "$dir/$1.json" || { cat "$dir/$1.txt"; exit 1; }
}
run before "$dir/norepair"
run after "$config"
[ "$mode" = netns ] && exit 0
[ "$(field received "$dir/before.json")" -lt "$(field expected "$dir/before.json")" ] ||
  { echo "no chunk lost without the repair: the loss did not act"; exit 1; }
[ "$(field received "$dir/after.json")" -eq "$(field expected "$dir/after.json")" ] || { cat "$dir/after.txt"; exit 1; }
[ "$(field complete "$dir/after.json")" = true ] || { cat "$dir/after.txt"; exit 1; }
[ "$(field map_agreed "$dir/after.json")" = true ] || { cat "$dir/after.txt"; exit 1; }
max=$(grep -o '^  max_messages: [0-9]*' "$config/demo/demo.yml" | sed 's/.*: //')
[ "$(field messages "$dir/after.json")" -le $((3 * max)) ] || { echo "survey over budget"; exit 1; }
