#!/usr/bin/env bash
# An inverse study's wall time on N MPI ranks of T threads each, and whether the answers agree
# (docs/scaling.md). Each run starts from a fresh log, with the deposition cache as it is (run
# twice to time warm caches only).
#   bash scripts/scaling.sh [STUDY] [NxT...]   (default: data/studies/target_rock.toml 1x1 2x1 1x2)
# NxT: N ranks (mpirun -np N), OMP_NUM_THREADS=T each. Prints one line per run: wall seconds,
# the parallel efficiency T_first / (cores T_run) against the first run, with cores = N T,
# and whether the JSON equals the first run's (wall times and the log's path aside).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${GRANLAB_BINARY:-$here/build/apps/granlab}
study=${1:-$here/data/studies/target_rock.toml}
shift || true
runs=("$@")
[ ${#runs[@]} -eq 0 ] && runs=(1x1 2x1 1x2)
work=$(mktemp -d)
mpirun_args=(--oversubscribe)
[ "$(id -u)" = 0 ] && mpirun_args+=(--allow-run-as-root)
first=""
for run in "${runs[@]}"; do
  n=${run%x*} threads=${run#*x}
  t0=$(date +%s.%N)
  OMP_NUM_THREADS=$threads mpirun "${mpirun_args[@]}" -x OMP_NUM_THREADS -np "$n" "$bin" inverse "$study" \
    --log "$work/log$run.h5" --fresh --json > "$work/$run.json" 2> "$work/$run.err"
  t=$(echo "$(date +%s.%N) - $t0" | bc -l)
  cores=$((n * threads))
  [ -z "$first" ] && first=$run first_t=$t first_cores=$cores
  eff=$(echo "$first_t * $first_cores / ($cores * $t)" | bc -l)
  grep -v '"wall_s"\|"log"' "$work/$run.json" > "$work/$run.cmp"
  same=$(cmp -s "$work/$first.cmp" "$work/$run.cmp" && echo same || echo DIFFERENT)
  printf "%s ranks x threads  wall %.1f s  efficiency %.2f  answer %s  (%s)\n" "$run" "$t" "$eff" "$same" \
    "$(grep -m1 'rank(s), each' "$work/$run.err" | sed 's/^inverse: //')"
done
echo "outputs in $work"
