#!/usr/bin/env bash
# The target-rock study's wall time on 1 and 2 MPI ranks, and whether the answers agree
# (docs/scaling.md). Run from anywhere once built; each run starts from a fresh log, with the
# deposition cache as it is (run twice to time warm caches only).
#   bash scripts/scaling.sh [STUDY] [RANKS...]     (default: data/studies/target_rock.toml 1 2)
# Prints one line per run: ranks, threads per rank, wall seconds; then the parallel efficiency
# T1 / (N T_N) against the first run, and whether each JSON equals the first (wall times aside).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${GRANLAB_BINARY:-$here/build/apps/granlab}
study=${1:-$here/data/studies/target_rock.toml}
shift || true
ranks=("$@")
[ ${#ranks[@]} -eq 0 ] && ranks=(1 2)
work=$(mktemp -d)
mpirun_args=(--oversubscribe)
[ "$(id -u)" = 0 ] && mpirun_args+=(--allow-run-as-root)
first_t=""
for n in "${ranks[@]}"; do
  t0=$(date +%s.%N)
  mpirun "${mpirun_args[@]}" -np "$n" "$bin" inverse "$study" --log "$work/log$n.h5" --fresh --json \
    > "$work/r$n.json" 2> "$work/r$n.err"
  t1=$(date +%s.%N)
  t=$(echo "$t1 - $t0" | bc -l)
  [ -z "$first_t" ] && first_t=$t && first_n=$n
  eff=$(echo "$first_t * $first_n / ($n * $t)" | bc -l)
  grep -v '"wall_s"\|"log"' "$work/r$n.json" > "$work/r$n.cmp"
  same=$(cmp -s "$work/r$first_n.cmp" "$work/r$n.cmp" && echo same || echo DIFFERENT)
  printf "ranks %d  wall %.1f s  efficiency %.2f  answer %s\n" "$n" "$t" "$eff" "$same"
done
echo "outputs in $work"
