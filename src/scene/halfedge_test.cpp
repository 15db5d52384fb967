// SPDX-License-Identifier: MIT
// Half-edge mesh: structural invariants on hand-made and seeded random meshes, one-ring walks
// at the boundary, dropped faces, normals and centroids. The closed-bunny check lives in
// io/mesh_io_test.cpp (scene/ may not include io/).
#include "scene/halfedge.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "scene/drawutil.h"

namespace sgl {
namespace {

/// Every invariant the structure promises, reported through gtest.
void expectConsistent(const HalfedgeMesh& m) {
    ASSERT_TRUE(m.boundariesReady());
    ASSERT_EQ(m.numHalfedges(), 2 * m.numEdges());
    int boundaryHalfedges = 0;
    for (int h = 0; h < m.numHalfedges(); ++h) {
        const auto& he = m.halfedge(h);
        ASSERT_GE(he.opposite, 0);
        ASSERT_GE(he.next, 0) << "half-edge " << h;
        ASSERT_GE(he.prev, 0) << "half-edge " << h;
        EXPECT_NE(he.opposite, h);
        EXPECT_EQ(m.halfedge(he.opposite).opposite, h);
        EXPECT_EQ(m.halfedge(he.opposite).edge, he.edge);
        EXPECT_EQ(m.halfedge(he.next).prev, h);
        EXPECT_EQ(m.halfedge(he.prev).next, h);
        // Consecutive half-edges share a vertex, and stay on the same face (or boundary).
        EXPECT_EQ(m.fromVertex(he.next), he.vertex);
        EXPECT_EQ(m.halfedge(he.next).face, he.face);
        EXPECT_EQ(m.findHalfedge(m.fromVertex(h), m.toVertex(h)), h);
        if (he.face < 0) ++boundaryHalfedges;
    }
    for (int f = 0; f < m.numFaces(); ++f) {
        // The face loop closes and every half-edge on it belongs to f.
        std::vector<int> loop = m.faceHalfedges(f);
        EXPECT_GE(loop.size(), 3u);
        for (int h : loop) EXPECT_EQ(m.halfedge(h).face, f);
    }
    // Boundary half-edges chain into cycles that use each of them once.
    int chained = 0;
    for (const auto& loop : m.boundaryLoops()) {
        EXPECT_GE(loop.size(), 3u);
        for (int h : loop) EXPECT_TRUE(m.isBoundaryHalfedge(h));
        chained += int(loop.size());
    }
    EXPECT_EQ(chained, boundaryHalfedges);
    // One-rings: a vertex's walk visits every half-edge leaving it exactly once, unless the
    // vertex joins several fans (more than one boundary gap), where it covers one fan.
    std::map<int, std::set<int>> leaving;
    std::map<int, int> gaps;
    for (int h = 0; h < m.numHalfedges(); ++h) {
        leaving[m.fromVertex(h)].insert(h);
        if (m.isBoundaryHalfedge(h)) ++gaps[m.fromVertex(h)];
    }
    for (int v = 0; v < m.numVertices(); ++v) {
        std::vector<int> out = m.outgoingHalfedges(v);
        std::set<int> walked(out.begin(), out.end());
        EXPECT_EQ(walked.size(), out.size()) << "vertex " << v << " walked a half-edge twice";
        for (int h : out) EXPECT_EQ(m.fromVertex(h), v);
        if (gaps[v] <= 1) {
            EXPECT_EQ(walked, leaving[v]) << "vertex " << v;
        } else {
            EXPECT_TRUE(
                std::includes(leaving[v].begin(), leaving[v].end(), walked.begin(), walked.end()));
        }
        for (int h : m.incomingHalfedges(v)) EXPECT_EQ(m.toVertex(h), v);
        bool anyBoundary =
            std::any_of(out.begin(), out.end(), [&](int h) { return m.isBoundaryHalfedge(h); });
        EXPECT_EQ(m.isBoundaryVertex(v), anyBoundary || out.empty()) << "vertex " << v;
    }
}

/// An n x n grid of unit quads in the plane z = 0, vertex (i, j) = i + (n + 1) j.
HalfedgeMesh quadGrid(int n) {
    HalfedgeMesh m;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) m.addVertex(vec3(float(i), float(j), 0.0f));
    auto at = [n](int i, int j) { return i + (n + 1) * j; };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            EXPECT_TRUE(m.addFace({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}));
    m.initBoundaries();
    m.computeNormals();
    return m;
}

TEST(Halfedge, QuadGridCountsAndOneRings) {
    HalfedgeMesh m = quadGrid(2);
    expectConsistent(m);
    EXPECT_EQ(m.numVertices(), 9);
    EXPECT_EQ(m.numEdges(), 12);
    EXPECT_EQ(m.numFaces(), 4);
    EXPECT_EQ(m.eulerCharacteristic(), 1);  // a disc
    EXPECT_EQ(m.boundaryEdges().size(), 8u);
    ASSERT_EQ(m.boundaryLoops().size(), 1u);
    EXPECT_EQ(m.boundaryLoops()[0].size(), 8u);
    EXPECT_TRUE(m.warnings().empty());

    // Centre vertex 4: interior, valence 4, all four faces.
    EXPECT_FALSE(m.isBoundaryVertex(4));
    EXPECT_EQ(m.valence(4), 4);
    std::vector<int> faces = m.adjacentFaces(4);
    std::sort(faces.begin(), faces.end());
    EXPECT_EQ(faces, (std::vector<int>{0, 1, 2, 3}));
    std::vector<int> ring = m.adjacentVertices(4);
    std::sort(ring.begin(), ring.end());
    EXPECT_EQ(ring, (std::vector<int>{1, 3, 5, 7}));
    // Corner 0: boundary, valence 2, one face. Edge midpoint 1: valence 3, two faces.
    EXPECT_TRUE(m.isBoundaryVertex(0));
    EXPECT_EQ(m.valence(0), 2);
    EXPECT_EQ(m.adjacentFaces(0), std::vector<int>{0});
    EXPECT_EQ(m.valence(1), 3);
    EXPECT_EQ(m.adjacentFaces(1).size(), 2u);
    EXPECT_EQ(m.adjacentEdges(1).size(), 3u);

    // Every face is on the boundary of a 2 x 2 grid; the normals are +z.
    for (int f = 0; f < 4; ++f) {
        EXPECT_TRUE(m.isBoundaryFace(f));
        EXPECT_EQ(m.face(f).normal, vec3(0, 0, 1));
        std::vector<int> across = m.faceFaces(f);
        EXPECT_EQ(std::count(across.begin(), across.end(), -1), 2);
    }
    for (int v = 0; v < 9; ++v) EXPECT_EQ(m.vertex(v).normal, vec3(0, 0, 1));
    EXPECT_EQ(m.faceVertices(0), (std::vector<int>{0, 1, 4, 3}));
    EXPECT_EQ(m.centroid(0), vec3(0.5f, 0.5f, 0.0f));
}

TEST(Halfedge, InteriorOfALargerGrid) {
    HalfedgeMesh m = quadGrid(3);
    expectConsistent(m);
    EXPECT_FALSE(m.isBoundaryFace(4));  // the middle quad
    EXPECT_EQ(m.boundaryEdges().size(), 12u);
}

TEST(Halfedge, ClosedCube) {
    drawutil::DrawGeometry g = drawutil::cube(drawutil::DrawMode::Fill, 2.0f);
    HalfedgeMesh m;
    for (const vec3& p : g.positions) m.addVertex(p);
    for (size_t q = 0; q < g.quads.size(); q += 4)
        ASSERT_TRUE(m.addFace(
            {int(g.quads[q]), int(g.quads[q + 1]), int(g.quads[q + 2]), int(g.quads[q + 3])}));
    m.initBoundaries();
    m.computeNormals();
    expectConsistent(m);
    EXPECT_EQ(m.numVertices(), 8);
    EXPECT_EQ(m.numEdges(), 12);
    EXPECT_EQ(m.numFaces(), 6);
    EXPECT_EQ(m.eulerCharacteristic(), 2);
    EXPECT_TRUE(m.boundaryEdges().empty());
    EXPECT_TRUE(m.boundaryLoops().empty());
    for (int v = 0; v < 8; ++v) {
        EXPECT_FALSE(m.isBoundaryVertex(v));
        EXPECT_EQ(m.valence(v), 3);
        // Three unit axis normals summed: the corner direction.
        vec3 p = m.vertex(v).point;
        vec3 n = m.vertex(v).normal;
        EXPECT_NEAR(length(n - normalize(p)), 0.0f, 1e-6f) << "vertex " << v;
    }
    for (int f = 0; f < 6; ++f) {
        // Outward unit face normals, centroid at the face centre.
        EXPECT_FALSE(m.isBoundaryFace(f));
        EXPECT_EQ(m.centroid(f), m.face(f).normal);
        EXPECT_FLOAT_EQ(length(m.face(f).normal), 1.0f);
    }
}

TEST(Halfedge, BoundaryFanWalksTheWholeOneRing) {
    // An open fan of 4 triangles around vertex 0 (vertices 1..5 on a half circle).
    HalfedgeMesh m;
    m.addVertex(vec3(0, 0, 0));
    for (int k = 0; k <= 4; ++k) {
        float a = Pi * float(k) / 4.0f;
        m.addVertex(vec3(std::cos(a), std::sin(a), 0.0f));
    }
    for (int k = 1; k <= 4; ++k) ASSERT_TRUE(m.addFace({0, k, k + 1}));
    m.initBoundaries();
    expectConsistent(m);
    EXPECT_TRUE(m.isBoundaryVertex(0));
    EXPECT_EQ(m.valence(0), 5);
    EXPECT_EQ(m.adjacentFaces(0).size(), 4u);  // the boundary gap is skipped
    std::vector<int> ring = m.adjacentVertices(0);
    std::sort(ring.begin(), ring.end());
    EXPECT_EQ(ring, (std::vector<int>{1, 2, 3, 4, 5}));
    ASSERT_EQ(m.boundaryLoops().size(), 1u);
    EXPECT_EQ(m.boundaryLoops()[0].size(), 6u);
    // The walk starts at the outgoing boundary half-edge 0 -> 5 (0 -> 1 has a face) and
    // turns clockwise: 5, 4, 3, 2, 1.
    EXPECT_EQ(m.toVertex(m.vertex(0).halfedge), 5);
    EXPECT_EQ(m.adjacentVertices(0), (std::vector<int>{5, 4, 3, 2, 1}));
}

TEST(Halfedge, SingleTriangle) {
    HalfedgeMesh m;
    ASSERT_EQ(m.addFace({0, 1, 2}), 0);
    m.initBoundaries();
    expectConsistent(m);
    EXPECT_EQ(m.numVertices(), 3);  // created lazily
    EXPECT_EQ(m.boundaryEdges().size(), 3u);
    for (int e = 0; e < 3; ++e) {
        EXPECT_TRUE(m.isBoundaryEdge(e));
        auto [f0, f1] = m.edgeFaces(e);
        EXPECT_EQ(f0, 0);
        EXPECT_EQ(f1, -1);
    }
    EXPECT_EQ(m.faceFaces(0), (std::vector<int>{-1, -1, -1}));
}

TEST(Halfedge, VerticesAreCreatedLazilyByIndex) {
    HalfedgeMesh m;
    ASSERT_TRUE(m.addFace({5, 6, 7}));
    m.initBoundaries();
    EXPECT_EQ(m.numVertices(), 8);
    for (int v = 0; v < 5; ++v) {
        EXPECT_TRUE(m.isIsolated(v));
        EXPECT_TRUE(m.isBoundaryVertex(v));
        EXPECT_TRUE(m.outgoingHalfedges(v).empty());
    }
    m.setPoint(9, vec3(1, 2, 3));
    EXPECT_EQ(m.numVertices(), 10);
    EXPECT_EQ(m.vertex(9).point, vec3(1, 2, 3));
    expectConsistent(m);
}

TEST(Halfedge, NonManifoldAndMisorientedFacesAreDroppedWithWarnings) {
    HalfedgeMesh m;
    ASSERT_TRUE(m.addFace({0, 1, 2}));    // input face 0
    ASSERT_TRUE(m.addFace({1, 0, 3}));    // 1: shares the edge, consistent
    EXPECT_FALSE(m.addFace({0, 1, 4}));   // 2: 0 -> 1 is taken (third face on the edge)
    EXPECT_FALSE(m.addFace({2, 1, 0}));   // 3: flipped copy of face 0
    EXPECT_FALSE(m.addFace({5, 5, 6}));   // 4: repeated vertex
    EXPECT_FALSE(m.addFace({5, 6}));      // 5: too few corners
    EXPECT_FALSE(m.addFace({5, -1, 6}));  // 6: negative index
    ASSERT_TRUE(m.addFace({2, 1, 5}));    // 7: fine
    m.initBoundaries();
    expectConsistent(m);
    EXPECT_EQ(m.numFaces(), 3);
    // Dropped faces changed nothing: no vertex 4 or 6, no extra edges.
    EXPECT_EQ(m.numVertices(), 6);
    EXPECT_EQ(m.numEdges(), 7);
    ASSERT_EQ(m.warnings().size(), 5u);
    const int dropped[5] = {2, 3, 4, 5, 6};
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(m.warnings()[size_t(k)].inputFace, dropped[k]);
        EXPECT_NE(m.warnings()[size_t(k)].message.find("face " + std::to_string(dropped[k])),
                  std::string::npos)
            << m.warnings()[size_t(k)].message;
    }
    EXPECT_NE(m.warnings()[0].message.find("0->1"), std::string::npos) << m.warnings()[0].message;
}

TEST(Halfedge, FromMeshKeepsIsolatedVerticesAndNumbersWarningsByMeshFace) {
    Mesh mesh;
    mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {1, 1, 0}};
    mesh.addFace({0, 1, 2});
    mesh.addFace({0, 1, 2});  // duplicate: dropped
    mesh.addFace({1, 4, 2});
    mesh.addFace({1, 9, 2});  // out of range: dropped
    HalfedgeMesh m = HalfedgeMesh::fromMesh(mesh);
    expectConsistent(m);
    EXPECT_EQ(m.numVertices(), 5);
    EXPECT_EQ(m.numFaces(), 2);
    EXPECT_TRUE(m.isIsolated(3));
    EXPECT_EQ(m.vertex(3).point, vec3(5, 5, 5));
    ASSERT_EQ(m.warnings().size(), 2u);
    EXPECT_EQ(m.warnings()[0].inputFace, 1);
    EXPECT_EQ(m.warnings()[1].inputFace, 3);
    Mesh back = m.toMesh();
    EXPECT_EQ(back.positions, mesh.positions);
    EXPECT_EQ(back.faceCount(), 2);
    EXPECT_EQ(std::vector<uint32_t>(back.face(1).begin(), back.face(1).end()),
              (std::vector<uint32_t>{1, 4, 2}));
}

TEST(Halfedge, CentroidIsTheCornerAverage) {
    HalfedgeMesh m;
    m.addVertex(vec3(0, 0, 0));
    m.addVertex(vec3(3, 0, 0));
    m.addVertex(vec3(0, 3, 0));
    m.addVertex(vec3(6, 6, 6));
    ASSERT_TRUE(m.addFace({0, 1, 2}));
    ASSERT_TRUE(m.addFace({2, 1, 3}));
    m.initBoundaries();
    EXPECT_EQ(m.centroid(0), vec3(1, 1, 0));
    EXPECT_EQ(m.centroid(1), vec3(3, 3, 2));
}

TEST(Halfedge, VertexNormalsAreUnweightedFaceNormalSums) {
    // A big triangle facing +z and a small one facing -y share the edge 0-1.
    HalfedgeMesh m;
    m.addVertex(vec3(0, 0, 0));
    m.addVertex(vec3(1, 0, 0));
    m.addVertex(vec3(0, 10, 0));
    m.addVertex(vec3(0, 0, -1));
    ASSERT_TRUE(m.addFace({0, 1, 2}));
    ASSERT_TRUE(m.addFace({1, 0, 3}));
    m.initBoundaries();
    m.computeNormals();
    EXPECT_EQ(m.face(0).normal, vec3(0, 0, 1));
    EXPECT_EQ(m.face(1).normal, vec3(0, -1, 0));
    vec3 expected = normalize(vec3(0, -1, 1));  // area weighting would lean towards +z
    EXPECT_NEAR(length(m.vertex(0).normal - expected), 0.0f, 1e-6f);
    EXPECT_NEAR(length(m.vertex(1).normal - expected), 0.0f, 1e-6f);
    EXPECT_EQ(m.vertex(2).normal, vec3(0, 0, 1));
    EXPECT_EQ(m.vertex(3).normal, vec3(0, -1, 0));
}

TEST(Halfedge, DegenerateFaceGetsAZeroNormalNotNaN) {
    HalfedgeMesh m;
    m.addVertex(vec3(0, 0, 0));
    m.addVertex(vec3(1, 0, 0));
    m.addVertex(vec3(2, 0, 0));
    ASSERT_TRUE(m.addFace({0, 1, 2}));
    m.initBoundaries();
    m.computeNormals();
    EXPECT_EQ(m.face(0).normal, vec3(0.0f));
    EXPECT_EQ(m.vertex(1).normal, vec3(0.0f));
}

TEST(Halfedge, PentagonFace) {
    HalfedgeMesh m;
    for (int k = 0; k < 5; ++k) {
        float a = 2.0f * Pi * float(k) / 5.0f;
        m.addVertex(vec3(std::cos(a), std::sin(a), 0.0f));
    }
    ASSERT_TRUE(m.addFace({0, 1, 2, 3, 4}));
    m.initBoundaries();
    m.computeNormals();
    expectConsistent(m);
    EXPECT_EQ(m.faceHalfedges(0).size(), 5u);
    EXPECT_NEAR(length(m.face(0).normal - vec3(0, 0, 1)), 0.0f, 1e-6f);
    EXPECT_NEAR(length(m.centroid(0)), 0.0f, 1e-6f);
}

TEST(Halfedge, RandomTriangulatedGridsStayConsistent) {
    // Seeded: triangulated grids with random faces missing and some flipped (which the mesh
    // must drop when they meet a neighbour) keep every invariant.
    std::mt19937 rng(1234);
    for (int trial = 0; trial < 20; ++trial) {
        const int n = 6;
        HalfedgeMesh m;
        auto at = [n](int i, int j) { return i + (n + 1) * j; };
        for (int j = 0; j <= n; ++j)
            for (int i = 0; i <= n; ++i) m.addVertex(vec3(float(i), float(j), 0.0f));
        int added = 0, offered = 0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                std::vector<std::vector<int>> tris = {{at(i, j), at(i + 1, j), at(i + 1, j + 1)},
                                                      {at(i, j), at(i + 1, j + 1), at(i, j + 1)}};
                for (auto& t : tris) {
                    if (rng() % 5 == 0) continue;               // a hole
                    if (rng() % 7 == 0) std::swap(t[1], t[2]);  // flipped
                    ++offered;
                    if (m.addFace(t)) ++added;
                }
            }
        m.initBoundaries();
        m.computeNormals();
        expectConsistent(m);
        EXPECT_EQ(added, m.numFaces());
        EXPECT_EQ(offered - added, int(m.warnings().size()));
        if (HasFatalFailure()) return;
    }
}

}  // namespace
}  // namespace sgl
