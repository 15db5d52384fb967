// SPDX-License-Identifier: MIT
// Stage 6, rasterization within one tile: walks each binned primitive's pixels inside the
// tile in 2x2 quads, computes coverage with the fill rule, interpolates depth and varyings
// (perspective-correct, flat or noperspective) and hands each quad to fragment_ops.
#pragma once

#include <cstdint>

#include "raster/fragment_ops.h"
#include "raster/setup.h"

namespace sgl {

/// The instruction-set builds of the triangle kernel (tile_rasterizer_simd.inc). All give
/// bit-identical pixels; they differ only in speed.
enum class SimdTarget : uint8_t {
    Scalar,  ///< plain C++ loops over the four lanes of a quad (the reference)
    Vector,  ///< compiler vector extensions at the baseline ISA (SSE2 on x86-64)
    Avx2,    ///< the same with AVX2 (x86-64 only; chosen when the CPU has it)
};
const char* simdTargetName(SimdTarget t);  ///< "scalar", "vector", "avx2"
bool simdTargetSupported(SimdTarget t);    ///< built in and supported by this CPU
/// The build in use: the best supported one, or the one named by the environment variable
/// SOFTGL_SIMD (scalar, vector, avx2) when it names a supported build.
SimdTarget simdTarget();
/// Switches build for all later draws (tests, benchmarks); false if `t` is not supported.
bool setSimdTarget(SimdTarget t);

/// Rasterizes `t` within `rect` (pixels, inclusive; quads start at even coordinates).
/// Returns the number of fragments written.
int rasterizeTriangle(const FragmentContext& ctx, const TriangleSetup& t, const PixelRect& rect);
int rasterizeLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect);
int rasterizePoint(const FragmentContext& ctx, const PointSetup& p, const PixelRect& rect);

}  // namespace sgl
