// SPDX-License-Identifier: MIT
// Procedural meshes for the built-in demo scenes (app/core_scenes.cpp): a UV sphere, a cube
// with per-face normals, and a flat quad. Each comes as plain indexed triangles plus the
// edges a wireframe should show. Not a general mesh type: scene/ will own that.
#pragma once

#include <cstdint>
#include <vector>

#include "math/vec.h"
#include "shader/shader.h"

namespace sgl {

/// Indexed geometry in object space. Triangles are counter-clockwise seen from outside
/// (GL's default front face); normals are unit length and point outwards.
struct CoreMesh {
    std::vector<vec3> positions;
    std::vector<vec3> normals;           ///< one per position
    std::vector<vec4> colors;            ///< empty, or one RGBA per position
    std::vector<uint32_t> triangles;     ///< 3 indices per triangle
    std::vector<uint32_t> edges;         ///< 2 indices per wireframe line (no diagonals)
};

/// A sphere of `radius` about the origin with `slices` meridians (>= 3) and `stacks`
/// parallels bands (>= 2), poles on +-y. Vertices on the seam are duplicated so that the
/// mesh could carry texture coordinates later; wireframe edges follow meridians and
/// parallels.
CoreMesh makeUvSphere(float radius, int slices, int stacks);

/// An axis-aligned cube [-halfSize, halfSize]^3 with flat faces (4 vertices per face, so
/// normals do not blend across edges). Each face is a `divisions` x `divisions` grid
/// (>= 1); the wireframe shows every grid line, so most edges lie inside faces, where they
/// z-fight with the filled surface unless polygon offset separates them.
CoreMesh makeCube(float halfSize, int divisions = 1);

/// The quad [x0, x1] x [y0, y1] in the plane z = `z`, facing +z, as two triangles.
CoreMesh makeQuad(float x0, float y0, float x1, float y1, float z);

/// A cells x cells checkerboard covering [-halfSize, halfSize]^2 in the plane z = 0, facing
/// +z, with colours a and b (4 vertices per cell so that each cell has a single colour).
CoreMesh makeCheckerboard(int cells, float halfSize, vec4 a, vec4 b);

/// Attribute arrays that point into `mesh` (positions at attrib::Position, normals at
/// attrib::Normal, colours at attrib::Color when present). `mesh` must outlive the result.
VertexAttribs attribsOf(const CoreMesh& mesh);

}  // namespace sgl
