#!/usr/bin/env bash
# Installs softgl from a build folder into a temporary prefix, then builds
# tests/install/example/main.c three ways against that prefix: CMake find_package(softgl)
# with softgl::softgl and softgl::softgl_static, and `cc main.c $(pkg-config --libs softgl)`.
# All three must run and write the same image, which must not be a single colour.
#   install_test.sh BUILD_DIR EXAMPLE_DIR WORK_DIR C_COMPILER [EXTRA_C_FLAGS]
set -euo pipefail
build=$1 example=$2 work=$3 cc=$4 flags=${5:-}
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix
log=$work/log.txt
# Runs a command with its output in $log, shown when it fails.
quiet() { "$@" >"$log" 2>&1 || { cat "$log"; echo "failed: $*"; exit 1; }; }

quiet cmake --install "$build" --prefix "$prefix"
for f in lib/libsoftgl.so lib/libsoftgl.a lib/cmake/softgl/softglConfig.cmake \
         lib/cmake/softgl/softglConfigVersion.cmake lib/pkgconfig/softgl.pc; do
  [ -e "$prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
[ -L "$prefix/lib/libsoftgl.so" ] || { echo "libsoftgl.so is not a soname link"; exit 1; }

# 1. CMake package, fresh configure against the prefix only.
quiet cmake -S "$example" -B "$work/cmake" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER="$cc" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_PREFIX_PATH="$prefix"
quiet cmake --build "$work/cmake"
# (Outputs are captured first: with pipefail, grep -q closing the pipe early fails the pipe.)
dynamic=$(readelf -d "$work/cmake/example_static")
if grep -q 'NEEDED.*libsoftgl' <<<"$dynamic"; then
  echo "example_static needs libsoftgl.so"; exit 1
fi

# 2. pkg-config.
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
[ "$(pkg-config --modversion softgl)" = "$(grep -m1 '^Version:' "$prefix/lib/pkgconfig/softgl.pc" | cut -d' ' -f2)" ]
# shellcheck disable=SC2046  # word splitting of pkg-config's flags is intended
"$cc" $flags "$example/main.c" -o "$work/example_pc" $(pkg-config --cflags --libs softgl)

"$work/cmake/example" "$work/cmake.ppm"
"$work/cmake/example_static" "$work/static.ppm"
LD_LIBRARY_PATH=$prefix/lib "$work/example_pc" "$work/pc.ppm"
# Built with pkg-config and run from the prefix, it must use the installed library.
loads=$(LD_LIBRARY_PATH=$prefix/lib ldd "$work/example_pc")
grep -q "$prefix/lib/libsoftgl.so" <<<"$loads" \
  || { echo "example_pc does not load $prefix/lib/libsoftgl.so"; exit 1; }

cmp "$work/cmake.ppm" "$work/pc.ppm"
cmp "$work/cmake.ppm" "$work/static.ppm"
# Non-trivial: the header plus 64 x 64 RGB, and more than 16 distinct colours.
[ "$(stat -c %s "$work/cmake.ppm")" -eq $((13 + 64 * 64 * 3)) ]  # "P6\n64 64\n255\n" + RGB
colours=$(tail -c $((64 * 64 * 3)) "$work/cmake.ppm" | od -An -v -tx1 -w3 | sort -u | wc -l)
[ "$colours" -gt 16 ] || { echo "only $colours colours"; exit 1; }
echo "install test: 3 builds, identical $colours-colour images"
