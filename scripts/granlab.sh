#!/usr/bin/env bash
# Builds granlab if needed, then runs it with the given arguments.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$here/scripts/setup.sh"
exec "${BUILD_DIR:-$here/build}/apps/granlab" "$@"
