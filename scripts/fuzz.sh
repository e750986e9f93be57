#!/usr/bin/env bash
# Builds the libFuzzer harnesses (fuzz/) in their own configuration and runs each one for a
# fixed number of executions over a corpus seeded from the shipped data.
#   RUNS (default 1000000) executions per harness; FUZZ_BUILD_DIR (default build-fuzz);
#   arguments: harness names to run (default all).
# The kept corpus (fuzz/corpus/NAME/) holds the seeds and every input that once crashed:
# each run replays it first, so a fixed crash stays fixed.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${FUZZ_BUILD_DIR:-$here/build-fuzz}
runs=${RUNS:-1000000}
GRANLAB_SKIP_BUILD=1 "$here/scripts/setup.sh"   # the packages only
for p in clang libfuzzer-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    { export DEBIAN_FRONTEND=noninteractive; apt-get install -y -qq --no-install-recommends "$p" >&2; }
done
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DGRANLAB_FUZZ=ON -DGRANLAB_BUILD_TESTS=OFF -DGRANLAB_BUILD_BENCH=OFF >&2
fi
all=(scene_fuzzer continuum_scene_fuzzer csv_fuzzer crack_list_fuzzer law_fuzzer study_fuzzer)
names=("${@:-${all[@]}}")
cmake --build "$build" -j"$(nproc)" --target "${names[@]}" >&2
seed() {  # harness -> seed files
  case "$1" in
    scene_fuzzer) ls "$here"/data/scenes/*.toml ;;
    continuum_scene_fuzzer) ls "$here"/data/continuum/*.toml ;;
    csv_fuzzer) ls "$here"/data/calibrate/*.csv ;;
    crack_list_fuzzer) : ;;
    law_fuzzer) ls "$here"/data/continuum/*.json ;;
    study_fuzzer) ls "$here"/data/studies/*.toml ;;
  esac
}
for n in "${names[@]}"; do
  corpus="$here/fuzz/corpus/${n%_fuzzer}"
  mkdir -p "$corpus"
  for f in $(seed "$n"); do cp -n "$f" "$corpus/" ; done
  work=$(mktemp -d)
  echo "fuzz: $n, $runs runs" >&2
  # libFuzzer names an artifact crash-SHA1 (leak-, timeout-, ...) after the prefix itself.
  (cd "$work" && "$build/fuzz/$n" -runs="$runs" -max_len=4096 -artifact_prefix="$corpus/" "$work" "$corpus" 2>&1 |
    grep -E '^#[0-9]+[[:space:]]+(DONE|INITED)|ERROR|SUMMARY|Done|what\(\)|Test unit written' | tail -6)
  rm -rf "$work"
done
