#!/usr/bin/env bash
# Renders a frame of a granlab run to PNG (scripts/render_frame.py under pvbatch):
#   bash scripts/render_frame.sh F.xmf OUT.png [FRAME_INDEX]
# Rendering needs an X display. Debian's pvbatch 5.11 renders on display :0 whatever DISPLAY
# says (measured: xvfb-run's :99 is refused), so without a server on :0 this starts Xvfb there
# for the one picture (Debian's xvfb; scripts/setup.sh installs it with ParaView).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
started=""
if [ ! -S /tmp/.X11-unix/X0 ]; then
  Xvfb :0 -screen 0 1920x1080x24 -nolisten tcp >/dev/null 2>&1 &
  started=$!
  trap '[ -n "$started" ] && kill "$started"' EXIT
  for _ in $(seq 50); do [ -S /tmp/.X11-unix/X0 ] && break; sleep 0.1; done
fi
# A fresh Xvfb refuses pvbatch's first connection now and then (measured: 1 run in 3):
# three tries.
for try in 1 2 3; do
  DISPLAY=:0 pvbatch "$here/render_frame.py" "$@" && exit 0
  echo "render_frame: try $try failed" >&2
  sleep 1
done
exit 1
