// SPDX-License-Identifier: MIT
// Stage 4, primitive setup: perspective divide, viewport and depth-range mapping, snapping to
// fixed point, face culling, edge functions with the fill rule, depth and polygon offset.
// The outputs are self-contained records that the binner sorts into tiles.
#pragma once

#include <cstdint>

#include "raster/depth_format.h"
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
    WindowVertex apply(const float* clip) const;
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

/// A line segment ready for rasterization (GL 4.6 §14.5).
struct LineSetup {
    int64_t x[2], y[2];     ///< snapped endpoints, sub-pixel units
    double z[2];
    double depthOffset;
    float invW[2];
    float width;            ///< pixels
    const float* vertex[2];
    const float* provoking;
    PixelRect bounds;
    bool frontFacing;
};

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

/// Polygon offset for a triangle (GL 4.6 §14.6.5): factor * max(|dz/dx|, |dz/dy|) +
/// units * r, r from the depth format. Uses the snapped positions and window depths.
double polygonOffset(const TriangleSetup& t, const PolygonOffset& po, DepthFormat format);

bool setupLine(const WindowVertex (&w)[2], const float* const (&vertex)[2], const float* provoking,
               float width, const PixelRect& clip, LineSetup& out);

bool setupPoint(const WindowVertex& w, const float* vertex, float size, const PixelRect& clip,
                PointSetup& out);

}  // namespace sgl
