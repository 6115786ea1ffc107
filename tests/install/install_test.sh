#!/bin/sh
# install_test.sh BUILD SOURCE WORK PYTHON: `cmake --install` of the build into a fresh prefix under
# WORK, then a consumer project (tests/install/consumer) configured with find_package(Volumetrics)
# against that prefix alone, built and run: its picture must be the installed CLI's render of the
# same scene, byte for byte. PYTHON=1: the installed Python module must import from the prefix and
# draw the same picture.
set -eu
build=$1 source=$2 work=$3 python=$4
prefix=$work/prefix
rm -rf "$prefix" "$work/consumer.png" "$work/cli.png" "$work/python.png"
mkdir -p "$work"
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/volumetrics lib/libvol_render_cpu.a include/vol/scene/scene.h include/vol/slicing/shading/shading_formulas.inc \
         lib/cmake/Volumetrics/VolumetricsConfig.cmake lib/cmake/Volumetrics/VolumetricsConfigVersion.cmake lib/cmake/Volumetrics/VolumetricsTargets.cmake; do
  test -f "$prefix/$f" || { echo "install_test: $f was not installed under $prefix"; exit 1; }
done
launcher=
if command -v ccache > /dev/null; then launcher=-DCMAKE_CXX_COMPILER_LAUNCHER=ccache; fi
# The consumer sees the prefix only: no package registry, nothing from the build tree.
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF $launcher > "$work/consumer-configure.log"
cmake --build "$work/consumer" -j2 > "$work/consumer-build.log" || { cat "$work/consumer-build.log"; exit 1; }
"$work/consumer/consumer" "$work/consumer.png"
"$prefix/bin/volumetrics" render -n 50 --width 320 --height 240 -o "$work/cli.png" 2> /dev/null
cmp "$work/consumer.png" "$work/cli.png"
if [ "$python" = 1 ]; then
  cd "$work"
  PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "
import os, sys, volumetrics
assert volumetrics.__file__.startswith(sys.argv[1]), volumetrics.__file__
volumetrics.render(records=50, width=320, height=240).save('python.png')
" "$prefix"
  cmp "$work/python.png" "$work/cli.png"
fi
echo "install_test: installed into $prefix; the consumer's picture and the installed CLI's are the same"
