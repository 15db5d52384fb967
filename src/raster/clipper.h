// SPDX-License-Identifier: MIT
// Stage 3, clipping in homogeneous clip space (GL 4.6 §13.7). Near and far are clipped
// exactly; x and y only against the guard band (limits.h), so no triangle is cut inside the
// framebuffer; and w against MinClipW, so the divide never meets w <= 0. Arithmetic is in
// double. The guard band is clipped first, in 2D homogeneous (x, y, w) space, with each new
// vertex the cross product of two lines, so that triangles with coordinates up to the float
// limit (3.4e38) clip to the right image; no NaN leaves the clipper.
#pragma once

#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    static constexpr int WPlane = 2;  ///< w >= MinClipW
    double plane[Count][4];
    double offset[Count];
    /// outcode's coefficients in pairs (filled by forViewport): {near, far} z and w, {left,
    /// right} x and w, {bottom, top} y and w.
    alignas(16) double pairs[6][2];

    /// Planes for a viewport (width, height > 0) and a clip-depth convention.
    static ClipPlanes forViewport(const Viewport& vp, ClipDepth depth);
    /// Bit p set when `pos` is outside plane p (NaN distances count as outside): the test
    /// dot(plane, pos) + offset >= 0, evaluated with only the non-zero terms when every
    /// component is finite (see below), in full otherwise.
    uint32_t outcode(const float* pos) const;
    /// The same test, always with the full dot products (the reference for outcode).
    uint32_t outcodeFull(const float* pos) const;
};

// Once per shaded vertex (issue #5: the full form was ~120 instructions a vertex, a tenth of
// the 1M-triangle sphere's vertex work); inline, so the loop over the vertices keeps the
// coefficients in registers. For finite components the terms whose coefficient is 0
// (forViewport, above) are each +-0: adding one to a non-zero sum leaves it
// unchanged, and a sum of zeros is a zero, which the test (>= 0) takes as inside whatever its
// sign; the coefficients are finite and the components below 2^128, so no product overflows
// and none is NaN. So the two non-zero terms, summed in the full form's order, give the same
// bits. A component that is infinite or NaN makes 0 * it NaN in the full form, so it goes
// there.
inline uint32_t ClipPlanes::outcode(const float* pos) const {
    uint32_t bits[4];
    std::memcpy(bits, pos, sizeof bits);
    // An IEEE float is infinite or NaN exactly when its exponent bits are all ones.
    const bool finite =
        ((bits[0] & 0x7f800000u) != 0x7f800000u) & ((bits[1] & 0x7f800000u) != 0x7f800000u) &
        ((bits[2] & 0x7f800000u) != 0x7f800000u) & ((bits[3] & 0x7f800000u) != 0x7f800000u);
    if (!finite) return outcodeFull(pos);
    const double x = pos[0], y = pos[1], z = pos[2], w = pos[3];
    // The planes in pairs, two lanes of the same operations (so the same bits) as one at a time:
    // {near, far} = c z + d w, {left, right} = c x + d w, {bottom, top} = c y + d w.
    using D2 = double __attribute__((vector_size(16)));
    using M2 = int64_t __attribute__((vector_size(16)));
    D2 c[6];
    std::memcpy(c, pairs, sizeof c);
    const D2 W = {w, w};
    const D2 nearFar = c[0] * D2{z, z} + c[1] * W;
    const D2 leftRight = c[2] * D2{x, x} + c[3] * W;
    const D2 bottomTop = c[4] * D2{y, y} + c[5] * W;
    const double wPlane = plane[WPlane][3] * w + offset[WPlane];
    // A lane is outside when !(d >= 0) (NaN included): the two bits of the lanes not inside.
    auto outside = [](D2 d) {
        const M2 in = d >= 0.0;
#if defined(__SSE2__)
        return uint32_t(_mm_movemask_pd(__m128d(in))) ^ 3u;
#else
        return uint32_t(in[0] == 0) | uint32_t(in[1] == 0) << 1;
#endif
    };
    return outside(nearFar) | uint32_t(!(wPlane >= 0.0)) << WPlane | outside(leftRight) << 3 |
           outside(bottomTop) << 5;
}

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
