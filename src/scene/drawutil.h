// SPDX-License-Identifier: MIT
// legacygl's drawutil.js primitives as vertex/index generators: axes, grids, quad and
// triangle meshes, cube, circle and sphere. Nothing is drawn here; the legacygl layer and the
// demos feed the result to a draw call. Only xyzAxis() has its own colours; the others are
// meant to be drawn with the current colour, as in drawutil.js.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "math/vec.h"
#include "raster/state.h"

namespace sgl::drawutil {

/// drawutil.js's mode argument: the string "line" draws outlines; anything else fills.
enum class DrawMode : uint8_t { Line, Fill };

/// One draw's worth of geometry, in object space.
struct DrawGeometry {
    Topology topology = Topology::Lines;  ///< how `indices` are drawn
    std::vector<vec3> positions;
    std::vector<vec3> colors;   ///< empty (draw with the current colour) or one RGB per position
    std::vector<vec3> normals;  ///< empty, or one unit normal per position (sphere only)
    std::vector<uint32_t> indices;  ///< into positions, for `topology`
    /// When the primitive was legacygl QUADS: 4 corners per quad, the source of `indices`
    /// (trianglesFromQuads(quads)). Empty otherwise.
    std::vector<uint32_t> quads;
};

/// legacygl's QUADS emulation: quad (v0, v1, v2, v3) becomes triangles (v0, v1, v2) and
/// (v3, v0, v2), which keeps the winding. A trailing partial quad is dropped.
std::vector<uint32_t> trianglesFromQuads(std::span<const uint32_t> quads);

/// Unit axes from the origin as Lines: X red (1,0,0), Y green (0,1,0), Z blue (0,0,1).
DrawGeometry xyzAxis();

/// Unit-spaced grid lines covering [-size, size]^2 in the plane z = 0 (xy), x = 0 (yz) or
/// y = 0 (zx): for each integer k in [-size, size], one line along each in-plane axis.
/// 4 (2 size + 1) vertices; size < 0 gives nothing.
DrawGeometry xyGrid(int size);
DrawGeometry yzGrid(int size);
DrawGeometry zxGrid(int size);

/// A quad mesh: `verts` are the vertex positions, `faces` 4 indices per quad. Line: each
/// quad's 4 edges as Lines (shared edges appear twice, as drawutil.js draws them). Fill:
/// QUADS, i.e. Triangles made by trianglesFromQuads.
DrawGeometry quadMesh(DrawMode mode, std::span<const vec3> verts, std::span<const uint32_t> faces);
/// A triangle mesh, 3 indices per face: Line gives each triangle's 3 edges as Lines, Fill
/// gives Triangles.
DrawGeometry triMesh(DrawMode mode, std::span<const vec3> verts, std::span<const uint32_t> faces);

/// The axis-aligned cube of edge `size` centred at the origin: 8 vertices (vertex k has
/// x, y, z = +-size/2 from bits 0, 1, 2 of k, set meaning +) and 6 quads in the order
/// +x, +y, -x, -y, +z, -z, each counter-clockwise seen from outside. Drawn as quadMesh.
DrawGeometry cube(DrawMode mode, float size);

/// A circle in the xy plane centred at the origin with diameter `size` and `numdiv` (>= 3)
/// vertices at angles 2 pi k / numdiv from +x, counter-clockwise seen from +z. Line:
/// LineLoop; Fill: TriangleFan over the same vertices (a convex polygon).
DrawGeometry circle(DrawMode mode, float size, int numdiv = 12);

/// A sphere of `radius` about the origin with poles on the z axis: `slices` (>= 3) steps of
/// the azimuth theta = 2 pi s / slices from +x towards +y, and `stacks` (>= 2) steps of the
/// polar angle phi = pi t / stacks from +z. Vertex (t, s) is at index t * slices + s (the seam
/// is shared; each pole row holds `slices` coincident vertices) and
///   radius (sin phi cos theta, sin phi sin theta, cos phi).
/// Line: every parallel and meridian segment once, as Lines. Fill: one quad per cell,
/// counter-clockwise from outside, as Triangles (trianglesFromQuads). Normals are filled.
DrawGeometry sphere(DrawMode mode, float radius, int slices, int stacks);

}  // namespace sgl::drawutil
