// SPDX-License-Identifier: MIT
// The avx2 build of the batch set-up (see setup_simd.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_avx2
#define SGL_SIMD_SCALAR 0
#include "raster/setup_simd.inc"
