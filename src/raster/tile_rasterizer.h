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
/// Ends a tile visit (the commands of a batch in one tile, rasterized in order with one
/// `scratch`): shades the fragments whose shading was deferred and writes their colours. Also
/// due before anything else writes or reads the tile's colours in the visit (a line or a point
/// command). Does nothing when there are none.
///
/// Deferred shading: a triangle drawn with the kernel's case for the common depth-tested state
/// (test and writes on, D24S8, Less or LessEqual, no blending, every channel) by a program
/// whose fragments are independent lanes (Program::shadesLanes) writes each fragment that
/// passes the depth test as its depth and its varyings (into the tile's storage in
/// KernelScratch); finishTileVisit then shades only the fragment each pixel kept, four quads
/// (16 lanes) at a time. A pixel's colour is the one the last fragment written to it gives, as
/// when every fragment is shaded as it passes, since no other fragment operation reads it.
void finishTileVisit(const FragmentContext& ctx, KernelScratch& scratch);
/// The calling thread's storage for the deferred varyings of a tile, `components` floats per
/// pixel (KernelScratch::Deferred); grown as needed, kept for the thread's life.
float* deferredVaryings(int components);
int rasterizeLineGeneral(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect);
/// rasterizeLineGeneral for a width-1 line in a FragmentContext::wireFast state.
int rasterizeWireLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect);
/// Rasterizes `l` within `rect` (GL 4.6 §14.5.1). Returns the number of fragments written.
inline int rasterizeLine(const FragmentContext& ctx, const LineSetup& l, const PixelRect& rect) {
    return ctx.wireFast && l.rowsPerColumn == 1 ? rasterizeWireLine(ctx, l, rect)
                                                : rasterizeLineGeneral(ctx, l, rect);
}
int rasterizePoint(const FragmentContext& ctx, const PointSetup& p, const PixelRect& rect);

}  // namespace sgl
