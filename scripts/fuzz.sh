#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time (not part of CI).
# Usage: scripts/fuzz.sh csv|mapping|view_script|filter|glyph_file|walls|head|dates|specs [SECONDS=600] [extra libFuzzer flags...]
#   Builds the "fuzz" preset (clang++-14, -fsanitize=fuzzer,address,undefined) into build/fuzz,
#   seeds from tests/fuzz/corpus/TARGET (read-only) and tests/fuzz/regressions/TARGET, keeps the
#   growing corpus in build/fuzz/corpus/TARGET, and writes crashers to build/fuzz/artifacts/TARGET/.
#   A crasher, once fixed, belongs in tests/fuzz/regressions/TARGET/ (the unit test fuzz_regressions
#   replays every file there).
set -euo pipefail
cd "$(dirname "$0")/.."
target="${1:?usage: scripts/fuzz.sh csv|mapping|view_script|filter|glyph_file|walls|head|dates|specs [SECONDS] [libFuzzer flags...]}"
seconds="${2:-600}"
shift $(( $# >= 2 ? 2 : 1 ))
case "$target" in csv|mapping|view_script|filter|glyph_file|walls|head|dates|specs) ;; *) echo "fuzz.sh: unknown target '$target' (csv, mapping, view_script, filter, glyph_file, walls, head, dates, specs)" >&2; exit 2;; esac
scripts/bootstrap.sh fuzz  # clang-14 and libclang-rt-14-dev (libFuzzer) from apt, when missing
command -v clang++-14 >/dev/null || { echo "fuzz.sh: clang++-14 is needed (apt-get install clang-14 libclang-rt-14-dev)" >&2; exit 2; }
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz --target "fuzz_$target"
work=build/fuzz/corpus/$target
artifacts=build/fuzz/artifacts/$target
mkdir -p "$work" "$artifacts"
dict=()
[ -f "fuzz/$target.dict" ] && dict=(-dict="fuzz/$target.dict")
# The first corpus directory receives new inputs; the checked-in seeds (and regressions, where a
# target has any) are only read.
seeds=()
for d in "tests/fuzz/corpus/$target" "tests/fuzz/regressions/$target"; do [ -d "$d" ] && seeds+=("$d"); done
exec build/fuzz/fuzz/fuzz_"$target" "$work" "${seeds[@]}" \
  -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$artifacts/" "${dict[@]}" "$@"
