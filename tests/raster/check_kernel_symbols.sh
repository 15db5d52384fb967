#!/bin/sh
# The triangle kernel's builds, the batch set-up's and the fragment-stage lane builds are
# compiled with different -m flags (src/raster/CMakeLists.txt, src/shader/CMakeLists.txt). An
# inline function emitted out of line by the AVX2 build could be picked by the linker for every
# caller and then crash a CPU without AVX2, so each build's object may define only functions of
# its own namespace sgl::simd_<build>. Arguments: the objects of softgl_raster and softgl_shader.
status=0
found=0
for obj in "$@"; do
    case "$obj" in
        *tile_rasterizer_scalar.cpp.o) ns=simd_scalar ;;
        *tile_rasterizer_vector.cpp.o) ns=simd_vector ;;
        *tile_rasterizer_avx2.cpp.o) ns=simd_avx2 ;;
        *setup_scalar.cpp.o) ns=simd_scalar ;;
        *setup_vector.cpp.o) ns=simd_vector ;;
        *setup_avx2.cpp.o) ns=simd_avx2 ;;
        *builtin_lanes_vector.cpp.o) ns=simd_vector ;;
        *builtin_lanes_avx2.cpp.o) ns=simd_avx2 ;;
        *builtin_lanes_avx512.cpp.o) ns=simd_avx512 ;;
        *) continue ;;
    esac
    found=$((found + 1))
    # Externally visible code: nm types T (text), W (weak, untagged: inline functions) and i
    # (indirect functions). Data is left out: weak objects (V) such as the typeinfo and
    # exception-handling references UBSan and EH emit carry no instructions.
    bad=$(nm -C --defined-only "$obj" | awk '$2 ~ /^[TWi]$/' | grep -v "sgl::$ns::")
    if [ -n "$bad" ]; then
        echo "$obj defines symbols outside sgl::$ns:"
        echo "$bad"
        status=1
    fi
done
if [ "$found" -lt 3 ]; then
    echo "expected the kernel, set-up and lane objects among the arguments, found $found"
    exit 1
fi
[ $status -eq 0 ] && echo "kernel, set-up and lane objects checked: $found"
exit $status
