#!/usr/bin/env bash
# The main job: builds Volumetrics and runs it on the bundled default data (2sphere).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/bootstrap.sh
cmake --preset release >/dev/null
cmake --build --preset release
bin=build/release/apps/cli/volumetrics
mkdir -p out
"$bin" info
"$bin" volume --glyph hourglass --shape 0.7 --sand 0.4 -d 128 --stats --out out/hourglass_slice.png --scale 2
"$bin" volume --glyph hourglass --templates -n 100000 -d 64
