// SPDX-License-Identifier: MIT
// Stage 4, primitive setup: perspective divide, viewport and depth-range mapping, snapping to
// fixed point, face culling, edge functions with the fill rule, depth and polygon offset.
// The outputs are self-contained records that the binner sorts into tiles.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "raster/depth_format.h"
#include "raster/limits.h"
#include "raster/state.h"

namespace sgl {

/// Window coordinates of a clip-space vertex: pixels for x, y; window depth for z (before
/// clamping); 1 / w_clip in w. `code` fills what would be padding: the front end's per-vertex
/// records keep the vertex's clip outcode there (pipeline.h), so that set-up reads them where
/// they lie.
struct WindowVertex {
    double x, y, z;
    float invW;
    uint32_t code = 0;
};

/// The mapping of one draw from clip space to window space.
struct WindowTransform {
    double scaleX, offsetX, scaleY, offsetY, scaleZ, offsetZ;

    static WindowTransform from(const Viewport& vp, ClipDepth depth);
    /// The window coordinates of clip-space position `clip` (x, y, z, w; w != 0). Inline: the
    /// front end applies it once per shaded vertex.
    WindowVertex apply(const float* clip) const {
        const double invW = 1.0 / double(clip[3]);
        return {double(clip[0]) * invW * scaleX + offsetX,
                double(clip[1]) * invW * scaleY + offsetY,
                double(clip[2]) * invW * scaleZ + offsetZ, float(invW)};
    }
};

/// Inclusive pixel rectangle [x0, x1] x [y0, y1].
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
    bool empty() const { return x1 < x0 || y1 < y0; }
};
inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {a.x0 > b.x0 ? a.x0 : b.x0, a.y0 > b.y0 ? a.y0 : b.y0, a.x1 < b.x1 ? a.x1 : b.x1,
            a.y1 < b.y1 ? a.y1 : b.y1};
}

/// A triangle ready for rasterization, wound counter-clockwise in window coordinates.
/// Edge i is opposite vertex i: E_i(P) = a[i] * Px + b[i] * Py + c[i], with P in sub-pixel
/// units (limits.h); E_i > 0 inside, and E_i == 0 counts as inside only on an edge the fill
/// rule includes (bias[i] == 0; otherwise bias[i] == -1 so the test is E_i + bias_i >= 0).
/// Snapped coordinates fit in 24 bits, so a and b (their differences) fit in 32 and c in 49.
/// 152 bytes on a 64-bit target: the front end writes one per primitive and every tile it
/// touches reads it.
struct TriangleSetup {
    int32_t a[3], b[3];
    int64_t c[3];
    double invArea2;        ///< 1 / twice the area (sub-pixel units^2): E_i * invArea2 = lambda_i
    PixelRect bounds;       ///< pixels whose centres may be covered, within the clip rect
    double z[3];            ///< window depth per vertex
    double depthOffset;     ///< glPolygonOffset's o, added to every fragment's depth
    float invW[3];          ///< 1 / clip w per vertex
    int8_t bias[3];
    bool frontFacing;
    const float* vertex[3]; ///< vertex records (varyings at ShadedVertices::VaryingOffset)
    const float* provoking; ///< supplies flat varyings
};

/// A line segment ready for rasterization (GL 4.6 §14.5), in major/minor form: m runs along
/// the major axis (x when |dx| >= |dy|, else y) and n along the other, in sub-pixel units.
/// What does not depend on the tile is worked out here, once per segment, rather than in every
/// tile it crosses (rasterizeLine, tile_rasterizer.cpp, documents the rules).
struct LineSetup {
    int32_t m0, n0;  ///< snapped start
    int32_t dm, dn;  ///< snapped end - start (dm != 0)
    /// The major-axis pixels the segment lights, [iLo, iHi] (centres crossed, diamond exit
    /// at the ends), before any rectangle; never empty.
    int32_t iLo, iHi;
    int32_t startMaj, startMin;  ///< the pixel whose diamond holds the start (startInDiamond)
    /// The first minor-axis row of column iLo, ceil(a / d) = rowQ with a = rowQ d - rowR
    /// (0 <= rowR < d = S |dm|), for rasterizeLine's row sequence (CeilDivSteps).
    int32_t rowQ;
    float invW[2];
    int16_t rowsPerColumn;  ///< the width rounded to whole pixels (>= 1): rows lit per column
    bool xMajor;
    bool startInDiamond;
    int64_t rowR;
    double z[2];
    double depthOffset;
    const float* vertex[2];
    const float* provoking;
    PixelRect bounds;
    bool frontFacing;
};
static_assert(sizeof(LineSetup) <= 128, "two cache lines");

/// A point ready for rasterization (GL 4.6 §14.4).
struct PointSetup {
    double x, y, z;         ///< window position and depth
    double depthOffset;
    float invW;
    float size;             ///< pixels
    const float* vertex;
    PixelRect bounds;
    bool frontFacing;
};

/// The fill rule, in window coordinates (y up), for an edge of a counter-clockwise triangle
/// running (dx, dy): true when pixel centres exactly on it are inside. Left edges and bottom
/// edges include their centres; right and top edges do not.
///
/// Counter-clockwise in y-up window coordinates: the interior is to the left of each edge. A
/// "left" edge (interior on its +x side) runs downwards, dy < 0; a "bottom" edge (horizontal,
/// interior above) runs towards +x. Those two kinds own the centres on them, which gives every
/// centre on a shared edge to exactly one of the two triangles. This is Mesa llvmpipe's rule in
/// GL window coordinates (D3D's top-left rule seen with y down).
inline bool edgeIncludesCentres(int64_t dx, int64_t dy) { return dy < 0 || (dy == 0 && dx > 0); }

/// What a triangle is set up for: rasterization, or only its edge functions and depth plane
/// (polygon offset for a triangle drawn as lines or points, whatever pixels it covers).
enum class SetupFor : uint8_t { Raster, Plane };

/// Sets up triangle (v0, v1, v2) given in window coordinates; returns false when it has zero
/// area, and for Raster also when it covers no pixel centre within `clip` (out.bounds). `ccw`
/// tells the caller the original winding (for culling). `inGuardBand`: the caller knows the
/// vertices are finite and inside the guard band (unclipped vertices whose clip outcodes are
/// all 0, clipper.h), so they need no test before snapping.
bool setupTriangle(const WindowVertex* const (&w)[3], const float* const (&vertex)[3],
                   const float* provoking, const PixelRect& clip, TriangleSetup& out, bool& ccw,
                   SetupFor purpose = SetupFor::Raster, bool inGuardBand = false);

namespace setup_detail {

// Window coordinate to sub-pixel units, rounding to nearest with ties to even (as llvmpipe
// does; the default floating-point rounding mode is assumed). This is std::nearbyint for
// |v * S| < 2^51 (snappable() guarantees < 2^25): adding 1.5 * 2^52 leaves no fraction bits,
// so the addition rounds, and subtracting it back is exact. Inline, unlike the libm call.
inline int64_t snap(double v) {
    constexpr double Big = 6755399441055744.0;  // 1.5 * 2^52
    return int64_t((v * double(SubPixelScale) + Big) - Big);
}

// Clipping keeps window x, y inside the guard band, so snapped values fit in 24 bits. Only
// the round-off of clipping extreme input (a vertex at 1e38, w ~ 0 where it is cut) can
// leave it, and snapping a huge or non-finite value is undefined: such primitives are dropped.
inline bool snappable(const WindowVertex& v) {
    return std::abs(v.x) <= 2.0 * GuardBandPixels && std::abs(v.y) <= 2.0 * GuardBandPixels;
}

inline PixelRect centresIn(int64_t xLo, int64_t xHi, int64_t yLo, int64_t yHi) {
    // Pixel i has its centre at i * S + S/2: covered range is ceil((lo - S/2) / S) ..
    // floor((hi - S/2) / S). S is a power of two, so floor(v / S) is the arithmetic shift
    // v >> log2(S) (C++20 defines >> of a negative value as floor division by 2^n), and
    // ceil(v / S) = -floor(-v / S).
    static_assert((SubPixelScale & (SubPixelScale - 1)) == 0);
    constexpr int Shift = __builtin_ctzll(uint64_t(SubPixelScale));
    const int64_t h = SubPixelScale / 2;
    PixelRect r;
    r.x0 = int(-((h - xLo) >> Shift));
    r.x1 = int((xHi - h) >> Shift);
    r.y0 = int(-((h - yLo) >> Shift));
    r.y1 = int((yHi - h) >> Shift);
    return r;
}

inline int64_t floorDiv(int64_t a, int64_t b) {
    int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
}
inline int64_t ceilDiv(int64_t a, int64_t b) { return -floorDiv(-a, b); }
// floorDiv and ceilDiv by S = 2^SubPixelBits: an arithmetic shift is floor division by a power
// of two (C++20 defines >> of a negative value so).
inline int64_t floorDivS(int64_t a) { return a >> SubPixelBits; }
inline int64_t ceilDivS(int64_t a) { return -((-a) >> SubPixelBits); }

// ceilDiv(a, d) for a sequence a, a + step, a + 2 step, ... with d > 0 and |step| <= d, without
// a division per term: a = q d - r with 0 <= r < d is kept exactly, and each step moves q by
// at most one either way.
struct CeilDivSteps {
    int64_t q, r, d, step;
    CeilDivSteps(int64_t a, int64_t d_, int64_t step_) : q(ceilDiv(a, d_)), d(d_), step(step_) {
        r = q * d - a;
    }
    CeilDivSteps(int64_t q_, int64_t r_, int64_t d_, int64_t step_)
        : q(q_), r(r_), d(d_), step(step_) {}
    void next() {
        r -= step;  // a + step = q d - (r - step), with -d <= r - step < 2d
        // Without branches: on a sloped line they follow the slope's digits.
        const int64_t under = -int64_t(r < 0), over = -int64_t(r >= d);
        r += (d & under) - (d & over);
        q += over - under;
    }
};

/// The first term of a line's minor-axis row sequence at major-axis pixel i: the rows j whose
/// centre j S + S/2 lies in [N - w S/2, N + w S/2), N the segment's minor coordinate at the
/// column's centre, start at ceil(a / (S |dm|)) (rasterizeLine).
inline CeilDivSteps lineRows(const LineSetup& l, int64_t i) {
    constexpr int64_t S = SubPixelScale, Half = SubPixelScale / 2;
    const int64_t den = l.dm > 0 ? l.dm : -int64_t(l.dm), sgn = l.dm > 0 ? 1 : -1;
    const int64_t num = int64_t(l.n0) * den + (i * S + Half - l.m0) * l.dn * sgn;
    return CeilDivSteps(num - (int64_t(l.rowsPerColumn) * Half + Half) * den, S * den,
                        S * l.dn * sgn);
}
/// lineRows(l, i), from the term setupLine kept when i is the segment's first column l.iLo (a
/// segment that starts in the rectangle being drawn needs no division).
inline CeilDivSteps lineRowsFrom(const LineSetup& l, int64_t i) {
    if (i != l.iLo) return lineRows(l, i);
    const int64_t den = l.dm > 0 ? l.dm : -int64_t(l.dm), sgn = l.dm > 0 ? 1 : -1;
    return CeilDivSteps(int64_t(l.rowQ), l.rowR, SubPixelScale * den, SubPixelScale * l.dn * sgn);
}

}  // namespace setup_detail

// Snapped coordinates are below 2 * GuardBandPixels * SubPixelScale in magnitude (snappable),
// so edge coefficients, their differences, fit TriangleSetup's 32-bit a and b.
static_assert(2.0 * (2.0 * GuardBandPixels * double(SubPixelScale)) < 2147483648.0);

/// setupTriangle, inline: the front end's path for unclipped filled triangles
/// (Renderer::emitUnclippedFill) calls it once per triangle, where the call and its register
/// saves and reloads were a tenth of the set-up's instructions.
[[gnu::always_inline]] inline bool setupTriangleInline(
    const WindowVertex* const (&w)[3], const float* const (&vertex)[3], const float* provoking,
    const PixelRect& clip, TriangleSetup& t, bool& ccw, SetupFor purpose, bool inGuardBand) {
    using setup_detail::snap, setup_detail::snappable, setup_detail::centresIn;
    const bool raster = purpose == SetupFor::Raster;
    // A vertex with outcode 0 has x / w and y / w between the guard band planes (NaN and
    // infinities count as outside there), so its window x and y lie within GuardBandPixels up
    // to the rounding of the transform: well inside snappable's 2 * GuardBandPixels.
    if (!inGuardBand)
        for (const WindowVertex* v : w)
            if (!snappable(*v)) return false;
    int64_t X[3], Y[3];
    for (int i = 0; i < 3; ++i) {
        X[i] = snap(w[i]->x);
        Y[i] = snap(w[i]->y);
    }
    // Twice the signed area; coordinates < 2^24 so the products fit in 49 bits.
    int64_t area2 = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    if (area2 == 0) return false;
    ccw = area2 > 0;
    int order[3] = {0, 1, 2};
    if (!ccw) {
        std::swap(order[1], order[2]);
        area2 = -area2;
    }
    // The pixels whose centres may be covered, first: a small triangle often covers no
    // centre (most of a million-triangle mesh at 640x480), and then nothing else is needed.
    const int64_t xLo = std::min({X[0], X[1], X[2]}), xHi = std::max({X[0], X[1], X[2]});
    const int64_t yLo = std::min({Y[0], Y[1], Y[2]}), yHi = std::max({Y[0], Y[1], Y[2]});
    t.bounds = intersect(centresIn(xLo, xHi, yLo, yHi), clip);
    if (raster && t.bounds.empty()) return false;
    int64_t x[3], y[3];
    for (int i = 0; i < 3; ++i) {
        x[i] = X[order[i]];
        y[i] = Y[order[i]];
        t.z[i] = w[order[i]]->z;
        t.invW[i] = w[order[i]]->invW;
        t.vertex[i] = vertex[order[i]];
    }
    // Unrolled, so that j and k are constants (a loop computes the two remainders per edge).
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3, k = (i + 2) % 3;  // edge i runs j -> k
        const int64_t a = y[j] - y[k], b = x[k] - x[j];
        t.a[i] = int32_t(a);
        t.b[i] = int32_t(b);
        t.c[i] = -(a * x[j] + b * y[j]);
        t.bias[i] = edgeIncludesCentres(x[k] - x[j], y[k] - y[j]) ? 0 : -1;
    }
    // A triangle with one or two candidate centres often covers neither (on the bench's 1M
    // sphere, 54% of them at 640x480 and 15% at 1920x1080). Those centres get the kernel's
    // exact test here (E_i + bias_i >= 0 in integers), so that a triangle that covers nothing
    // is dropped before it is stored, binned and rasterized; the image is the same, since the
    // kernel would find no coverage within these bounds either. Measured in instructions per
    // frame (cachegrind): -9% at 640x480, +0.4% at 1920x1080; testing up to four centres cost
    // more than it saved at 1920x1080 (+0.9%).
    const int nx = t.bounds.x1 - t.bounds.x0 + 1, ny = t.bounds.y1 - t.bounds.y0 + 1;
    if (raster && nx * ny <= 2) {
        // E_i >= 0 for every i exactly when (E_0 | E_1 | E_2) >= 0. The second centre, if
        // any, is one pixel right (nx == 2) or up (ny == 2).
        const int64_t cx = int64_t(t.bounds.x0) * SubPixelScale + SubPixelScale / 2;
        const int64_t cy = int64_t(t.bounds.y0) * SubPixelScale + SubPixelScale / 2;
        int64_t first = 0, second = 0;
        for (int i = 0; i < 3; ++i) {
            const int64_t e = int64_t(t.a[i]) * cx + int64_t(t.b[i]) * cy + t.c[i] + t.bias[i];
            const int64_t step = (nx == 2 ? int64_t(t.a[i]) : int64_t(t.b[i])) * SubPixelScale;
            first |= e;
            second |= e + step;
        }
        if (first < 0 && (nx * ny == 1 || second < 0)) return false;
    }
    t.invArea2 = 1.0 / double(area2);
    t.provoking = provoking;
    t.depthOffset = 0.0;
    t.frontFacing = true;
    return true;
}

/// Four triangles for the batch set-up: per lane, window vertices whose clip outcodes are all
/// 0 (finite and inside the guard band), their vertex records and the provoking vertex.
struct TriangleBatch {
    const WindowVertex* w[4][3];
    const float* vertex[4][3];
    const float* provoking[4];
};

/// The front end's path for unclipped triangles drawn filled without offset
/// (Renderer::emitUnclippedFill), four at once, one per SIMD lane: facing from the signed area
/// of the window coordinates (GL 4.6 §14.6.1 (14.8)) with `front` the front face's winding,
/// culling by `cull`, then setupTriangleInline's Raster set-up with frontFacing the facing.
/// The kept triangles' records go to out[0, n) in lane order and n is returned; `culled`
/// gains the lanes culled or of zero area. Every build gives the records of
/// setupTriangleInline bit for bit (setup_simd.inc; tests/raster/setup_batch_test).
using TriangleBatchSetup = int (*)(const TriangleBatch& in, const PixelRect& clip, CullMode cull,
                                   FrontFace front, TriangleSetup* out, uint64_t& culled);
/// The build of the current SIMD target (util/simd_target.h), or nullptr when batches are off.
TriangleBatchSetup selectTriangleBatchSetup();
/// For tests: with false, selectTriangleBatchSetup returns nullptr and the front end sets every
/// triangle up alone (which must give the same records and pixels).
void setTriangleSetupBatches(bool enabled);

/// Polygon offset for a triangle (GL 4.6 §14.6.5): factor * max(|dz/dx|, |dz/dy|) +
/// units * r, r from the depth format. Uses the snapped positions and window depths.
double polygonOffset(const TriangleSetup& t, const PolygonOffset& po, DepthFormat format);

bool setupLine(const WindowVertex (&w)[2], const float* const (&vertex)[2], const float* provoking,
               float width, const PixelRect& clip, LineSetup& out);

bool setupPoint(const WindowVertex& w, const float* vertex, float size, const PixelRect& clip,
                PointSetup& out);

}  // namespace sgl
