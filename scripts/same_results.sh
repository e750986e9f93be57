#!/usr/bin/env bash
# Runs the commands whose numbers a refactoring must not change with two granlab builds and
# diffs their JSON, wall times aside. Usage:
#   scripts/same_results.sh BEFORE_BUILD_DIR AFTER_BUILD_DIR [WORK_DIR]
# Each build runs in its own folder under WORK_DIR (default /tmp/granlab-same) with the same
# relative output paths, so paths in the JSON agree; the source trees' data folders are
# named <data> in both. Exit 0 when every number is bit for bit the same.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
before=$(cd "$1" && pwd); after=$(cd "$2" && pwd); work=${3:-/tmp/granlab-same}
only=${SAME_RESULTS_ONLY:-}
cases=(
  "table1|table1 --json"
  "griffith_paper|griffith --json"
  "griffith_large|griffith --geometry large --json"
  "compare|compare --out compare --json"
)
for s in "$here"/data/scenes/*.toml; do
  n=$(basename "$s" .toml); cases+=("wave_$n|wave <data>/scenes/$n.toml --json")
done
run_all() {  # build dir, label
  local bin="$1/apps/granlab" data
  data=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$1/CMakeCache.txt")/data
  mkdir -p "$work/$2"
  for c in "${cases[@]}"; do
    local name=${c%%|*} args=${c#*|}
    [ -n "$only" ] && [[ ! "$name" =~ $only ]] && continue
    if [ ! -s "$work/$2/$name.json" ]; then
      echo "same_results: $2 $name" >&2
      # A command that fails is a result too: its exit code and last message are compared.
      local rc=0
      (cd "$work/$2" && "$bin" ${args//<data>/$data} > "$name.json.tmp" 2> "$name.log") || rc=$?
      if [ "$rc" -ne 0 ]; then
        printf '{"exit_code": %d, "message": %s}\n' "$rc" \
          "$(tail -n 1 "$work/$2/$name.log" | python3 -c 'import json,sys; print(json.dumps(sys.stdin.read().strip()))')" \
          > "$work/$2/$name.json.tmp"
      fi
      mv "$work/$2/$name.json.tmp" "$work/$2/$name.json"
      sed -i "s#$data#<data>#g" "$work/$2/$name.json"
    fi
  done
}
run_all "$before" before
run_all "$after" after
python3 "$here/scripts/json_diff.py" "$work/before" "$work/after"
