// SPDX-License-Identifier: MIT
// Stage 3, clipping in homogeneous clip space (GL 4.6 §13.7). Near and far are clipped
// exactly; x and y only against the guard band (limits.h), so no triangle is cut inside the
// framebuffer; and w against MinClipW, so the divide never meets w <= 0. Arithmetic is in
// double. The guard band is clipped first, in 2D homogeneous (x, y, w) space, with each new
// vertex the cross product of two lines, so that triangles with coordinates up to the float
// limit (3.4e38) clip to the right image; no NaN leaves the clipper.
#pragma once

#include <cstdint>

#include "raster/limits.h"
#include "raster/state.h"
#include "util/arena.h"

namespace sgl {

/// The clip planes of one draw: inside when dot(plane, (x, y, z, w)) + offset >= 0.
/// forViewport's planes use only these coefficients (the others and the offsets are 0): near
/// and far z and w; the w plane w and its offset; left and right x and w; bottom and top y
/// and w. outcode relies on that.
struct ClipPlanes {
    static constexpr int Count = 7;  // near, far, w, left, right, bottom, top
    double plane[Count][4];
    double offset[Count];
    /// outcode's coefficients in pairs (filled by forViewport): {near, far} z and w, {left,
    /// right} x and w, {bottom, top} y and w.
    alignas(16) double pairs[6][2];

    /// Planes for a viewport (width, height > 0) and a clip-depth convention.
    static ClipPlanes forViewport(const Viewport& vp, ClipDepth depth);
    /// Bit p set when `pos` is outside plane p (NaN distances count as outside): the test
    /// dot(plane, pos) + offset >= 0, evaluated with only the non-zero terms when every
    /// component is finite (see clipper.cpp), in full otherwise.
    uint32_t outcode(const float* pos) const;
    /// The same test, always with the full dot products (the reference for outcode).
    uint32_t outcodeFull(const float* pos) const;
};

/// A clipped polygon: up to MaxClippedVertices vertex pointers in ShadedVertices layout
/// (x, y, z, w, point size, varyings). Pointers either alias the input vertices or point at
/// new vertices allocated in the arena.
struct ClippedPolygon {
    const float* v[MaxClippedVertices];
    int count = 0;
};

/// Clips triangle (a, b, c) with `varyings` varying floats. The result keeps the winding.
/// `outcodeOr` is the OR of the three outcodes (non-zero, or there is nothing to clip).
void clipTriangle(const ClipPlanes& planes, const float* a, const float* b, const float* c,
                  uint32_t outcodeOr, int varyings, Arena& arena, ClippedPolygon& out);

/// Clips line (a, b); returns false when nothing is left. out0/out1 alias a/b when that end
/// was not clipped.
bool clipLine(const ClipPlanes& planes, const float* a, const float* b, int varyings,
              Arena& arena, const float*& out0, const float*& out1);

/// True when a point lies in the view volume: -w <= x, y <= w, depth planes, w > 0
/// (GL 4.6 §13.7: a point is discarded, not clipped, when outside).
bool pointInside(const float* pos, ClipDepth depth);

}  // namespace sgl
