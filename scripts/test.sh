#!/usr/bin/env bash
# Builds Volumetrics and runs the whole test suite. Installs what it needs on Debian 12 first.
# Usage: scripts/test.sh [release|asan]   (default release; asan: AddressSanitizer + UBSan build)
# Starts a private PostgreSQL server for the PostgreSQL tests (scripts/test_postgres.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
phase() { echo "test.sh $preset: $1 in $(( SECONDS - ${2} )) s" >&2; }
start=$SECONDS
scripts/bootstrap.sh
cmake --preset "$preset" >/dev/null
phase "set-up and configure" "$start"
# VOL_CCACHE_STATS=1: the compiler cache's hits and misses of this build (its counters are zeroed first).
stats=0
[ "${VOL_CCACHE_STATS:-0}" = 1 ] && command -v ccache >/dev/null && stats=1 && ccache --zero-stats >/dev/null
start=$SECONDS
cmake --build --preset "$preset"
phase "build" "$start"
[ "$stats" = 1 ] && ccache --show-stats | grep -E "Hits|Misses" | sed "s/^/test.sh $preset: ccache /" >&2
# A private PostgreSQL server for the PostgreSQL tests (they fail without it), stopped on exit.
source scripts/test_postgres.sh
trap vol_pg_stop EXIT
vol_pg_start || echo "test.sh: could not start the test PostgreSQL server; the postgres_tests will fail" >&2
if [ "$preset" = asan ]; then
  # Stop at the first report; LeakSanitizer stays on (the suite is leak-free, TBB included).
  # intercept_tls_get_addr=0: GCC 12's sanitizer runtime takes a dynamic TLS block that happens to start
  # 16 bytes into a page (tls_beg % 4096 == 16) for one with a glibc 2.19 header and reads a garbage range
  # from the words before it ("DTLS 16 at 0x4124-0x1800005226"); LeakSanitizer's tracer then crashes at
  # exit ("Tracer caught signal 11") and the process aborts whatever it did. Which block lands there
  # depends on the lengths of the paths in argv, so one viewer test failed on one machine and not another.
  # With the option off, the dynamic TLS of dlopen'ed libraries (Mesa) is not scanned for pointers;
  # leaks are still found (a deliberate one is reported with the option as without).
  export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1:intercept_tls_get_addr=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
fi
start=$SECONDS
trap 'phase "tests" "$start"; vol_pg_stop' EXIT
ctest --preset "$preset"
