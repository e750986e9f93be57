#!/usr/bin/env bash
# An inverse study's wall time on N MPI ranks of T threads each, and whether the answers agree
# (docs/scaling.md). Each run starts from a fresh log, with the deposition cache as it is (run
# twice to time warm caches only).
#   bash scripts/scaling.sh [STUDY] [NxT...]   (default: data/studies/target_rock.toml 1x1 2x1 1x2)
# NxT: N ranks (mpirun -np N), OMP_NUM_THREADS=T each. Prints one line per run: wall seconds,
# the parallel efficiency T_first / (cores T_run) against the first run, with cores = N T, the
# CPU seconds of all ranks and the work efficiency cpu_first / cpu_run (below), and whether
# the JSON equals the first run's (wall times and the log's path aside).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bin=${GRANLAB_BINARY:-$here/build/apps/granlab}
study=${1:-$here/data/studies/target_rock.toml}
shift || true
runs=("$@")
[ ${#runs[@]} -eq 0 ] && runs=(1x1 2x1 1x2)
work=$(mktemp -d)
# No binding: Open MPI binds each of up to 2 ranks to one core by default, which would put a
# rank's T threads on one core, and on a shared machine keeps the scheduler from moving a rank
# off a busy core.
mpirun_args=(--oversubscribe --bind-to none)
[ "$(id -u)" = 0 ] && mpirun_args+=(--allow-run-as-root)
first=""
for run in "${runs[@]}"; do
  n=${run%x*} threads=${run#*x}
  t0=$(date +%s.%N)
  OMP_NUM_THREADS=$threads /usr/bin/time -f "%U %S" -o "$work/$run.cpu" mpirun "${mpirun_args[@]}" -x OMP_NUM_THREADS \
    -np "$n" "$bin" inverse "$study" --log "$work/log$run.h5" --fresh --json > "$work/$run.json" 2> "$work/$run.err"
  t=$(echo "$(date +%s.%N) - $t0" | bc -l)
  cores=$((n * threads))
  cpu=$(awk '{print $1 + $2}' "$work/$run.cpu")
  [ -z "$first" ] && first=$run first_t=$t first_cores=$cores first_cpu=$cpu
  eff=$(echo "$first_t * $first_cores / ($cores * $t)" | bc -l)
  # The CPU time of all ranks against the first run's: the work the ensemble adds (replicated
  # Griffith sweeps, start-up, MPI's waiting). On a quiet machine with balanced ranks the wall
  # time is about cpu / cores, so first_cpu / cpu is the efficiency a quiet machine would show.
  work_eff=$(echo "$first_cpu / $cpu" | bc -l)
  grep -v '"wall_s"\|"log"' "$work/$run.json" > "$work/$run.cmp"
  same=$(cmp -s "$work/$first.cmp" "$work/$run.cmp" && echo same || echo DIFFERENT)
  printf "%s ranks x threads  wall %.1f s  efficiency %.2f  cpu %.1f s  work efficiency %.3f  answer %s  (%s)\n" \
    "$run" "$t" "$eff" "$cpu" "$work_eff" "$same" \
    "$(grep -m1 'rank(s), each' "$work/$run.err" | sed 's/^inverse: //')"
done
echo "outputs in $work"
