// SPDX-License-Identifier: MIT
// The scalar build of the batch set-up (see setup_simd.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_scalar
#define SGL_SIMD_SCALAR 1
#include "raster/setup_simd.inc"
