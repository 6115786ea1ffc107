#!/usr/bin/env bash
# Runs the quick command behind each "done" row of docs/seed_audit.md and prints "ok ROW" or
# "FAILED ROW: command" per row. Usage: scripts/seed_audit.sh [path/to/volumetrics]
# (default build/release/apps/cli/volumetrics); the viewer rows need EGL (headless).
set -uo pipefail
cd "$(dirname "$0")/.."
V="${1:-build/release/apps/cli/volumetrics}"
T="$(mktemp -d)"
trap 'rm -rf "$T"' EXIT
failed=0
row() {  # row ID COMMAND...: the command must exit 0
    local id="$1"; shift
    if (cd "$T" && "$@") >"$T/out.txt" 2>&1; then echo "ok $id"; else echo "FAILED $id: $*"; failed=$((failed + 1)); fi
}
has() {  # has ID TEXT COMMAND...: the command exits 0 and prints TEXT
    local id="$1" text="$2"; shift 2
    if (cd "$T" && "$@") >"$T/out.txt" 2>&1 && grep -qF -- "$text" "$T/out.txt"; then echo "ok $id"; else echo "FAILED $id: $* (wanted \"$text\")"; failed=$((failed + 1)); fi
}
json() {  # json ID TEXT COMMAND...: the command exits 0 and its --describe JSON (d.json or c.json) holds TEXT
    local id="$1" text="$2"; shift 2
    rm -f "$T"/*.json
    if (cd "$T" && "$@") >"$T/out.txt" 2>&1 && cat "$T"/*.json | grep -qF -- "$text"; then echo "ok $id"; else echo "FAILED $id: $* (wanted \"$text\")"; failed=$((failed + 1)); fi
}
view() {  # view ID SCRIPT [FLAGS...]: the viewer runs the script headless and every check in it passes
    local id="$1" script="$2"; shift 2
    printf '%b' "$script" > "$T/$id.script"
    row "$id" "$OLDPWD_V" view --headless --width 1280 --height 1400 --script "$T/$id.script" "$@"
}
OLDPWD_V="$(realpath "$V")"
OLDPWD_BUILD="$(realpath "$(dirname "$V")/../..")"
V="$OLDPWD_V"
R="$V render --width 320 --height 240 -n 50"
DATA="$(realpath docs/examples/used_cars.csv)"

# 2.2.1 object variables
has position "50 hourglass glyphs" $R --map x=X --map y=Y --map z=Z -o p.png
row shape $R --glyph cross --map shape=W -o s.png
row size $R --map size=W -o s.png
row pose $R --glyph diamond --map pose=W --map heading=X --map spin=Y -o s.png
row colour $R --glyph cross --map colour1=X --map colour2=Y -o s.png
json colour-categories '"Make"' $V render --data "$DATA" --width 320 --height 240 --map head_colour1=Make --describe c.json -o c.png
row texture $R --glyph cross --map texture=W --map texture_orientation=X --texture-pattern stripes -o s.png
row transparency $R --map transparency=W -o s.png
row specular $R --glyph cross --map specular=W -o s.png
row rim $R --background white --rim auto -o s.png
row top-right $R --glyph cross --map texture=X --map specular=Y --top-right -o s.png
row viewpoint $R --azimuth 120 --elevation 40 --zoom 2 --perspective -o s.png
has distance-lod "impostor" $V bench -n 1000 --backend cpu --frames 1 --width 320 --height 240
json clusters '"method"' $R --cluster k-means:2 --describe d.json -o s.png
json auto-cluster 'clustered over 0.002 glyphs/pixel' $V render -n 3000 --perspective --zoom 3 --auto-cluster 0.002 --describe d.json -o s.png
row motion-orbit $V render -n 50 --width 160 --height 120 --orbit 4 -o orbit.png
row vibration $R --map vibration=W -o s.png
has animate "4 steps of W" $V render -n 200 --width 160 --height 120 --kind W=ordinal --animate W --animate-bins 4 --step-frames 1 -o anim.png
# 3 virtual reality; 5.1 3DVDM
row stereo $R --stereo anaglyph -o s.png
row stereo-pair $R --stereo side-by-side -o s.png
has cave6 "wrote wall-floor.png" $V wall -n 50 --config "$(realpath docs/displays/cave6.json)" -o wall
has head-tracking "head 0.3,0,0.2" $V wall -n 50 --config "$(realpath docs/displays/cave3.json)" --head 0.3,0,0.2 -o cave
if command -v mpirun >/dev/null; then
    has mpi-sort-last "sort-last on 2 ranks" mpirun --allow-run-as-root --oversubscribe -np 2 $V render -n 50 --width 160 --height 120 -o m.png
    printf 'wait 1\nkey Right 3\nwait 1\n' > "$T/walls.script"
    mkdir -p "$T/walls"
    has mpi-view-walls "frames drawn on the walls" mpirun --allow-run-as-root --oversubscribe -np 3 $V view --walls "$(realpath docs/displays/cave3.json)" \
        --wall-frames "$T/walls" --headless --script "$T/walls.script" -n 50
fi
row source-csv $V info --data "$(realpath docs/examples/used_cars.csv)"
# 7 requirements; 12.6 GUI (the viewer, headless)
row glyph-choice $R --glyph diamond -o s.png
has records "rows: 1234" $V info -n 1234
has pick "record 0" $V pick -n 50 --at 216,245
has suggest "x" $V info --suggest --data "$DATA"
view viewer-panels 'wait-hd\nexpect-mode hd\nclick dim:W\nwait 1\nclick feature:shape\nwait 2\nexpect-applied shape W\nclick glyph:cross\nwait 2\nwait-hd\nexpect-not-blank\nquit\n' -n 200
view viewer-run 'wait 2\nclick button:live-remap\nwait 2\nclick dim:X\nwait 1\nclick feature:size\nwait 2\nexpect-pending yes\nclick button:run\nwait 2\nexpect-applied size X\nkey Ctrl+Z\nwait 2\nexpect-mapping size none\nquit\n' -n 200
view viewer-nav 'wait-hd\nkey Right 10\nexpect-mode nav\nwait-hd\nexpect-mode hd\nkey W 5\nwait 2\nquit\n' -n 200
view viewer-pick 'wait-hd\nclick-glyph 3\nwait 2\nexpect-selected 92\nquit\n' -n 200
view viewer-preview 'wait-hd\nclick-glyph 3\nwait 2\nwheel 3 preview\nwait 2\ndrag preview 20 0 right\nwait 2\nquit\n' -n 200
view viewer-panels-move 'panel preferences float 400 300\nwait 2\nexpect-panel preferences float\npanel preferences hide\nwait 2\nexpect-panel preferences hidden\nquit\n' -n 100 --layout "$T/layout.txt"
# 15: the laptop GUI over loopback, the density sonar's rate, far regions in the viewer (the tests run the program)
row remote-gui ctest --test-dir "$OLDPWD_BUILD" -R "viewer_remote_two_viewers|RemoteControl" --output-on-failure
row sonar-rate ctest --test-dir "$OLDPWD_BUILD" -R "ViewerSound|ViewerAutoCluster" --output-on-failure
# 10 volume rendering, 11 performance
row slicing-hd $R --mode hd --planes 32 --texture 64 -o s.png
row nav-stacks $R --mode nav -o s.png
row gpu-slicing $R --backend gl --gpu-slicing -o s.png
row depth-grading $R --shading depth -o s.png
row lambert $R --shading lambert -o s.png
has codecs "run-length" $V volume --glyph hourglass -d 64
has templates "template" $V volume --glyph hourglass -d 32 --templates -n 1000
has bench "1000" $V bench -n 50 -n 1000 --backend cpu --frames 1 --width 320 --height 240
# 12 design, 13 implementation, 15 interview, 16.4 prospect
json nominal-axis '"Alder"' $V render --data "$DATA" --width 320 --height 240 --map x=Make --describe d.json -o s.png
row own-glyph $V render -n 50 --width 160 --height 120 --glyph-file "$(realpath glyphs/arrow.json)" --glyph arrow -o s.png
echo "$failed failed"
[ "$failed" = 0 ]
