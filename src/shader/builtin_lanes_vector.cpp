// SPDX-License-Identifier: MIT
// The vector build of the widened fragment stages (see builtin_lanes.inc and CMakeLists.txt).
#define SGL_SIMD_NS simd_vector
#define SGL_SIMD_SCALAR 0
#include "shader/builtin_lanes.inc"
