#!/bin/sh
# Two viewers over loopback: `view --listen 0` (any free port, said on stderr) and `view --remote
# 127.0.0.1:PORT`, each headless with a script; both scripts' checks pass and their 3D views end the same.
# Arguments: the volumetrics executable, this folder, a folder for the output.
set -u
VOL=$1 HERE=$2 OUT=$3
mkdir -p "$OUT" && cd "$OUT" || exit 1
rm -f listener.png driver.png listener.err driver.err
"$VOL" view --headless -n 120 --width 900 --height 560 --azimuth 100 --listen 0 --script "$HERE/listener.script" 2>listener.err &
listener=$!
port=
for _ in $(seq 300); do
    port=$(sed -n 's/.*listening on 127\.0\.0\.1:\([0-9][0-9]*\).*/\1/p' listener.err | head -n 1)
    [ -n "$port" ] && break
    sleep 0.1
done
if [ -z "$port" ]; then echo "the listener did not say its port:"; cat listener.err; kill "$listener"; exit 1; fi
"$VOL" view --headless -n 120 --width 900 --height 560 --remote "127.0.0.1:$port" --script "$HERE/driver.script" 2>driver.err
driven=$?
wait "$listener"
listened=$?
echo "driver exit $driven, listener exit $listened"
cat driver.err listener.err
[ "$driven" -eq 0 ] && [ "$listened" -eq 0 ] || exit 1
cmp listener.png driver.png || { echo "the two views differ"; exit 1; }
