#!/usr/bin/env bash
# Installs every Debian 12 package that building, testing and running Volumetrics need.
# Idempotent: quiet and quick when everything is already present.
# Usage: scripts/bootstrap.sh [fuzz]   (fuzz: also clang-14 and the libFuzzer runtime, for scripts/fuzz.sh)
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config ccache
  libfmt-dev libtbb-dev libsqlite3-dev libpng-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libpq-dev postgresql
  libopenal-dev
  libfreetype-dev fonts-dejavu-core
  libglm-dev libepoxy-dev libegl-dev libegl1 libegl-mesa0 libgl1-mesa-dri libglfw3-dev libimgui-dev xvfb xauth
  libopenmpi-dev openmpi-bin paraview-dev
  libcairo2-dev libavcodec-dev libavformat-dev libswscale-dev librsvg2-bin poppler-utils ffmpeg
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest jupyter-nbconvert python3-ipykernel
)
if [ "${1:-}" = fuzz ]; then packages+=(clang-14 libclang-rt-14-dev); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
