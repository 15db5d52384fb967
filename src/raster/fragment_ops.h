// SPDX-License-Identifier: MIT
// Stage 7, per-fragment operations on one 2x2 quad (GL 4.6 §17.3): depth test (early when the
// program cannot change depth), fragment shading, depth write, blending, colour mask, write.
// Scissor and the framebuffer bounds are applied before this, by the rasterizer's clip rect.
#pragma once

#include <cstdint>

#include "raster/framebuffer.h"
#include "raster/limits.h"
#include "raster/state.h"
#include "shader/shader.h"

namespace sgl {

struct TriangleSetup;
struct PixelRect;
struct FragmentContext;

/// The FragmentQuads the triangle kernel hands to fragment(), kept for one visit of one tile
/// (the commands of a batch in that tile, in order): zeroed at their first use in the visit
/// rather than in every triangle, which on a mesh of small triangles was most of the kernel's
/// stores (~700 bytes a quad). What a triangle does not write keeps what earlier triangles of
/// the visit left, which depends only on the tile's commands, not on the thread.
/// Deferred shading (tile_rasterizer.h) also keeps its state here: the fragment each pixel of
/// the tile holds so far, shaded when the visit ends.
struct KernelScratch {
    bool ready = false;  ///< quads zeroed
    union Quads {
        Quads() {}
        FragmentQuad q[MaxQuadBatch];
    } quads;
    /// Deferred shading: the varyings of the last fragment written to each pixel of the tile
    /// in this visit, in the thread's storage (deferredVaryings), quad by quad as the kernel
    /// writes them: component c of lane i of the quad in column x, row y of the tile's quads
    /// at varyings[c * TileSize^2 + 4 (y * TileSize / 2 + x) + i]. Bit 4 (x % 16) + i of
    /// written[y][x / 16] says that the pixel holds one. Active from the visit's first deferred
    /// triangle until finishTileVisit.
    struct Deferred {
        bool active = false;
        int x0 = 0, y0 = 0;  ///< the tile's first pixel (window coordinates)
        float* varyings = nullptr;
        uint64_t written[TileSize / 2][TileSize / 32] = {};
    } deferred;
};
static_assert(TileSize % 32 == 0, "KernelScratch::Deferred keeps 16 quads in 64 bits");

/// A build of the triangle kernel (tile_rasterizer.h).
using TriangleKernel = int (*)(const FragmentContext&, const TriangleSetup&, const PixelRect&,
                               KernelScratch&);

/// What fragment processing of one draw needs, resolved once per draw.
struct FragmentContext {
    const PipelineState* state = nullptr;
    const Program* program = nullptr;
    VaryingLayout layout;
    Framebuffer* framebuffer = nullptr;
    bool depthTest = false;   ///< state.depthTest and the framebuffer has depth
    bool depthWrite = false;  ///< depthTest and state.depthWrite
    bool writesDepth = false; ///< program->writesDepth()
    bool readsFragCoord = true;  ///< program->readsFragCoord()
    bool direct = false;         ///< program->directColor(directColor)
    /// program->shadesLanes(), and it neither discards nor writes depth: on the kernel's path
    /// for the common depth-tested state, shading is deferred to the end of the tile visit.
    bool shadesLanes = false;
    /// direct, with replace-only fragment operations (no blending, every channel written, no
    /// gl_FragDepth): the rasterizer computes the colour itself and never calls fragment().
    bool directFast = false;
    /// directFast with a colour of constants, depth test and writes on, D24S8, Less or
    /// LessEqual: width-1 lines take rasterizeWireLine (tile_rasterizer.h).
    bool wireFast = false;
    DirectColor directColor;
    uint32_t directPacked = 0;  ///< directColor.constant as RGBA8 bytes (floatToRgba8)
    /// Whether any varying of the layout is Smooth / NoPerspective (the interpolation weights
    /// a triangle needs, known before its vertices are read).
    bool smoothVaryings = false, linearVaryings = false;
    /// Every varying of the layout Smooth (make(): true when there are none; false, the
    /// general case, for a context made otherwise).
    bool allSmooth = false;
    bool blend = false;
    bool colorWriteAll = true;
    bool colorWriteAny = true;
    /// The kernel build for this draw's state and the SIMD target at make(); null: chosen per
    /// triangle.
    TriangleKernel triangleKernel = nullptr;
    /// Whether the kernel may take its path for small triangles (false only in tests:
    /// setSmallTriangleBlocks in tile_rasterizer.h).
    bool smallTriangleBlocks = true;

    static FragmentContext make(const PipelineState& s, const Program& p, Framebuffer& fb);
};

/// Runs the fragment stages for `quad`, whose inputs the rasterizer has filled in, with
/// quad.mask the coverage and depth[i] the window depth of lane i including polygon offset.
/// `pretestedKeys`, when given, are the lanes' depth keys after the rasterizer's early depth
/// test has already reduced quad.mask. Returns the number of lanes written. (The triangle
/// kernel does the common case, replace without blending, itself: tile_rasterizer_simd.inc.)
int processQuad(const FragmentContext& ctx, FragmentQuad& quad, const double (&depth)[4],
                const uint32_t* pretestedKeys = nullptr);
/// Blends one RGBA fragment (`src`, floats in [0, 1]) over `dst` (RGBA8), GL 4.6 §17.3.6.
void blendPixel(const BlendState& b, const vec4& src, uint8_t* dst, const bool (&mask)[4]);

}  // namespace sgl
