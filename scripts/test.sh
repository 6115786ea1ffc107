#!/usr/bin/env bash
# Builds Volumetrics and runs the whole test suite. Installs what it needs on Debian 12 first.
# Usage: scripts/test.sh [release|asan]   (default release; asan: AddressSanitizer + UBSan build)
# Starts a private PostgreSQL server for the PostgreSQL tests (scripts/test_postgres.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/bootstrap.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
# A private PostgreSQL server for the PostgreSQL tests (they fail without it), stopped on exit.
source scripts/test_postgres.sh
trap vol_pg_stop EXIT
vol_pg_start || echo "test.sh: could not start the test PostgreSQL server; the postgres_tests will fail" >&2
if [ "$preset" = asan ]; then
  # Stop at the first report; LeakSanitizer stays on (the suite is leak-free, TBB included).
  export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
fi
ctest --preset "$preset"
