// SPDX-License-Identifier: MIT
// Plain polygon-mesh data shared by io/ (readers and writers), the half-edge mesh and the
// renderers: positions, optional per-vertex normals and colours, and faces of any degree
// stored flat. No topology (see halfedge.h) and no GPU state.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include "math/vec.h"
#include "scene/bounding_box.h"
#include "util/error.h"

namespace sgl {

/// An indexed polygon mesh in object space. Faces are counter-clockwise seen from their front
/// (GL's default front face) and index `positions` from 0.
///
/// Faces are stored flat: face f's corners are faceIndices[faceStarts[f] .. faceStarts[f+1]),
/// so faceStarts always holds faceCount() + 1 entries and starts with 0. Use addFace() and
/// face() rather than editing the two arrays by hand.
struct Mesh {
    std::vector<vec3> positions;
    std::vector<vec3> normals;  ///< empty, or one per position (unit length by convention)
    std::vector<vec4> colors;   ///< empty, or one RGBA in [0, 1] per position
    std::vector<uint32_t> faceIndices;
    std::vector<uint32_t> faceStarts{0};

    int vertexCount() const { return int(positions.size()); }
    int faceCount() const { return int(faceStarts.size()) - 1; }
    bool empty() const { return positions.empty() && faceCount() == 0; }
    bool hasNormals() const { return !normals.empty(); }
    bool hasColors() const { return !colors.empty(); }

    /// The corner (vertex) indices of face f, 0 <= f < faceCount().
    std::span<const uint32_t> face(int f) const;
    int faceSize(int f) const;
    /// Appends a face; its indices are not checked here (see validate()).
    void addFace(std::span<const uint32_t> corners);
    void addFace(std::initializer_list<uint32_t> corners);
    void clearFaces();

    /// True when every face is a triangle (also for a mesh with no faces).
    bool isTriangleMesh() const;
    /// Total number of triangles after fan triangulation (a face of n corners gives n - 2).
    int triangleCount() const;
    /// Fan triangulation of every face, (c0, ci, ci+1) for i = 1 .. n-2, 3 indices per
    /// triangle; exact for convex faces and keeps their winding. Faces with < 3 corners are
    /// skipped.
    std::vector<uint32_t> triangleIndices() const;
    /// Each undirected polygon edge once (the smaller index first), 2 indices per line, in
    /// order of first appearance: a wireframe without fan diagonals.
    std::vector<uint32_t> edgeIndices() const;

    BoundingBox bounds() const { return BoundingBox::of(positions); }

    /// Checks the invariants: attribute arrays empty or sized like positions, faceStarts
    /// consistent, every face has >= 3 corners, every index < vertexCount(). The Error says
    /// which face is wrong.
    Status validate() const;
};

}  // namespace sgl
