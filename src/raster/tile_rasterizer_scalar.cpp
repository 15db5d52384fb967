// SPDX-License-Identifier: MIT
// The scalar build of the triangle kernel (see tile_rasterizer_simd.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_scalar
#define SGL_SIMD_SCALAR 1
#include "raster/tile_rasterizer_simd.inc"
