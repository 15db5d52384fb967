// SPDX-License-Identifier: MIT
// Stage 6, rasterization within one tile: walks each binned primitive's pixels inside the
// tile in 2x2 quads, computes coverage with the fill rule, interpolates depth and varyings
// (perspective-correct, flat or noperspective) and hands each quad to fragment_ops.
#pragma once

#include <cstdint>

#include "raster/fragment_ops.h"
#include "raster/setup.h"
#include "util/simd_target.h"  // the kernel build in use

namespace sgl {

/// Rasterizes `t` within `rect` (pixels, inclusive; quads start at even coordinates).
/// Returns the number of fragments written.
int rasterizeTriangle(const FragmentContext& ctx, const TriangleSetup& t, const PixelRect& rect);
int rasterizeLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect);
int rasterizePoint(const FragmentContext& ctx, const PointSetup& p, const PixelRect& rect);

}  // namespace sgl
