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

/// The build of the triangle kernel for a draw in `ctx`'s state: that of the current SIMD
/// target (util/simd_target.h), and within it the case compiled for the state when there is
/// one (tile_rasterizer_simd.inc). FragmentContext::make stores it.
TriangleKernel selectTriangleKernel(const FragmentContext& ctx);
/// For tests: with false, selectTriangleKernel picks each build's general case, which reads
/// every choice from the context (it must give the pixels of the cases).
void setTriangleKernelCases(bool enabled);
/// For tests: with false, FragmentContext::make turns off the kernel's path for small
/// triangles (their coverage in 32-bit lanes per 8x8-pixel block), which must give the pixels
/// of its general path.
void setSmallTriangleBlocks(bool enabled);
bool smallTriangleBlocksEnabled();

/// Rasterizes `t` within `rect` (pixels, inclusive; quads start at even coordinates), with
/// `scratch` the tile visit's (fragment_ops.h). Returns the number of fragments written.
inline int rasterizeTriangle(const FragmentContext& ctx, const TriangleSetup& t,
                             const PixelRect& rect, KernelScratch& scratch) {
    return (ctx.triangleKernel ? ctx.triangleKernel : selectTriangleKernel(ctx))(ctx, t, rect,
                                                                                 scratch);
}
int rasterizeLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect);
int rasterizePoint(const FragmentContext& ctx, const PointSetup& p, const PixelRect& rect);

}  // namespace sgl
