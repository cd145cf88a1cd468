# A scratch folder per shell test (the counterpart of scratch.hpp), sourced by tests/*/*_test.sh:
#   . "$(dirname "$0")/../support/scratch.sh"; scratch_dir "$base"; out="$scratch"
# scratch_dir BASE sets $scratch to BASE.<pid>, made fresh; the folder is removed when the script
# exits with status 0 and kept (its path printed) otherwise. (Not in a command substitution: the
# exit trap belongs to the script.)
scratch_dir() {
  scratch="$1.$$"
  rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
  trap 'rc=$?; if [ $rc -eq 0 ]; then rm -rf "$scratch"; else echo "scratch folder kept: $scratch" >&2; fi; exit $rc' EXIT
}
