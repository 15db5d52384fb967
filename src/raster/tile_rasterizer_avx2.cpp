// SPDX-License-Identifier: MIT
// The avx2 build of the triangle kernel (see tile_rasterizer_simd.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_avx2
#define SGL_SIMD_SCALAR 0
#include "raster/tile_rasterizer_simd.inc"
