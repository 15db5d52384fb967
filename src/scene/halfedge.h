// SPDX-License-Identifier: MIT
// A half-edge mesh (legacygl's halfedge.js) with index-based storage: vertices, half-edges,
// edges and faces live in vectors and refer to each other by int index (-1 = none). Used by
// mesh processing demos (normals, one-ring walks, subdivision). Built from a plain Mesh
// (scene/mesh.h) or face by face; faces that would break the manifold structure are dropped
// with a Warning instead of being printed deep inside.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "math/vec.h"
#include "scene/mesh.h"

namespace sgl {

class HalfedgeMesh {
  public:
    struct Vertex {
        vec3 point{0.0f};
        vec3 normal{0.0f};  ///< set by computeNormals()
        int halfedge =
            -1;  ///< an outgoing half-edge (a boundary one after initBoundaries); -1 if isolated
    };
    struct Halfedge {
        int vertex = -1;  ///< the vertex it points TO (fromVertex() gives the other end)
        int face = -1;    ///< -1 on the boundary
        int edge = -1;
        int next = -1, prev = -1;  ///< around its face (or boundary loop once chained)
        int opposite = -1;         ///< always set: half-edges are made in pairs
    };
    struct Edge {
        int halfedge = -1;  ///< the first of its pair to get a face
    };
    struct Face {
        int halfedge = -1;  ///< the half-edge from the face's first corner to its second
        vec3 normal{0.0f};  ///< set by computeNormals()
    };
    /// A dropped face: which input face (the Mesh face index for fromMesh, otherwise the
    /// number of the addFace call, from 0) and why.
    struct Warning {
        int inputFace = -1;
        std::string message;
    };

    HalfedgeMesh() = default;

    /// Builds the mesh from `mesh`: one vertex per position (isolated ones included), faces in
    /// order through addFace (drops reported in warnings()), then initBoundaries(). Normals
    /// are computed when `computeVertexNormals` is set, otherwise copied from the Mesh if it
    /// has them.
    static HalfedgeMesh fromMesh(const Mesh& mesh, bool computeVertexNormals = true);
    /// Positions, vertex normals and the faces (corner order kept) as a plain Mesh.
    Mesh toMesh() const;

    // ---- Building ----
    /// Appends a vertex at `p`; returns its index.
    int addVertex(vec3 p);
    /// Sets the position of vertex v, creating vertices up to v (at the origin) if needed.
    void setPoint(int v, vec3 p);
    /// Adds a polygon (>= 3 distinct corners, counter-clockwise), creating vertices lazily by
    /// index. Returns the new face's index, or nullopt when the face is dropped: a corner index
    /// is negative, a corner repeats, there are < 3 corners, or some directed half-edge
    /// corner[k] -> corner[k+1] already has a face (a non-manifold edge or a neighbour of
    /// inconsistent orientation). A dropped face changes nothing and appends a Warning.
    /// After adding faces, call initBoundaries() before walking one-rings.
    std::optional<int> addFace(std::span<const int> corners);
    std::optional<int> addFace(std::initializer_list<int> corners);
    /// Chains the boundary half-edges (face -1) into loops with next/prev and points every
    /// boundary vertex at an outgoing boundary half-edge, so that one-ring walks
    /// (h = opposite(h).next) cover the whole fan of a boundary vertex.
    void initBoundaries();
    /// Face normal = normalize(sum over corners k of (p[k+1] - p[k]) x (p[k+2] - p[k]));
    /// vertex normal = normalize(unweighted sum of the adjacent face normals). A degenerate
    /// face, or a vertex without faces, gets the zero vector rather than NaN.
    void computeNormals();

    // ---- Counts and storage ----
    int numVertices() const { return int(vertices_.size()); }
    int numFaces() const { return int(faces_.size()); }
    int numEdges() const { return int(edges_.size()); }
    int numHalfedges() const { return int(halfedges_.size()); }
    /// V - E + F (2 for a closed genus-0 surface).
    int eulerCharacteristic() const { return numVertices() - numEdges() + numFaces(); }

    const Vertex& vertex(int v) const { return vertices_[size_t(v)]; }
    const Halfedge& halfedge(int h) const { return halfedges_[size_t(h)]; }
    const Edge& edge(int e) const { return edges_[size_t(e)]; }
    const Face& face(int f) const { return faces_[size_t(f)]; }
    std::span<const Vertex> vertices() const { return vertices_; }
    std::span<const Halfedge> halfedges() const { return halfedges_; }
    std::span<const Edge> edges() const { return edges_; }
    std::span<const Face> faces() const { return faces_; }
    const std::vector<Warning>& warnings() const { return warnings_; }
    /// True once initBoundaries() has run after the last added face.
    bool boundariesReady() const { return boundariesReady_; }

    // ---- Half-edges ----
    int fromVertex(int h) const {
        return halfedges_[size_t(halfedges_[size_t(h)].opposite)].vertex;
    }
    int toVertex(int h) const { return halfedges_[size_t(h)].vertex; }
    /// The half-edge from -> to, or -1.
    int findHalfedge(int from, int to) const;
    bool isBoundaryHalfedge(int h) const { return halfedges_[size_t(h)].face < 0; }

    // ---- Vertex one-ring (needs boundariesReady()) ----
    // The walk is h -> opposite(h).next, starting at vertex.halfedge. At a non-manifold
    // vertex (several fans meeting at one point, which addFace does not reject) it covers
    // only the fan of vertex.halfedge, as in halfedge.js.
    std::vector<int> outgoingHalfedges(int v) const;
    std::vector<int> incomingHalfedges(int v) const;
    /// The vertices at the other end of the outgoing half-edges.
    std::vector<int> adjacentVertices(int v) const;
    /// The faces around v, boundary gaps skipped.
    std::vector<int> adjacentFaces(int v) const;
    std::vector<int> adjacentEdges(int v) const;
    int valence(int v) const { return int(outgoingHalfedges(v).size()); }
    bool isIsolated(int v) const { return vertices_[size_t(v)].halfedge < 0; }
    /// On the boundary: some outgoing half-edge has no face. Isolated vertices count as
    /// boundary (they are not interior to any surface).
    bool isBoundaryVertex(int v) const;

    // ---- Faces ----
    std::vector<int> faceHalfedges(int f) const;
    std::vector<int> faceVertices(int f) const;
    /// The face across each edge, in half-edge order; -1 across a boundary edge.
    std::vector<int> faceFaces(int f) const;
    std::vector<int> faceEdges(int f) const;
    /// Some edge of f is on the boundary.
    bool isBoundaryFace(int f) const;
    /// The average of the corner positions.
    vec3 centroid(int f) const;

    // ---- Edges ----
    std::pair<int, int> edgeHalfedges(int e) const;
    std::pair<int, int> edgeVertices(int e) const;
    /// The faces on the two sides; the second (or both) may be -1.
    std::pair<int, int> edgeFaces(int e) const;
    bool isBoundaryEdge(int e) const;
    /// Every edge with a boundary half-edge, in edge order.
    std::vector<int> boundaryEdges() const;
    /// The boundary loops, each as its half-edges in next order (needs boundariesReady()).
    std::vector<std::vector<int>> boundaryLoops() const;

  private:
    static uint64_t key(int from, int to) {
        return (uint64_t(uint32_t(from)) << 32) | uint32_t(to);
    }
    void ensureVertex(int v);
    void warn(std::string message);

    std::vector<Vertex> vertices_;
    std::vector<Halfedge> halfedges_;
    std::vector<Edge> edges_;
    std::vector<Face> faces_;
    std::unordered_map<uint64_t, int> halfedgeOf_;  ///< key(from, to) -> half-edge
    std::vector<Warning> warnings_;
    int inputFaces_ = 0;  ///< addFace calls so far (numbers the warnings)
    bool boundariesReady_ = true;
};

}  // namespace sgl
