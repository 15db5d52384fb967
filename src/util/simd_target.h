// SPDX-License-Identifier: MIT
// Which instruction-set build of the hot loops runs (issue #5). The triangle kernel
// (raster/tile_rasterizer_simd.inc) and the built-in fragment stages (shader/builtin_lanes.inc)
// are compiled once per build and chosen here at run time; every build gives bit-identical
// pixels (tests/raster/simd_test), so the choice changes only speed.
#pragma once

#include <cstdint>

namespace sgl {

/// The builds, in increasing order of what the CPU must have.
enum class SimdTarget : uint8_t {
    Scalar,  ///< plain C++ loops over the four lanes of a quad (the reference)
    Vector,  ///< compiler vector extensions at the baseline ISA (SSE2 on x86-64)
    Avx2,    ///< the same with AVX2 (x86-64 only)
    Avx512,  ///< AVX2's triangle kernel; fragment stages on up to four quads (16 lanes) at once
             ///< with AVX-512 F/VL/DQ (x86-64 only)
};
const char* simdTargetName(SimdTarget t);  ///< "scalar", "vector", "avx2", "avx512"
bool simdTargetSupported(SimdTarget t);    ///< built in and supported by this CPU
/// The build in use: the best supported one, or the one named by the environment variable
/// SOFTGL_SIMD (scalar, vector, avx2, avx512) when it names a supported build.
SimdTarget simdTarget();
/// Switches build for all later draws (tests, benchmarks); false if `t` is not supported.
bool setSimdTarget(SimdTarget t);

}  // namespace sgl
