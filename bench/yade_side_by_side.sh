#!/usr/bin/env bash
# The same square lattice (R = 1 mm, gap 0.1 mm, four bonds per disk, undamped, in the plane)
# in YADE (Debian's yade, CohFrictMat with moments: bench/yade_lattice.py) and in granlab
# (`granlab run` on data/scenes/lattice_ringing.toml, resized), one after the other in one
# sitting, at 900 and 1e4 particles on 1 and 2 threads. Prints the step loop's time per
# bond-step and per particle-step of each and the ratio YADE / granlab. Installs yade
# (apt-get, as root) if it is missing; builds granlab if needed.
#   bash bench/yade_side_by_side.sh [--quick]     (--quick: fewer steps, a smoke run)
# Environment: BUILD_DIR (default build), GRANLAB (the binary, default $BUILD_DIR/apps/granlab).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD_DIR:-$here/build}
granlab=${GRANLAB:-$build/apps/granlab}
scale=1
[ "${1:-}" = "--quick" ] && scale=10

if ! command -v yade >/dev/null; then
  echo "yade_side_by_side: installing yade (Debian package)" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >&2
  apt-get install -y -qq --no-install-recommends yade >&2
fi
[ -x "$granlab" ] || bash "$here/scripts/setup.sh" >&2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

# yade SIDE STEPS THREADS -> "particles bonds seconds"
run_yade() {
  yade -j "$3" -n -x "$here/bench/yade_lattice.py" "$1" "$2" 2>"$work/yade.err" |
    sed -n 's/^yade particles=\([0-9]*\) bonds=\([0-9]*\) steps=[0-9]* seconds=\([0-9.e+-]*\)$/\1 \2 \3/p'
}
# granlab SIDE STEPS THREADS -> "particles bonds seconds" (the step loop's own clock)
run_granlab() {
  OMP_NUM_THREADS=$3 "$granlab" run "$here/data/scenes/lattice_ringing.toml" --set sample.lattice.rows="$1" \
    --set sample.lattice.columns="$1" --set time.steps="$2" --set time.sample_every="$2" --json 2>"$work/granlab.err" |
    python3 -c 'import json,sys; j=json.load(sys.stdin); print(j["n_particles"], j["n_bonds"], j["loop_wall_s"])'
}

printf "%-9s %-7s | %-22s | %-22s | %s\n" "particles" "threads" "YADE ns/bond, /particle" "granlab ns/bond, /part." "YADE / granlab"
for side in 30 100; do
  # Steps so that each run lasts seconds: YADE is the slower by far.
  if [ "$side" = 30 ]; then ys=$((2000 / scale)); gs=$((100000 / scale)); else ys=$((200 / scale)); gs=$((10000 / scale)); fi
  for threads in 1 2; do
    read -r yn yb yt < <(run_yade "$side" "$ys" "$threads") || { cat "$work/yade.err" >&2; exit 1; }
    read -r gn gb gt < <(run_granlab "$side" "$gs" "$threads") || { cat "$work/granlab.err" >&2; exit 1; }
    python3 - "$yn" "$yb" "$yt" "$ys" "$gn" "$gb" "$gt" "$gs" "$threads" <<'PY'
import sys
yn, yb, yt, ys, gn, gb, gt, gs, th = sys.argv[1:]
yb_ns = 1e9 * float(yt) / (int(ys) * int(yb)); yp_ns = 1e9 * float(yt) / (int(ys) * int(yn))
gb_ns = 1e9 * float(gt) / (int(gs) * int(gb)); gp_ns = 1e9 * float(gt) / (int(gs) * int(gn))
print("%-9s %-7s | %9.1f  %10.1f | %9.2f  %10.2f | %6.1f" % (yn, th, yb_ns, yp_ns, gb_ns, gp_ns, yb_ns / gb_ns))
PY
  done
done
