#!/usr/bin/env bash
# The main job: builds Volumetrics and runs it on the bundled default data (2sphere, 50 records,
# hourglass glyphs, the mapping of the seed's table H.1).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset release >/dev/null
cmake --build --preset release
bin=build/release/apps/cli/volumetrics
mkdir -p out
"$bin" info -n 50
"$bin" render -n 50 --width 800 --height 600 -o out/volumetrics.png
echo "run.sh: wrote out/volumetrics.png"
