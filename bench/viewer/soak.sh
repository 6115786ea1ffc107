#!/usr/bin/env bash
# The viewer soaked: driven in a window (Xvfb) for MINUTES through remaps, reslices, glyph types, data
# reloads, orbits and selections, while its resident memory is sampled every 10 s. Prints the memory
# after the first minute and at the end (growth must stay under 5%) and the longest gap between two
# GUI frames of each round (no frame over 200 ms). Not part of CI.
# Usage: bench/viewer/soak.sh [MINUTES=20] [RECORDS=1000]   (after scripts/test.sh has built build/release)
set -euo pipefail
cd "$(dirname "$0")/../.."
minutes="${1:-20}"
records="${2:-1000}"
bin=build/release/apps/cli/volumetrics
[ -x "$bin" ] || { echo "soak: build first (scripts/test.sh)" >&2; exit 2; }
work=$(mktemp -d /tmp/vol-soak-XXXXXX)
trap 'rm -rf "$work"' EXIT
"$bin" generate 2sphere -n "$records" --seed 7 -o "$work/data.csv" 2>/dev/null
# One round: every kind of change the viewer makes, each waited for; `stats` closes the round.
round() {
  cat <<'EOF'
click dim:Trend
click feature:sand_colour1
wait-hd
click dim:Radius
click feature:size
wait-hd
key R
wait-hd
click glyph:cross
wait-hd
click glyph:hourglass
wait-hd
click button:reload-data
wait 20
wait-hd
drag-view 400 300 700 330
drag-view 700 330 400 300
wheel 3
wait-hd
wheel -3
click-glyph 5
wait 5
click-view 5 5
key V
wait-hd
key V
wait-hd
key Ctrl+Z
key Ctrl+Z
key Ctrl+Z
key Ctrl+Z
wait-hd
stats
EOF
}
# Rounds for more than the time asked (a round takes several seconds; the clock below ends it), as many
# as a script may hold (1 MiB).
per=$(round | wc -c)
# The data source panel opened once, for its Reload button.
{ printf 'wait-hd\nclick header:source\nwait 2\nstats\n'; for _ in $(seq 1 $(( (1048576 - 64) / per ))); do round; done; } > "$work/soak.script"
xvfb-run -a -s "-screen 0 1280x800x24" timeout "$((minutes * 60))" \
  "$bin" view --data "$work/data.csv" --renderer auto --script "$work/soak.script" > "$work/stats.txt" 2> "$work/stderr.txt" &
runner=$!
samples="$work/rss.txt"
start=$(date +%s)
viewer=""
while kill -0 "$runner" 2>/dev/null; do
  # The viewer under xvfb-run and timeout (none yet while Xvfb starts; the loop stays true for set -e).
  [ -n "$viewer" ] || viewer=$({ pgrep -f "view --data $work/data.csv" || true; } |
    while read -r p; do if [ "$(cat "/proc/$p/comm" 2>/dev/null)" = volumetrics ]; then echo "$p"; fi; done | head -1)
  if [ -n "$viewer" ] && [ -r "/proc/$viewer/status" ]; then
    echo "$(( $(date +%s) - start )) $(awk '/VmRSS/ {print $2}' "/proc/$viewer/status")" >> "$samples"
  fi
  sleep 10
done
wait "$runner" || true  # timeout ends it: 124
[ -s "$samples" ] || { echo "soak: the viewer did not run:" >&2; cat "$work/stderr.txt" >&2; exit 1; }
rounds=$(grep -c '^stats:' "$work/stats.txt" || true)
echo "soak: $minutes min, $records records, $rounds rounds (stats lines), renderer: $(grep '^stats:' "$work/stats.txt" | tail -1 | awk -F' [|] ' '{print $NF}')"
awk 'NR == 1 {first = $2} $1 >= 60 && !m {m = $2; mt = $1} {last = $2; lt = $1; if ($2 > peak) peak = $2}
     END {printf "soak: resident memory %.1f MiB at %d s, %.1f MiB at %d s (peak %.1f MiB): growth after the first minute %+.1f%%\n",
          m / 1024, mt, last / 1024, lt, peak / 1024, m ? 100 * (last - m) / m : 0}' "$samples"
grep '^stats:' "$work/stats.txt" | sed -E 's/.*the longest ([0-9.]+) ms.*/\1/' |
  sort -n | awk '{a[NR] = $1} END {printf "soak: longest gap between GUI frames per round: median %.1f ms, max %.1f ms (%d rounds)\n", a[int((NR + 1) / 2)], a[NR], NR}'
# (the audio library's own lines when the machine has no sound device are not the viewer's)
grep -v '^ALSA lib\|^AL lib\|sound: no audio device' "$work/stderr.txt" > "$work/said.txt" || true
failed=$(grep -c 'failed\|error' "$work/said.txt" || true)
echo "soak: $failed script failures or errors on stderr"
grep 'failed\|error' "$work/said.txt" | head -5 || true
