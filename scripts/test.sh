#!/usr/bin/env bash
# Builds Volumetrics and runs the whole test suite. Installs what it needs on Debian 12 first.
# Usage: scripts/test.sh [release|asan]   (default release)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/bootstrap.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
ctest --preset "$preset"
