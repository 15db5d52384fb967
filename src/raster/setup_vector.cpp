// SPDX-License-Identifier: MIT
// The vector build of the batch set-up (see setup_simd.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_vector
#define SGL_SIMD_SCALAR 0
#include "raster/setup_simd.inc"
