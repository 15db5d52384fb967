// SPDX-License-Identifier: MIT
// The avx512 build of the widened fragment stages (see builtin_lanes.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_avx512
#define SGL_SIMD_SCALAR 0
#include "shader/builtin_lanes.inc"
