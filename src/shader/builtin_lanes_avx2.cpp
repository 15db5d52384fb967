// SPDX-License-Identifier: MIT
// The avx2 build of the widened fragment stages (see builtin_lanes.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_avx2
#define SGL_SIMD_SCALAR 0
#include "shader/builtin_lanes.inc"
