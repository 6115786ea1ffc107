#!/usr/bin/env bash
# The main job: builds Volumetrics and runs it on the bundled default data (2sphere, 50 records,
# hourglass glyphs, the mapping of the seed's table H.1): the viewer where a display is available,
# otherwise a headless render to out/volumetrics.png.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset release >/dev/null
cmake --build --preset release
bin=build/release/apps/cli/volumetrics
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && "$bin" view --help >/dev/null 2>&1; then
  exec "$bin" view -n 50
fi
mkdir -p out
"$bin" info -n 50
"$bin" render -n 50 --width 800 --height 600 -o out/volumetrics.png
echo "run.sh: no display; wrote out/volumetrics.png"
