#!/usr/bin/env bash
# Builds granlab if needed, then runs the whole test suite with CTest.
#   BUILD_DIR, GRANLAB_CMAKE_ARGS as for scripts/setup.sh; GRANLAB_CTEST_ARGS (extra ctest
#   arguments, e.g. "-L unit|verification" for two tiers; default none: every test).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh"
cd "${BUILD_DIR:-$here/build}"
# A sanitizer build: LeakSanitizer leaves out what other libraries keep for the process's
# life (tests/lsan.supp, each entry with its reason); the programs the tests start (mpirun's
# ranks, the Python and ParaView tests' granlab runs) inherit the setting.
if grep -q '^GRANLAB_SANITIZE:BOOL=ON$' CMakeCache.txt; then
  export LSAN_OPTIONS="suppressions=$here/tests/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
fi
# shellcheck disable=SC2086  # GRANLAB_CTEST_ARGS is a list of arguments
ctest --output-on-failure -j"$(nproc)" --timeout 900 ${GRANLAB_CTEST_ARGS:-}
